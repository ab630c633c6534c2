#include "vsa/core/simulation.hpp"

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "vsa/core/dopri5.hpp"
#include "vsa/core/plant.hpp"
#include "vsa/core/rk4.hpp"
#include "vsa/core/simd_state.hpp"

namespace vsa {

namespace {

// Beyond these the run is not physics any more (a runaway), even if still finite.
constexpr double kMaxAngle = 1e4;     // rad
constexpr double kMaxVelocity = 1e7;  // rad/s

// rad per count of the encoder the controller's velocity estimator sees: 2π/2^bits, or for an ideal
// encoder (bits = 0) the rig's own 1 µrad per count (the telemetry's angle unit, rig_core.cpp).
double rad_per_count(const LoopSettings& l) {
  return l.encoder_bits > 0 ? 2.0 * 3.14159265358979323846 / std::ldexp(1.0, l.encoder_bits) : 1e-6;
}

control::VelocityEstimator velocity_estimator(const LoopSettings& l) {
  return control::VelocityEstimator(rad_per_count(l), l.velocity_cutoff_Hz);
}

// Whether a live edit changes what the estimators' state means (then they start again).
bool same_estimator(const LoopSettings& a, const LoopSettings& b) {
  return a.velocity_source == b.velocity_source && a.encoder_bits == b.encoder_bits &&
         a.velocity_cutoff_Hz == b.velocity_cutoff_Hz;
}

std::size_t ratio(double a, double b) {
  return static_cast<std::size_t>(std::llround(a / b));
}

std::string describe_state(double t, const StateVector& x) {
  static constexpr const char* kNames[kStateSize] = {
      "theta", "omega", "theta_pm", "omega_pm", "z", "theta_sm", "omega_sm", "theta_1", "omega_1"};
  std::ostringstream msg;
  msg << "simulation diverged at t = " << t << " s:";
  for (std::size_t i = 0; i < kStateSize; ++i) msg << ' ' << kNames[i] << '=' << x[i];
  return msg.str();
}

std::atomic<std::uint64_t> checks{0};

// Whether a tuned scenario keeps what update_scenario fixes for the run (then its check holds).
bool same_run_settings(const Scenario& a, const Scenario& b) {
  // A new SimSettings field must be compared here too.
  static_assert(sizeof(SimSettings) == 7 * sizeof(double));
  const SimSettings& x = a.sim;
  const SimSettings& y = b.sim;
  return x.integrator == y.integrator && x.dt == y.dt && x.duration == y.duration &&
         x.output_dt == y.output_dt && x.rtol == y.rtol && x.atol == y.atol &&
         x.max_dt == y.max_dt && a.initial == b.initial;
}

bool in_range(const StateVector& x) {
  bool ok = true;
  for (std::size_t i : {kTheta, kThetaPm, kThetaSm, kTheta1}) ok &= std::abs(x[i]) < kMaxAngle;
  for (std::size_t i : {kOmega, kOmegaPm, kOmegaSm, kOmega1, kZ})
    ok &= std::abs(x[i]) < kMaxVelocity;
  return ok;  // NaN compares false and fails too
}

}  // namespace

struct Simulation::Impl {
  Scenario sc;
  PlantModel model;
  std::unique_ptr<Controller> controller;
  StateVector x{};
  double t = 0.0;
  std::size_t steps = 0;    // integration steps taken
  std::size_t outputs = 0;  // output samples produced after t = 0
  std::size_t max_outputs = 0;
  // Fixed-step bookkeeping (RK4).
  std::size_t steps_per_output = 1;
  std::size_t steps_per_control = 1;
  // Control.
  Command command{};  // the newest command (its terms are the output's)
  Command applied{};  // the command at the motor: loop.delay_periods periods old
  std::array<Command, kMaxDelayPeriods + 1> in_flight{};  // ring of the commands not yet applied
  ReferenceSample reference{};
  double control_period = 0.0;  // s
  std::size_t controls = 0;     // control updates so far
  std::mt19937 rng;
  // θ̇ and θ̇_pm from the counts (loop.velocity_source = encoder), as on the rig.
  control::VelocityEstimator omega_est, omega_pm_est;
  // Per-step evaluation of the time signals (RK4).
  SignalStepper input_stepper, stiffness_input_stepper, disturbance_stepper;
  SineAnchor anchor;             // sin/cos of θ at the current step, advanced by angle addition
  std::size_t anchor_steps = 0;  // exact refresh every SignalStepper::kRefresh steps
  // DOPRI5.
  double h_try = 0.0;
  StateVector f_start{};
  bool f_start_valid = false;
  double t_prev = 0.0;  // start of the last accepted step, for output interpolation
  StateVector x_prev{}, f_prev{};

  explicit Impl(const ValidatedScenario& s)
      : sc(s.get()),
        omega_est(velocity_estimator(sc.loop)),
        omega_pm_est(velocity_estimator(sc.loop)) {
    configure();
    reset();
  }

  void configure() {
    model = plant_model(sc);
    const double h = sc.sim.dt;
    steps_per_output = ratio(sc.sim.output_dt, h);
    control_period = sc.loop.sample_period > 0.0 ? sc.loop.sample_period : h;
    steps_per_control = ratio(control_period, h);
    max_outputs = static_cast<std::size_t>(std::floor(sc.sim.duration / sc.sim.output_dt + 1e-9));
    input_stepper = SignalStepper(sc.input, h);
    stiffness_input_stepper = SignalStepper(sc.stiffness_input, h);
    disturbance_stepper = SignalStepper(sc.disturbance, h);
  }

  void reset() {
    x = sc.initial;
    t = 0.0;
    steps = outputs = controls = 0;
    rng.seed(sc.loop.seed);
    omega_est = omega_pm_est = velocity_estimator(sc.loop);
    command = applied = Command{};
    in_flight.fill(Command{});
    reference = sc.reference.sample(0.0);
    controller = sc.closed_loop() ? make_controller(sc.controller, controller_model(sc)) : nullptr;
    h_try = sc.sim.dt;
    f_start_valid = false;
    t_prev = 0.0;
    anchor_steps = 0;
    if (controller) control();
  }

  PlantInput input_at(double time) const {
    PlantInput u;
    u.T_pm = controller ? applied.T_pm : sc.input.value(time);
    u.T_sm = sc.stiffness_input.value(time) + applied.T_sm;
    u.T_dd = sc.disturbance.value(time);
    return u;
  }

  StateVector derivative(double time, const StateVector& state) const {
    return plant_derivative(time, state, input_at(time), model);
  }

  Measurement measure() {
    Measurement y{t, x[kTheta], x[kOmega], x[kThetaPm], x[kOmegaPm], x[kTheta1]};
    const LoopSettings& l = sc.loop;
    if (l.noise_rad > 0.0 || l.noise_rad_s > 0.0) {
      std::normal_distribution<double> unit(0.0, 1.0);
      y.theta += l.noise_rad * unit(rng);
      y.theta_pm += l.noise_rad * unit(rng);
      y.omega += l.noise_rad_s * unit(rng);
      y.omega_pm += l.noise_rad_s * unit(rng);
    }
    if (l.encoder_bits > 0) {
      const double q = 2.0 * 3.14159265358979323846 / std::ldexp(1.0, l.encoder_bits);
      y.theta = q * std::round(y.theta / q);
      y.theta_pm = q * std::round(y.theta_pm / q);
    }
    if (l.velocity_source == VelocitySource::kEncoder) {
      // The counts of the (noisy, quantised) angles at this control instant, stamped with a µs
      // clock that wraps at 2^32 like the rig's; the estimator's θ̇ replaces the sensor's.
      const double q = rad_per_count(l);
      const auto t_us = static_cast<std::uint32_t>(std::llround(t * 1e6));
      y.omega = omega_est.update(std::llround(y.theta / q), t_us);
      y.omega_pm = omega_pm_est.update(std::llround(y.theta_pm / q), t_us);
    }
    return y;
  }

  // Samples the sensors, runs the controller and holds its command until the next instant.
  void control() {
    reference = sc.reference.sample(t);
    command = controller->update(measure(), reference, control_period);
    // With a delay of d periods the motor gets the command of update controls − d (zero before):
    // a ring of d + 1 slots holds it, at (controls − d) mod (d + 1) = (controls + 1) mod (d + 1).
    if (sc.loop.delay_periods == 0) {
      applied = command;
    } else {
      const auto slots = static_cast<std::size_t>(sc.loop.delay_periods) + 1;
      in_flight[controls % slots] = command;
      applied = in_flight[(controls + 1) % slots];
    }
    ++controls;
    f_start_valid = false;  // the input jumped
  }

  void check(const StateVector& state, double time) const {
    if (!in_range(state)) throw DivergenceError(describe_state(time, state));
  }

  void step_rk4() {
    if (controller && steps % steps_per_control == 0 && steps > 0) control();
    const double h = sc.sim.dt;
    // The inputs at the three stage times, and sin θ anchored at θ_n (see SineAnchor).
    const StepValues sm = stiffness_input_stepper.step(steps), dd = disturbance_stepper.step(steps);
    StepValues pm;
    if (controller) {
      pm = {applied.T_pm, applied.T_pm, applied.T_pm};
    } else {
      pm = input_stepper.step(steps);
    }
    const PlantInput u[3] = {{pm.start, sm.start + applied.T_sm, dd.start},
                             {pm.mid, sm.mid + applied.T_sm, dd.mid},
                             {pm.end, sm.end + applied.T_sm, dd.end}};
    if (anchor_steps++ % SignalStepper::kRefresh == 0) anchor = SineAnchor::at(x[kTheta]);
    auto f = [&](Rk4Stage stage, double time, const StateVector& s) {
      return plant_derivative(time, s, u[static_cast<int>(stage)], model, nullptr, &anchor);
    };
    const StateVector next = model.chain.enabled ? rk4_step_staged(f, t, x, h)
                                                 : rk4_step_staged<kLoadChainSize>(f, t, x, h);
    anchor = anchor.moved_to(next[kTheta]);
    // A NaN or a runaway persists, so looking every 64 steps (64 µs at the paper's step) is enough.
    if (steps % 64 == 0) check(next, t + h);
    x = next;
    ++steps;
    t = static_cast<double>(steps) * h;
  }

  // One accepted error-controlled step, landing exactly on the next control instant if closer.
  // Keeps the step's start (t_prev, x_prev, f_prev) for output interpolation.
  void step_dopri5() {
    const double eps = 1e-12 * std::max(1.0, t);
    double limit = std::numeric_limits<double>::infinity();
    if (controller) {
      const double next_control = static_cast<double>(controls) * control_period;
      if (next_control <= t + eps) {
        control();
        return;
      }
      limit = next_control;
    }
    if (!f_start_valid) {
      f_start = derivative(t, x);
      f_start_valid = true;
    }
    auto f = [this](double time, const StateVector& s) { return derivative(time, s); };
    for (;;) {
      const double h = std::min({h_try, limit - t, sc.sim.max_dt});
      const Dopri5Result r = dopri5_step(f, t, x, f_start, h, sc.sim.rtol, sc.sim.atol);
      if (!std::isfinite(r.error) || r.error > 1.0) {
        h_try = h * (std::isfinite(r.error) ? dopri5_factor(r.error) : 0.2);
        if (h_try < 1e-14) throw DivergenceError(describe_state(t, x) + " (step size underflow)");
        continue;
      }
      check(r.x, t + h);
      t_prev = t;
      x_prev = x;
      f_prev = f_start;
      x = r.x;
      t = (limit - (t + h) <= eps) ? limit : t + h;
      f_start = r.f_end;
      ++steps;
      const double grown = h * dopri5_factor(r.error);
      h_try = h < h_try ? std::max(h_try, grown) : grown;  // a step cut short says little
      return;
    }
  }

  // The state at `when` ∈ [t_prev, t] by interpolation inside the last step.
  StateVector state_at(double when) const {
    if (when >= t || t <= t_prev) return x;
    return hermite(x_prev, f_prev, x, f_start, t - t_prev, (when - t_prev) / (t - t_prev));
  }

  Sample sample() const { return sample_at(t, x); }

  Sample sample_at(double time, const StateVector& state) const {
    const PlantInput u = input_at(time);
    const PlantTorques q = plant_torques(time, state, u, model);
    Sample s;
    s.t = time;
    s.theta = state[kTheta];
    s.omega = state[kOmega];
    s.theta_pm = state[kThetaPm];
    s.omega_pm = state[kOmegaPm];
    s.theta1 = state[kTheta1];
    s.K = q.K;
    s.T_pm = u.T_pm;
    s.T_a = q.T_a;
    s.T_vs = q.T_vs;
    s.T_f = q.T_f;
    s.T_g = q.T_g;
    s.T_d = q.T_d;
    if (controller) {
      s.theta_d = reference.theta_d;
      s.e1 = command.terms.e1;
      s.s1 = command.terms.s1;
      s.T_d_hat = command.terms.T_d_hat;
      s.T_a_star = command.terms.T_a_star;
    }
    return s;
  }

  Sample advance() {
    if (outputs >= max_outputs) return sample();
    ++outputs;
    clear_upper_simd_state();  // the caller may be a thread that just ran AVX code
    if (sc.sim.integrator == IntegratorType::kRk4) {
      const std::size_t target = outputs * steps_per_output;
      while (steps < target) step_rk4();
      check(x, t);
      return sample();
    }
    const double when = static_cast<double>(outputs) * sc.sim.output_dt;
    while (t < when - 1e-12 * std::max(1.0, when)) step_dopri5();
    return sample_at(when, state_at(when));
  }
};

ValidatedScenario ValidatedScenario::check(Scenario s, const std::string& origin) {
  validate(s, origin);
  checks.fetch_add(1, std::memory_order_relaxed);
  return ValidatedScenario(std::move(s));
}

std::uint64_t ValidatedScenario::checks_made() {
  return checks.load(std::memory_order_relaxed);
}

Simulation::Simulation(const Scenario& scenario)
    : Simulation(ValidatedScenario::check(scenario, scenario.name)) {}
Simulation::Simulation(const ValidatedScenario& scenario)
    : impl_(std::make_unique<Impl>(scenario)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

const Scenario& Simulation::scenario() const {
  return impl_->sc;
}
double Simulation::time() const {
  return impl_->t;
}
bool Simulation::finished() const {
  return impl_->outputs >= impl_->max_outputs;
}
std::size_t Simulation::steps() const {
  return impl_->steps;
}
Sample Simulation::advance() {
  return impl_->advance();
}
Sample Simulation::current() const {
  return impl_->sample();
}
void Simulation::reset() {
  impl_->reset();
}

void Simulation::update_scenario(const Scenario& s) {
  Scenario next = s;
  next.sim = impl_->sc.sim;  // integrator, step and duration are fixed for a run
  next.initial = impl_->sc.initial;
  update_scenario(ValidatedScenario::check(std::move(next), s.name));
}

void Simulation::update_scenario(const ValidatedScenario& s) {
  if (!same_run_settings(s.get(), impl_->sc)) {
    update_scenario(s.get());
    return;
  }
  Impl& m = *impl_;
  const int old_delay = m.sc.loop.delay_periods;
  const bool estimator_kept = same_estimator(m.sc.loop, s.get().loop);
  m.sc = s.get();
  m.configure();
  // The ring's slots depend on the delay: a new delay starts from an empty pipe.
  if (m.sc.loop.delay_periods != old_delay) m.in_flight.fill(Command{});
  // Counts of another resolution (or another filter) make the last sample meaningless.
  if (!estimator_kept) m.omega_est = m.omega_pm_est = velocity_estimator(m.sc.loop);
  if (!m.sc.closed_loop()) {
    m.controller.reset();
    m.command = m.applied = Command{};
  } else if (!m.controller) {
    m.controller = make_controller(m.sc.controller, controller_model(m.sc));
  } else {
    // Another law type switches the running controller (its observer restarts at zero).
    m.controller->set_gains(m.sc.controller);
    m.controller->set_model(controller_model(m.sc));
  }
  m.f_start_valid = false;
}

std::vector<Sample> run(const Scenario& scenario) {
  Simulation sim(scenario);
  std::vector<Sample> out;
  // A bounded guess: a duration of 1e5 s at 1 ms would otherwise reserve 14 GB before the first
  // step (and a NaN or negative ratio converts to anything).
  const double expected = scenario.sim.duration / scenario.sim.output_dt + 2.0;
  out.reserve(expected >= 0.0 && expected < static_cast<double>(kRunReserveSamples)
                  ? static_cast<std::size_t>(expected)
                  : kRunReserveSamples);
  out.push_back(sim.current());
  while (!sim.finished()) out.push_back(sim.advance());
  return out;
}

std::size_t run_streamed(const Scenario& scenario, const SampleCallback& sink) {
  Simulation sim(scenario);
  std::size_t n = 1;
  sink(sim.current());
  for (; !sim.finished(); ++n) sink(sim.advance());
  return n;
}

}  // namespace vsa
