#pragma once
// Runs a scenario: owns the state, the integrator and the controller; parameters are constant
// during a step and replaced only between steps (update_scenario, the GUI's mailbox).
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

// Runs a whole scenario and returns every output sample, t = 0 included.
std::vector<Sample> run(const Scenario& scenario);

}  // namespace vsa
