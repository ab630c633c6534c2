#pragma once
// Runs a scenario: owns the state, the integrator and the controller; parameters are constant
// during a step and replaced only between steps (update_scenario, the GUI's mailbox).
#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa {

// A run that left the physical range: NaN, Inf or a runaway state. what() names time and state.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario);  // validates; throws ScenarioError
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  const Scenario& scenario() const;
  double time() const;
  bool finished() const;      // time() ≥ sim.duration
  std::size_t steps() const;  // integration steps taken so far

  // Integrates to the next output instant (k·output_dt) and returns its sample.
  // Throws DivergenceError when the state stops being finite or runs away.
  Sample advance();
  // The sample at the current time (t = 0 right after construction or reset).
  Sample current() const;

  // Live tuning: model, stiffness, friction, gravity, gains and reference of `s` take effect at
  // the next step; time, state and the controller's internal state are kept. Integrator settings
  // and the initial state are ignored. Throws ScenarioError (and changes nothing) if invalid.
  void update_scenario(const Scenario& s);
  void reset();  // back to t = 0 and the initial state

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Runs a whole scenario and returns every output sample, t = 0 included. Reserves at most
// kRunReserveSamples up front (the vector grows as the run goes on).
std::vector<Sample> run(const Scenario& scenario);
inline constexpr std::size_t kRunReserveSamples = std::size_t{1} << 16;

// Runs a whole scenario and hands every output sample, t = 0 included, to `sink` in order,
// holding none of them: memory stays bounded however long the run. Returns the number of samples.
// A DivergenceError (or what the sink throws) ends the run; the samples handed over stay handed.
using SampleCallback = std::function<void(const Sample&)>;
std::size_t run_streamed(const Scenario& scenario, const SampleCallback& sink);

}  // namespace vsa
