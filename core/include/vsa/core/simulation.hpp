#pragma once
// Runs a scenario: owns the state, the integrator and the controller; parameters are constant
// during a step and replaced only between steps (update_scenario, the GUI's mailbox).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa {

// A run that left the physical range: NaN, Inf or a runaway state. what() names time and state.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A scenario that passed validate() (its gains included): what a Simulation takes without checking
// it again. Only check() makes one, so an unchecked scenario cannot pass for one; the workbench
// checks an edit once and hands the result to its simulation thread.
class ValidatedScenario {
 public:
  // Throws ScenarioError naming `origin` and the key, as validate() does.
  static ValidatedScenario check(Scenario s, const std::string& origin);
  const Scenario& get() const { return s_; }
  // How many scenarios check() has validated in this process (the tests count them per edit).
  static std::uint64_t checks_made();

 private:
  explicit ValidatedScenario(Scenario s) : s_(std::move(s)) {}
  Scenario s_;
};

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario);  // validates; throws ScenarioError
  explicit Simulation(const ValidatedScenario& scenario);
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
  // The same without validating again: `s` was checked as a whole. It is checked here only when its
  // integrator settings or initial state differ from the run's (the combination is new).
  void update_scenario(const ValidatedScenario& s);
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
