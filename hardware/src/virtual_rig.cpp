#include "vsa/hardware/virtual_rig.hpp"

#include <sys/socket.h>

#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <random>

#include "vsa/core/plant.hpp"
#include "vsa/core/rk4.hpp"
#include "vsa/core/simd_state.hpp"
#include "vsa/rig/rig_core.hpp"
#include "vsa/rig/rig_port.hpp"

namespace vsa::hw {

namespace {
using Clock = std::chrono::steady_clock;

// The options with the scenario's loop filling in what was left at "< 0".
RigOptions resolved(RigOptions o, const Scenario& s) {
  if (o.noise_rad < 0) o.noise_rad = s.loop.noise_rad;
  if (o.noise_rad_s < 0) o.noise_rad_s = s.loop.noise_rad_s;
  if (o.encoder_bits < 0) o.encoder_bits = s.loop.encoder_bits;
  return o;
}

rig::RigConfig core_config(const RigOptions& o, const Scenario& s) {
  rig::RigConfig c;
  c.telemetry_rate_hz = o.telemetry_rate_hz;
  c.watchdog_us = static_cast<std::uint32_t>(std::clamp(o.watchdog_s * 1e6, 0.0, 4.0e9));
  c.torque_limit_Nm = o.torque_limit_Nm;
  c.angle_limit_rad = o.angle_limit_rad;
  c.velocity_limit_rad_s = o.velocity_limit_rad_s;
  c.encoder_bits = o.encoder_bits;
  c.velocity_cutoff_Hz = o.velocity_cutoff_Hz;
  c.stream_before_hello = o.stream_before_hello;
  // The on-rig controller's nominal model is the scenario's, as in the simulation; its stiffness
  // for T_vs comes with the host's upload.
  const ControllerModel m = controller_model(s);
  c.model.J = m.J;
  c.model.C = m.C;
  c.model.mgL = m.mgL;
  c.model.K_a = m.K_a;
  c.model.C_a = m.C_a;
  c.model.J_pm = m.J_pm;
  c.model.C_pm = m.C_pm;
  return c;
}
}  // namespace

// The host side of the virtual rig, and the rig core's port onto the simulated plant: encoder
// counts from the plant state (with the injected noise), torque into the plant's input, the
// plant's own time as the rig's µs clock, messages onto the transport (with the injected
// latency). Every firmware rule is the rig core's.
struct VirtualRig::Impl final : rig::RigPort {
  Impl(const Scenario& s, std::unique_ptr<Transport> tr, RigOptions o, std::atomic<bool>& silent)
      : sc(s),
        model(plant_model(s)),
        transport(std::move(tr)),
        opt(resolved(o, s)),
        silent_(silent),
        timer(io),
        core(*this, core_config(opt, s)) {
    x = s.initial;
    rng.seed(noise_seed());
    sync_rate();
  }

  // The transport's descriptor is registered with io: it must go first.
  ~Impl() {
    timer.cancel();
    transport.reset();
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // The pacing follows the rate the core negotiated. On-rig, the plant integrates one control
  // period between two control steps of the core, and a timer tick of 1 ms of wall time (or one
  // control period, if longer) runs the control periods it holds: the rig paces itself.
  void sync_rate() {
    if (core.on_rig()) {
      const unsigned control_hz = core.control_rate_hz();
      periods_per_tick = std::max(1u, control_hz / 1000u);
      rate_hz = control_hz / periods_per_tick;
      steps_per_tick = std::max<long>(1, std::lround(1.0 / control_hz / opt.h));
    } else {
      periods_per_tick = 1;
      rate_hz = core.telemetry_rate_hz();
      steps_per_tick = std::max<long>(1, std::lround(1.0 / rate_hz / opt.h));
    }
    period = std::chrono::nanoseconds(1'000'000'000LL / rate_hz);
  }

  void begin() {
    transport->open(io);
    transport->set_impairments(opt.impairments);
    transport->async_read([this](const proto::Message& m) { on_message(m); },
                          [this](const std::string& e) {
                            record_error(e);
                            io.stop();
                          });
    next_tick = Clock::now() + period;
    arm_timer();
    std::lock_guard<std::mutex> lock(mu);
    st.running = true;
  }

  void arm_timer() { arm_timer_at(next_tick); }

  void arm_timer_at(Clock::time_point when) {
    timer.expires_at(when);
    timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      if (opt.lockstep && !core.on_rig() && awaiting_command && !silent_ && !host_let_go) {
        if (Clock::now() - telemetry_sent_at < std::chrono::duration<double>(opt.lockstep_wait_s)) {
          // Wait for the command; the grid of deadlines stays, so that a late tick is caught up
          // and the rig's clock keeps pace with the host's (it only lags while commands are late).
          arm_timer_at(Clock::now() + std::chrono::microseconds(50));
          return;
        }
        host_let_go = true;  // until its next command
        ++lockstep_misses;
      }
      const auto t0 = Clock::now();
      tick(true);
      // The wall time a tick takes, smoothed over ~10 ticks (a slow tick is often just a
      // preemption).
      tick_cost_s += 0.1 * (std::chrono::duration<double>(Clock::now() - t0).count() - tick_cost_s);
      // Deadlines stay on the grid of the first one (no drift). In real time, one that passed
      // more than half a period ago is skipped and counted (the thread was late; the host sees a
      // missed cycle), not caught up with a burst of stale telemetry — but the plant and the
      // rig's clock go on through it, as a real plant and a hardware clock would, as long as the
      // simulation is faster than real time. When a tick costs most of a period (a sanitizer
      // build, a loaded machine), catching up would make the next tick later still — each
      // callback running ever more periods while the host sees a handful of frames a second —
      // so the skipped periods are not run: the rig's clock falls behind the wall clock, as a
      // host can see, and the periods are counted.
      next_tick += period;
      const auto late = Clock::now() - next_tick;
      if (!opt.lockstep && late > period / 2) {
        const auto skipped = (late - period / 2) / period + 1;
        overruns += static_cast<std::uint64_t>(skipped);
        next_tick += skipped * period;
        if (tick_cost_s < 0.75 * std::chrono::duration<double>(period).count()) {
          for (auto i = skipped; i > 0; --i) tick(false);
        } else {
          behind += static_cast<std::uint64_t>(skipped);
        }
      }
      arm_timer();
    });
  }

  void on_message(const proto::Message& m) {
    if (silent_) return;
    const bool was_enabled = core.enabled();
    core.handle(m);
    // The noise restarts at each enable (RigOptions::noise_rad): what the rig measures from an
    // enable on does not depend on how many frames it sent before.
    if (!was_enabled && core.enabled()) rng.seed(noise_seed());
    if (m.type == proto::MsgType::kHello || m.type == proto::MsgType::kMode) sync_rate();
    if (m.type == proto::MsgType::kCommand) {
      awaiting_command = false;
      host_let_go = false;
      last_command_time = t;
    }
  }

  // --- rig::RigPort ---------------------------------------------------------------------------
  rig::EncoderSample read_encoders() override {
    const double q = core.rad_per_count();
    rig::EncoderSample s;
    s.ok = !plant_failed;  // a broken plant is a broken encoder as far as the host can tell
    plant_failed = false;
    s.theta_counts = std::llround(noisy(x[kTheta], opt.noise_rad) / q);
    const double omega = noisy(x[kOmega], opt.noise_rad_s);
    s.theta_pm_counts = std::llround(noisy(x[kThetaPm], opt.noise_rad) / q);
    const double omega_pm = noisy(x[kOmegaPm], opt.noise_rad_s);
    if (opt.velocity == RigVelocity::kPlant) {
      s.has_velocity = true;
      s.omega_rad_s = omega;
      s.omega_pm_rad_s = omega_pm;
    }
    return s;
  }

  void apply_torque(double T_pm_Nm, double T_sm_Nm) override {
    T_pm = T_pm_Nm;
    T_sm = T_sm_Nm;
  }

  std::uint32_t now_us() override {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround(t * 1e6)));
  }

  void send(const proto::Message& m) override {
    if (silent_) return;  // a hung rig says nothing
    if (m.type != proto::MsgType::kTelemetry) {
      write(m);
      return;
    }
    const long delay_ticks = std::lround(std::ceil(opt.latency_s * rate_hz - 1e-9));
    awaiting_command = true;
    telemetry_sent_at = Clock::now();
    if (delay_ticks <= 0) {
      write(m);
    } else {
      delayed.push_back({tick_count + static_cast<std::uint64_t>(delay_ticks), m});
    }
  }
  // ---------------------------------------------------------------------------------------------

  // A failed write ends the sending, not the rig: what the host wrote before it closed (its last
  // words, a disable at zero torque) is still read and obeyed, until the read side fails too.
  // Stopping here lost them when the host closed its end just as the rig wrote a frame (seen on a
  // socket pair, whose writes fail once the peer has closed: the rig stayed enabled at its last
  // torque).
  void write(const proto::Message& m) {
    if (tx_failed) return;
    try {
      transport->write(m);
      if (m.type == proto::MsgType::kTelemetry) ++telemetry_sent;
    } catch (const TransportError& e) {  // caught here: it must not unwind through the core
      tx_failed = true;
      record_error(e.what());
    }
  }

  // The first failure is the one the user is told (the read side usually follows a write's).
  void record_error(const std::string& e) {
    std::lock_guard<std::mutex> lock(mu);
    if (st.error.empty()) st.error = e;
  }

  void integrate() {
    const auto c0 = Clock::now();
    const double h = opt.h;
    clear_upper_simd_state();  // between ticks this thread ran the transport and codec
    for (long i = 0; i < steps_per_tick; ++i) {
      const PlantInput u{T_pm, sc.stiffness_input.value(t) + T_sm, sc.disturbance.value(t)};
      const SineAnchor anchor = SineAnchor::at(x[kTheta]);
      auto f = [&](double time, const StateVector& s) {
        return plant_derivative(time, s, u, model, nullptr, &anchor);
      };
      x = rk4_step(f, t, x, h);
      ++steps;
      t = static_cast<double>(steps) * h;
    }
    const double dt = std::chrono::duration<double>(Clock::now() - c0).count();
    max_compute = std::max(max_compute, dt);
    bool finite = true;
    for (double v : x) finite = finite && std::isfinite(v);
    if (!finite) {
      x = sc.initial;
      plant_failed = true;
    }
  }

  std::uint32_t noise_seed() const { return static_cast<std::uint32_t>(sc.loop.seed + 17); }

  double noisy(double v, double sigma) {
    if (sigma <= 0) return v;
    return v + sigma * std::normal_distribution<double>(0.0, 1.0)(rng);
  }

  // One period of the rig: the core's watchdog, the plant, then the core's limits and (if
  // `report`) its telemetry frame. On-rig: the control periods of one tick, each the watchdog,
  // one control period of the plant and the core's control step at its end; a late tick runs
  // them all the same (the control is the rig's, not the host's or the timer's).
  void tick(bool report) {
    if (core.on_rig()) {
      for (unsigned i = 0; i < periods_per_tick; ++i) {
        core.check_watchdog();  // on-rig: the host's heartbeat
        note_trip();
        integrate();
        core.control_step();
      }
      ++tick_count;
      publish();
      return;
    }
    core.check_watchdog();
    note_trip();
    integrate();
    if (silent_) {
      // A hung rig: the drive stops too (it has its own watchdog), nothing is sent.
      core.finish_period(false);
      publish();
      return;
    }
    core.finish_period(report);
    while (!delayed.empty() && delayed.front().due <= tick_count) {
      write(delayed.front().m);
      delayed.pop_front();
    }
    ++tick_count;
    publish();
  }

  // The rig time of the newest watchdog trip, for the status.
  void note_trip() {
    if (core.watchdog_trips() == trips_seen) return;
    trips_seen = core.watchdog_trips();
    last_trip_time = t;
  }

  void publish() {
    std::lock_guard<std::mutex> lock(mu);
    st.connected = core.connected();
    st.enabled = core.enabled();
    st.rig_time = t;
    st.T_pm = core.torque_pm_Nm();
    st.theta = x[kTheta];
    st.faults = core.faults();
    st.commands = core.commands();
    st.telemetry_sent = telemetry_sent;
    st.watchdog_trips = core.watchdog_trips();
    st.last_command_time = last_command_time;
    st.last_trip_time = last_trip_time;
    st.overruns = overruns;
    st.periods_behind_real_time = behind;
    st.lockstep_misses = lockstep_misses;
    st.max_step_compute_s = max_compute;
    st.on_rig = core.on_rig();
    st.control_steps = core.control_steps();
    st.link = transport->counters();
  }

  Scenario sc;
  PlantModel model;
  std::unique_ptr<Transport> transport;
  RigOptions opt;
  std::atomic<bool>& silent_;
  boost::asio::io_context io;
  boost::asio::steady_timer timer;
  Clock::time_point next_tick{}, telemetry_sent_at{};
  bool awaiting_command = false;
  std::uint64_t lockstep_misses = 0;
  bool tx_failed = false;  // the port failed a write: nothing more is sent
  bool host_let_go =
      false;  // lockstep: the host missed lockstep_wait_s; real time until it answers
  double tick_cost_s = 0.0;  // wall time of a tick, smoothed
  std::chrono::nanoseconds period{1'000'000};
  unsigned rate_hz = 1000;        // timer ticks per second
  unsigned periods_per_tick = 1;  // on-rig: control periods per timer tick
  long steps_per_tick = 1000;     // RK4 steps per (control) period

  StateVector x{};
  double t = 0.0;
  std::uint64_t steps = 0;
  double T_pm = 0.0, T_sm = 0.0;  // N·m, what the core applies: the plant's input
  bool plant_failed = false;
  std::uint64_t telemetry_sent = 0, overruns = 0, behind = 0, trips_seen = 0, tick_count = 0;
  double max_compute = 0.0, last_command_time = 0.0, last_trip_time = 0.0;
  std::mt19937 rng{1};
  struct Delayed {
    std::uint64_t due;
    proto::Message m;
  };
  std::deque<Delayed> delayed;

  mutable std::mutex mu;
  RigStatus st;
  rig::RigCore core;  // last: its port is this object
};

VirtualRig::VirtualRig(const Scenario& scenario, std::unique_ptr<Transport> transport,
                       RigOptions options)
    : impl_(std::make_unique<Impl>(scenario, std::move(transport), options, silent_)) {}

VirtualRig::~VirtualRig() {
  stop();
}

void VirtualRig::start() {
  if (thread_.joinable()) return;
  impl_->begin();
  thread_ = std::thread([this] {
    set_realtime_priority(impl_->opt.realtime_priority);
    impl_->io.run();
    impl_->publish();  // what it did after its last tick (the host's last commands) shows too
    std::lock_guard<std::mutex> lock(impl_->mu);
    impl_->st.running = false;
  });
}

void VirtualRig::stop() {
  if (!thread_.joinable()) return;
  boost::asio::post(impl_->io, [this] {
    impl_->T_pm = 0.0;  // the drive loses power with the rig: the plant gets zero torque
    impl_->T_sm = 0.0;
    impl_->timer.cancel();
    impl_->transport->close();
    impl_->io.stop();
  });
  thread_.join();
}

RigStatus VirtualRig::status() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->st;
}

void VirtualRig::close_port() {
  boost::asio::post(impl_->io, [this] {
    impl_->timer.cancel();
    impl_->transport->close();
    impl_->io.stop();
  });
}

VirtualRigInProcess::VirtualRigInProcess(const Scenario& scenario, RigOptions options, bool slcan,
                                         unsigned can_bitrate) {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    throw TransportError(std::string("virtual rig: socketpair: ") + std::strerror(errno));
  }
  // Each transport owns its descriptor from here on (a throw below closes both).
  std::unique_ptr<Transport> rig_end;
  if (slcan) {
    rig_end = make_slcan_fd_transport(sv[0], "virtual-rig", SlcanRole::kAdapter);
    host_ = make_slcan_fd_transport(sv[1], kHostLinkName, SlcanRole::kHost, can_bitrate);
  } else {
    rig_end = make_fd_transport(sv[0], "virtual-rig");
    host_ = make_fd_transport(sv[1], kHostLinkName);
  }
  rig_ = std::make_unique<VirtualRig>(scenario, std::move(rig_end), options);
  rig_->start();
}

VirtualRigOnPty::VirtualRigOnPty(const Scenario& scenario, RigOptions options, bool slcan)
    : port_(pty_.slave_path()) {
  auto t = slcan
               ? make_slcan_fd_transport(pty_.release_master(), "virtual-rig", SlcanRole::kAdapter)
               : make_fd_transport(pty_.release_master(), "virtual-rig");
  rig_ = std::make_unique<VirtualRig>(scenario, std::move(t), options);
  rig_->start();
}

}  // namespace vsa::hw
