#include "vsa/hardware/virtual_rig.hpp"

#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cmath>
#include <deque>
#include <random>

#include "vsa/core/plant.hpp"
#include "vsa/core/rk4.hpp"
#include "vsa/core/simd_state.hpp"

namespace vsa::hw {

namespace {
using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

struct VirtualRig::Impl {
  Impl(const Scenario& s, std::unique_ptr<Transport> tr, RigOptions o, std::atomic<bool>& silent)
      : sc(s), model(plant_model(s)), transport(std::move(tr)), opt(o), silent_(silent), timer(io) {
    x = s.initial;
    if (opt.noise_rad < 0) opt.noise_rad = s.loop.noise_rad;
    if (opt.noise_rad_s < 0) opt.noise_rad_s = s.loop.noise_rad_s;
    if (opt.encoder_bits < 0) opt.encoder_bits = s.loop.encoder_bits;
    rng.seed(s.loop.seed + 17);
    set_rate(opt.telemetry_rate_hz);
  }

  // The transport's descriptor is registered with io: it must go first.
  ~Impl() {
    timer.cancel();
    transport.reset();
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void set_rate(unsigned hz) {
    rate_hz = std::clamp(hz, 1u, 20000u);
    period = std::chrono::nanoseconds(1'000'000'000LL / rate_hz);
    steps_per_tick = std::max<long>(1, std::lround(1.0 / rate_hz / opt.h));
  }

  void begin() {
    transport->open(io);
    transport->set_impairments(opt.impairments);
    transport->async_read([this](const proto::Message& m) { on_message(m); },
                          [this](const std::string& e) {
                            std::lock_guard<std::mutex> lock(mu);
                            st.error = e;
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
      if (opt.lockstep && awaiting_command && !silent_ &&
          Clock::now() - telemetry_sent_at < std::chrono::duration<double>(opt.watchdog_s)) {
        // Wait for the command; the grid of deadlines stays, so that a late tick is caught up
        // and the rig's clock keeps pace with the host's (it only lags while commands are late).
        arm_timer_at(Clock::now() + std::chrono::microseconds(50));
        return;
      }
      tick(true);
      // Deadlines stay on the grid of the first one (no drift). In real time, one that passed
      // more than half a period ago is skipped and counted (the thread was late; the host sees a
      // missed cycle), not caught up with a burst of stale telemetry — but the plant and the
      // rig's clock go on through it, as a real plant and a hardware clock would.
      next_tick += period;
      const auto late = Clock::now() - next_tick;
      if (!opt.lockstep && late > period / 2) {
        const auto skipped = (late - period / 2) / period + 1;
        overruns += static_cast<std::uint64_t>(skipped);
        next_tick += skipped * period;
        for (auto i = skipped; i > 0; --i) tick(false);
      }
      arm_timer();
    });
  }

  void on_message(const proto::Message& m) {
    if (silent_) return;
    switch (m.type) {
      case proto::MsgType::kHello: {
        set_rate(m.hello.telemetry_rate_hz);
        connected = true;
        send(proto::make_message(info()));
        break;
      }
      case proto::MsgType::kCommand:
        on_command(m.command);
        break;
      case proto::MsgType::kHeartbeat:
        break;  // keeps nothing alive but the link
      default:
        break;  // rig → host messages are not for us
    }
  }

  proto::RigInfo info() const {
    proto::RigInfo r;
    r.telemetry_rate_hz = static_cast<std::uint16_t>(rate_hz);
    r.encoder_bits = static_cast<std::uint8_t>(std::clamp(opt.encoder_bits, 0, 31));
    r.torque_limit_cNm =
        static_cast<std::uint16_t>(std::clamp(opt.torque_limit_Nm * 1e2, 0.0, 65535.0));
    r.watchdog_ms =
        static_cast<std::uint16_t>(std::clamp(std::lround(opt.watchdog_s * 1e3), 1L, 65535L));
    r.angle_limit_mrad =
        static_cast<std::uint16_t>(std::clamp(opt.angle_limit_rad * 1e3, 0.0, 65535.0));
    r.velocity_limit_cradps =
        static_cast<std::uint16_t>(std::clamp(opt.velocity_limit_rad_s * 1e2, 0.0, 65535.0));
    return r;
  }

  void on_command(const proto::Command& c) {
    ++commands;
    ticks_since_command = 0;
    awaiting_command = false;
    last_command_time = t;
    last_cmd_seq = c.seq;
    const bool want = (c.flags & proto::kCmdEnable) != 0;
    if (!want) {
      // A disable clears latched faults: the host has seen them and made the rig safe.
      enabled = false;
      faults = 0;
      T_pm = 0.0;
      T_sm = 0.0;
      return;
    }
    if (faults != 0) return;  // latched until the host disables
    enabled = true;
    double T = c.torque_pm * proto::kTorqueScale;
    limited = false;
    if (opt.torque_limit_Nm > 0 && std::abs(T) > opt.torque_limit_Nm) {
      T = std::copysign(opt.torque_limit_Nm, T);
      limited = true;
    }
    T_pm = T;
    stiffness_active = (c.flags & proto::kCmdStiffnessValid) != 0;
    T_sm = stiffness_active ? c.torque_sm * proto::kTorqueScale : 0.0;
  }

  void trip(std::uint8_t bit, proto::FaultCode code, std::int16_t detail) {
    const bool was = enabled;
    enabled = false;
    T_pm = 0.0;
    T_sm = 0.0;
    faults = static_cast<std::uint8_t>(faults | bit);
    if (bit == proto::kFaultWatchdog && was) {
      ++watchdog_trips;
      last_trip_time = t;
    }
    proto::Fault f;
    f.code = static_cast<std::uint8_t>(code);
    f.faults = faults;
    f.rig_time_us = rig_time_us();
    f.detail = detail;
    if (connected && !silent_) send(proto::make_message(f));  // a hung rig says nothing
  }

  std::uint32_t rig_time_us() const {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround(t * 1e6)));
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
    if (!finite) {  // a broken plant is a broken encoder as far as the host can tell
      x = sc.initial;
      trip(proto::kFaultEncoder, proto::FaultCode::kEncoder, 0);
    }
  }

  double noisy(double v, double sigma) {
    if (sigma <= 0) return v;
    return v + sigma * std::normal_distribution<double>(0.0, 1.0)(rng);
  }
  double quantized(double v) const {
    if (opt.encoder_bits <= 0) return v;
    const double q = 2.0 * kPi / std::ldexp(1.0, opt.encoder_bits);
    return q * std::round(v / q);
  }

  // One period of the firmware: watchdog, plant, limits, and (if `report`) a telemetry frame.
  void tick(bool report) {
    if (silent_) {
      // A hung rig: the drive stops too (it has its own watchdog), nothing is sent.
      if (enabled && ++ticks_since_command > watchdog_ticks()) {
        trip(proto::kFaultWatchdog, proto::FaultCode::kWatchdog,
             static_cast<std::int16_t>(last_cmd_seq));
      }
      integrate();
      publish();
      return;
    }
    if (enabled && ++ticks_since_command > watchdog_ticks()) {
      trip(proto::kFaultWatchdog, proto::FaultCode::kWatchdog,
           static_cast<std::int16_t>(last_cmd_seq));
    }
    integrate();
    if (opt.angle_limit_rad > 0 && std::abs(x[kTheta]) > opt.angle_limit_rad && enabled) {
      trip(proto::kFaultAngleLimit, proto::FaultCode::kAngleLimit,
           static_cast<std::int16_t>(std::clamp(x[kTheta] * 1e3, -32768.0, 32767.0)));
    }
    if (opt.velocity_limit_rad_s > 0 && std::abs(x[kOmega]) > opt.velocity_limit_rad_s && enabled) {
      trip(proto::kFaultVelocityLimit, proto::FaultCode::kVelocityLimit,
           static_cast<std::int16_t>(std::clamp(x[kOmega] * 1e2, -32768.0, 32767.0)));
    }
    if (report && (connected || opt.stream_before_hello)) {
      proto::Telemetry tm;
      tm.seq = tlm_seq++;
      tm.cmd_seq = last_cmd_seq;
      tm.rig_time_us = rig_time_us();
      tm.theta = proto::to_fixed32(quantized(noisy(x[kTheta], opt.noise_rad)), proto::kAngleScale);
      tm.omega = proto::to_fixed32(noisy(x[kOmega], opt.noise_rad_s), proto::kVelocityScale);
      tm.theta_pm =
          proto::to_fixed32(quantized(noisy(x[kThetaPm], opt.noise_rad)), proto::kAngleScale);
      tm.omega_pm = proto::to_fixed32(noisy(x[kOmegaPm], opt.noise_rad_s), proto::kVelocityScale);
      tm.torque_pm = proto::to_fixed16(T_pm, proto::kTorqueScale);
      tm.status = static_cast<std::uint8_t>(
          (enabled ? proto::kStatusEnabled : 0) |
          ((faults & proto::kFaultWatchdog) != 0 ? proto::kStatusWatchdog : 0) |
          (limited && enabled ? proto::kStatusTorqueLimited : 0) |
          (stiffness_active && enabled ? proto::kStatusStiffnessActive : 0));
      tm.faults = faults;
      const long delay_ticks = std::lround(std::ceil(opt.latency_s * rate_hz - 1e-9));
      awaiting_command = true;
      telemetry_sent_at = Clock::now();
      if (delay_ticks <= 0) {
        send(proto::make_message(tm));
      } else {
        delayed.push_back({tick_count + delay_ticks, tm});
      }
    }
    while (!delayed.empty() && delayed.front().due <= tick_count) {
      send(proto::make_message(delayed.front().tm));
      delayed.pop_front();
    }
    ++tick_count;
    publish();
  }

  void send(const proto::Message& m) {
    try {
      transport->write(m);
      if (m.type == proto::MsgType::kTelemetry) ++telemetry_sent;
    } catch (const TransportError& e) {
      std::lock_guard<std::mutex> lock(mu);
      st.error = e.what();
      io.stop();
    }
  }

  // The watchdog counts the rig's own periods, as firmware does: a host that stalls the
  // simulation (a loaded machine) stalls its clock too and does not trip it falsely.
  std::uint64_t watchdog_ticks() const {
    return static_cast<std::uint64_t>(std::max(1L, std::lround(opt.watchdog_s * rate_hz)));
  }

  void publish() {
    std::lock_guard<std::mutex> lock(mu);
    st.connected = connected;
    st.enabled = enabled;
    st.rig_time = t;
    st.T_pm = T_pm;
    st.theta = x[kTheta];
    st.faults = faults;
    st.commands = commands;
    st.telemetry_sent = telemetry_sent;
    st.watchdog_trips = watchdog_trips;
    st.last_command_time = last_command_time;
    st.last_trip_time = last_trip_time;
    st.overruns = overruns;
    st.max_step_compute_s = max_compute;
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
  std::chrono::nanoseconds period{1'000'000};
  unsigned rate_hz = 1000;
  long steps_per_tick = 1000;

  StateVector x{};
  double t = 0.0;
  std::uint64_t steps = 0;
  double T_pm = 0.0, T_sm = 0.0;
  bool enabled = false, connected = false, limited = false, stiffness_active = false;
  std::uint8_t faults = 0;
  std::uint16_t tlm_seq = 0, last_cmd_seq = 0;
  std::uint64_t commands = 0, telemetry_sent = 0, watchdog_trips = 0, overruns = 0;
  std::uint64_t tick_count = 0, ticks_since_command = 0;
  double max_compute = 0.0, last_command_time = 0.0, last_trip_time = 0.0;
  std::mt19937 rng{1};
  struct Delayed {
    std::uint64_t due;
    proto::Telemetry tm;
  };
  std::deque<Delayed> delayed;

  mutable std::mutex mu;
  RigStatus st;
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
    std::lock_guard<std::mutex> lock(impl_->mu);
    impl_->st.running = false;
  });
}

void VirtualRig::stop() {
  if (!thread_.joinable()) return;
  boost::asio::post(impl_->io, [this] {
    impl_->T_pm = 0.0;
    impl_->enabled = false;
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

VirtualRigOnPty::VirtualRigOnPty(const Scenario& scenario, RigOptions options, bool slcan)
    : port_(pty_.slave_path()) {
  auto t = slcan
               ? make_slcan_fd_transport(pty_.release_master(), "virtual-rig", SlcanRole::kAdapter)
               : make_fd_transport(pty_.release_master(), "virtual-rig");
  rig_ = std::make_unique<VirtualRig>(scenario, std::move(t), options);
  rig_->start();
}

}  // namespace vsa::hw
