#include "vsa/hardware/bench.hpp"

#include <algorithm>
#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace vsa::hw {

std::string to_string(BenchState s) {
  switch (s) {
    case BenchState::kStopped:
      return "stopped";
    case BenchState::kConnecting:
      return "connecting";
    case BenchState::kDisarmed:
      return "disarmed";
    case BenchState::kArmed:
      return "armed";
    case BenchState::kEStopped:
      return "e-stopped";
    case BenchState::kError:
      return "error";
  }
  return "?";
}

std::string to_string(DisarmReason r) {
  switch (r) {
    case DisarmReason::kNone:
      return "none";
    case DisarmReason::kUser:
      return "user";
    case DisarmReason::kWatchdog:
      return "host watchdog";
    case DisarmReason::kEStop:
      return "e-stop";
    case DisarmReason::kAngleLimit:
      return "angle limit";
    case DisarmReason::kVelocityLimit:
      return "velocity limit";
    case DisarmReason::kRigFault:
      return "rig fault";
    case DisarmReason::kController:
      return "controller";
    case DisarmReason::kLinkError:
      return "link error";
    case DisarmReason::kStopped:
      return "stopped";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

double us_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

// Histogram of microsecond values: 1 µs bins below 4096 µs, 64 µs bins up to ~1 s. Constant
// time per value on the control thread; percentiles are read off it in a snapshot.
class Histogram {
 public:
  void add(double us) {
    if (!(us >= 0)) us = 0;
    max_ = std::max(max_, us);
    ++count_;
    ++bins_[index(us)];
  }
  Percentiles percentiles() const {
    Percentiles p;
    p.count = count_;
    p.max = max_;
    if (count_ == 0) return p;
    p.p50 = quantile(0.50);
    p.p99 = quantile(0.99);
    return p;
  }

 private:
  static constexpr std::size_t kFine = 4096, kCoarse = 64, kBins = kFine + 16384;
  static std::size_t index(double us) {
    const auto u = static_cast<std::size_t>(us);
    if (u < kFine) return u;
    return std::min(kBins - 1, kFine + (u - kFine) / kCoarse);
  }
  static double value(std::size_t i) {
    if (i < kFine) return static_cast<double>(i) + 0.5;
    return static_cast<double>(kFine + (i - kFine) * kCoarse) + kCoarse / 2.0;
  }
  double quantile(double q) const {
    const auto target = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_)));
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < kBins; ++i) {
      seen += bins_[i];
      if (seen >= target) return std::min(value(i), max_);
    }
    return max_;
  }
  std::vector<std::uint32_t> bins_ = std::vector<std::uint32_t>(kBins, 0);
  std::uint64_t count_ = 0;
  double max_ = 0.0;
};

// Latest-value mailbox: writers overwrite, the control thread takes the newest (or nothing).
template <class T>
class Mailbox {
 public:
  void put(const T& v) {
    std::lock_guard<std::mutex> lock(mu_);
    value_ = v;
    full_.store(true, std::memory_order_release);
  }
  bool take(T& out) {
    if (!full_.load(std::memory_order_acquire)) return false;
    std::lock_guard<std::mutex> lock(mu_);
    if (!value_) return false;
    out = *value_;
    value_.reset();
    full_.store(false, std::memory_order_release);
    return true;
  }

 private:
  std::mutex mu_;
  std::optional<T> value_;
  std::atomic<bool> full_{false};
};

}  // namespace

struct BenchLoop::Impl {
  Impl(std::unique_ptr<Transport> t, std::unique_ptr<Controller> c, BenchConfig cfg,
       std::atomic<BenchState>& state)
      : transport(std::move(t)),
        controller(std::move(c)),
        config(cfg),
        state_(state),
        ring(std::max<std::size_t>(cfg.sample_ring, 16)),
        watchdog_timer(io),
        handshake_timer(io),
        stats_timer(io),
        control_timer(io) {
    if (!controller) throw std::invalid_argument("BenchLoop needs a controller");
    if (config.watchdog_periods < 1) throw std::invalid_argument("watchdog_periods must be ≥ 1");
    set_nominal_rate(config.telemetry_rate_hz);
    reference = config.reference;
    sent_valid.fill(false);
  }

  void set_nominal_rate(unsigned hz) {
    nominal_hz = std::max(1u, hz);
    nominal_us = 1e6 / nominal_hz;
  }

  // ---- control thread ------------------------------------------------------------------------

  void begin() {
    t_start = Clock::now();
    transport->open(io);
    transport->async_read([this](const proto::Message& m) { on_message(m); },
                          [this](const std::string& e) { on_link_error(e); });
    set_state(BenchState::kConnecting);
    handshake_deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(config.handshake_timeout_s));
    send_hello();
    arm_stats_timer();
  }

  void send_hello() {
    if (handshake) return;
    if (Clock::now() > handshake_deadline) {
      fail("no answer to the handshake from " + transport->describe() + " within " +
           std::to_string(config.handshake_timeout_s) +
           " s (rig powered and connected? right port, baud, interface?)");
      return;
    }
    proto::Hello h;
    h.telemetry_rate_hz =
        static_cast<std::uint16_t>(std::clamp(config.telemetry_rate_hz, 1u, 20000u));
    write(proto::make_message(h));
    handshake_timer.expires_after(std::chrono::milliseconds(100));
    handshake_timer.async_wait([this](const boost::system::error_code& ec) {
      if (!ec) send_hello();
    });
  }

  void arm_stats_timer() {
    stats_timer.expires_after(std::chrono::milliseconds(250));
    stats_timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      publish_stats();
      arm_stats_timer();
    });
  }

  void arm_watchdog() {
    const auto timeout = std::chrono::microseconds(
        static_cast<long long>(std::ceil(nominal_us * config.watchdog_periods)));
    watchdog_timer.expires_after(timeout);
    watchdog_timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      on_watchdog();
    });
  }

  void on_message(const proto::Message& m) {
    switch (m.type) {
      case proto::MsgType::kRigInfo:
        if (!handshake) {
          handshake = true;
          rig = m.rig_info;
          set_nominal_rate(rig.telemetry_rate_hz);
          if (!(config.limits.torque_Nm > 0)) {
            config.limits.torque_Nm = rig.torque_limit_cNm > 0 ? rig.torque_limit_cNm * 0.01 : 10.0;
          }
          handshake_timer.cancel();
          set_state(BenchState::kDisarmed);
          arm_watchdog();
          if (config.pacing == BenchPacing::kHostTimer) start_control_timer();
          std::lock_guard<std::mutex> lock(mu);
          status_.handshake = true;
          status_.rig = rig;
        }
        break;
      case proto::MsgType::kTelemetry:
        if (handshake) cycle(m.telemetry);
        break;
      case proto::MsgType::kFault: {
        std::string text = "rig fault code " + std::to_string(m.fault.code) + " (bits 0x" +
                           std::to_string(m.fault.faults) + ")";
        if (state_ == BenchState::kArmed) disarm_now(DisarmReason::kRigFault, text);
        break;
      }
      default:
        break;
    }
  }

  void on_watchdog() {
    stale = true;
    const std::string text = "no valid telemetry for " + std::to_string(config.watchdog_periods) +
                             " periods (" +
                             std::to_string(nominal_us * config.watchdog_periods / 1000.0) + " ms)";
    if (state_ == BenchState::kArmed) {
      disarm_now(DisarmReason::kWatchdog, text);
    } else {
      set_message(text);
    }
    send_zero_and_record();
  }

  void on_link_error(const std::string& e) {
    const bool was_armed = state_ == BenchState::kArmed;
    {
      std::lock_guard<std::mutex> lock(mu);
      status_.reason = was_armed ? DisarmReason::kLinkError : status_.reason;
      status_.message = e;
    }
    set_state(BenchState::kError);
    shutdown_io();
  }

  void fail(const std::string& why) {
    set_message(why);
    set_state(BenchState::kError);
    shutdown_io();
  }

  void shutdown_io() {
    watchdog_timer.cancel();
    handshake_timer.cancel();
    stats_timer.cancel();
    control_timer.cancel();
    publish_stats();
    io.stop();
  }

  void handle_requests() {
    if (estop_req.exchange(false)) {
      if (state_ == BenchState::kArmed || state_ == BenchState::kDisarmed) {
        const bool was = state_ == BenchState::kArmed;
        set_state(BenchState::kEStopped);
        set_reason(DisarmReason::kEStop, was ? "e-stop while armed" : "e-stop");
      }
      arm_req = false;
    }
    if (clear_estop_req.exchange(false) && state_ == BenchState::kEStopped) {
      set_state(BenchState::kDisarmed);
    }
    if (disarm_req.exchange(false) && state_ == BenchState::kArmed) {
      disarm_now(DisarmReason::kUser, "disarmed by the user");
    }
  }

  void disarm_now(DisarmReason why, const std::string& text) {
    set_state(BenchState::kDisarmed);
    set_reason(why, text);
  }

  void cycle(const proto::Telemetry& tm) {
    const auto now = Clock::now();
    if (have_seq) {
      const auto d = static_cast<std::int16_t>(static_cast<std::uint16_t>(tm.seq - last_seq));
      if (d <= 0) {
        ++stats.out_of_order;
        return;
      }
      stats.dropped += static_cast<std::uint64_t>(d - 1);
    }
    const bool first = !have_seq;
    have_seq = true;
    last_seq = tm.seq;
    stale = false;
    arm_watchdog();
    ++stats.telemetry;

    BenchSample s;
    s.host_time = std::chrono::duration<double>(now - t_start).count();
    if (!first) {
      s.period_us = us_between(last_rx, now);
      period_hist.add(s.period_us);
      jitter_hist.add(std::abs(s.period_us - nominal_us));
      // Every nominal period that passed without telemetry is a missed cycle (as with host-timer
      // pacing): a 50 ms gap at 1 kHz is 49 missed cycles, not one.
      if (s.period_us > 1.5 * nominal_us) {
        stats.missed_cycles +=
            static_cast<std::uint64_t>(std::lround(s.period_us / nominal_us)) - 1;
      }
      rig_time += static_cast<std::uint32_t>(tm.rig_time_us - last_rig_us) * proto::kTimeScale;
    } else {
      first_rx = now;
      rig_time = tm.rig_time_us * proto::kTimeScale;
    }
    const double dt = first ? 1.0 / nominal_hz : std::max(1e-9, rig_time - last_rig_time);
    last_rx = now;
    last_rig_us = tm.rig_time_us;
    last_rig_time = rig_time;

    if (tm.cmd_seq != last_echo && sent_valid[tm.cmd_seq]) {
      s.rtt_us = us_between(sent_at[tm.cmd_seq], now);
      rtt_hist.add(s.rtt_us);
      sent_valid[tm.cmd_seq] = false;
    }
    last_echo = tm.cmd_seq;

    if (config.pacing == BenchPacing::kHostTimer) {
      pending_tm = tm;  // the newest wins; the control timer uses it
      pending_sample = s;
      pending_dt = dt;
      have_pending = true;
      return;
    }
    control(tm, s, dt, now);
  }

  // Host-timer pacing: one command per period from a steady timer, with the newest telemetry.
  void start_control_timer() {
    next_control = Clock::now() + period();
    arm_control_timer();
  }
  Clock::duration period() const {
    return std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / nominal_hz));
  }
  void arm_control_timer() {
    control_timer.expires_at(next_control);
    control_timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      if (have_pending) {
        have_pending = false;
        control(pending_tm, pending_sample, pending_dt, Clock::now());
      } else if (have_seq) {
        ++stats.missed_cycles;  // no fresh telemetry this period: hold the last command
        send_command(state_ == BenchState::kArmed, state_ == BenchState::kArmed ? last_T : 0.0);
      }
      next_control += period();
      const auto now = Clock::now();
      if (now > next_control + period()) next_control = now + period();
      arm_control_timer();
    });
  }

  void control(const proto::Telemetry& tm, BenchSample s, double dt, Clock::time_point now) {
    Measurement y;
    y.t = rig_time;
    y.theta = tm.theta * proto::kAngleScale;
    y.omega = tm.omega * proto::kVelocityScale;
    y.theta_pm = tm.theta_pm * proto::kAngleScale;
    y.omega_pm = tm.omega_pm * proto::kVelocityScale;

    handle_requests();
    ControllerGains g;
    if (gains_box.take(g)) {
      try {
        controller->set_gains(g);
        ++gain_updates;
        GainChange change;
        change.host_time = s.host_time;
        change.rig_time = rig_time;
        change.t = state_ == BenchState::kArmed ? rig_time - t_arm : 0.0;
        change.gains = g;
        std::lock_guard<std::mutex> lock(mu);
        gain_history.push_back(change);
      } catch (const std::exception& e) {
        set_message(std::string("gains rejected: ") + e.what());
      }
    }
    Reference ref;
    if (reference_box.take(ref)) reference = ref;

    // An arm request waits (a few cycles) until the rig has cleared latched faults: the disable
    // commands sent while disarmed clear them.
    if (tm.faults == 0 && arm_req.exchange(false) && state_ == BenchState::kDisarmed && !stale) {
      controller->reset();
      t_arm = rig_time;
      rig_enabled_seen = false;
      set_state(BenchState::kArmed);
      set_reason(DisarmReason::kNone, "armed");
    }

    double T = 0.0;
    if (state_ == BenchState::kArmed) {
      const bool rig_on = (tm.status & proto::kStatusEnabled) != 0;
      if (std::abs(y.theta) > config.limits.angle_rad) {
        disarm_now(DisarmReason::kAngleLimit,
                   "|theta| = " + std::to_string(std::abs(y.theta)) + " rad above the limit");
      } else if (std::abs(y.omega) > config.limits.velocity_rad_s) {
        disarm_now(DisarmReason::kVelocityLimit,
                   "|omega| = " + std::to_string(std::abs(y.omega)) + " rad/s above the limit");
      } else if (tm.faults != 0 || (rig_enabled_seen && !rig_on)) {
        disarm_now(DisarmReason::kRigFault, "rig reports faults 0x" + std::to_string(tm.faults) +
                                                (rig_on ? "" : ", drive disabled"));
      }
      if (rig_on) rig_enabled_seen = true;
    }
    if (state_ == BenchState::kArmed) {
      s.t = rig_time - t_arm;
      const ReferenceSample r = reference.sample(s.t);
      try {
        const Command c = controller->update(y, r, dt);
        s.theta_d = r.theta_d;
        s.e1 = c.terms.e1;
        s.s1 = c.terms.s1;
        s.T_d_hat = c.terms.T_d_hat;
        if (!std::isfinite(c.T_pm)) {
          disarm_now(DisarmReason::kController, "controller returned a non-finite torque");
        } else {
          T = std::clamp(c.T_pm, -config.limits.torque_Nm, config.limits.torque_Nm);
          s.saturated = c.saturated || T != c.T_pm;
        }
      } catch (const std::exception& e) {
        disarm_now(DisarmReason::kController, std::string("controller failed: ") + e.what());
      }
    }
    const bool armed = state_ == BenchState::kArmed;
    if (!armed) T = 0.0;
    last_T = T;
    send_command(armed, T);
    const auto done = Clock::now();
    s.latency_us = us_between(now, done);
    latency_hist.add(s.latency_us);

    s.rig_time = rig_time;
    s.seq = tm.seq;
    s.theta = y.theta;
    s.omega = y.omega;
    s.theta_pm = y.theta_pm;
    s.omega_pm = y.omega_pm;
    s.T_cmd = T;
    s.T_meas = tm.torque_pm * proto::kTorqueScale;
    s.K = config.model.stiffness.stiffness(s.t, y.theta, 0.0);
    s.armed = armed;
    s.status = tm.status;
    s.faults = tm.faults;
    emit(s);
    ++cycles;
  }

  void emit(const BenchSample& s) {
    last_sample = s;
    have_sample = true;
    if (!ring.push(s)) ++samples_dropped;
    if (sink != nullptr) sink->push(s);
  }

  // A zero-torque command sent outside a cycle (e-stop, watchdog, stop) gets its own row, so the
  // log and the plots always end with what the rig was last told.
  void send_zero_and_record() {
    send_command(false, 0.0);
    if (!have_sample) return;
    BenchSample s = last_sample;
    s.host_time = std::chrono::duration<double>(Clock::now() - t_start).count();
    s.armed = false;
    s.saturated = false;
    s.T_cmd = 0.0;
    s.period_us = s.latency_us = s.rtt_us = 0.0;
    emit(s);
  }

  void send_command(bool enable, double T) {
    proto::Command c;
    c.seq = cmd_seq++;
    c.flags = enable ? proto::kCmdEnable : 0;
    c.torque_pm = proto::to_fixed16(T, proto::kTorqueScale);
    if (write(proto::make_message(c))) {
      sent_at[c.seq] = Clock::now();
      sent_valid[c.seq] = true;
      ++stats.commands;
    }
  }

  bool write(const proto::Message& m) {
    try {
      transport->write(m);
      return true;
    } catch (const TransportError& e) {
      on_link_error(e.what());
      return false;
    }
  }

  void publish_stats() {
    LinkStats l = stats;
    l.counters = transport->counters();
    l.crc_errors = l.counters.decode.crc;
    l.rejected = l.counters.decode.rejected();
    l.tx_dropped = l.counters.tx_dropped;
    l.period = period_hist.percentiles();
    l.jitter = jitter_hist.percentiles();
    l.latency = latency_hist.percentiles();
    l.rtt = rtt_hist.percentiles();
    if (stats.telemetry > 1) {
      const double span = std::chrono::duration<double>(last_rx - first_rx).count();
      if (span > 0) l.loop_rate_hz = static_cast<double>(stats.telemetry - 1) / span;
    }
    std::lock_guard<std::mutex> lock(mu);
    status_.link = l;
    status_.cycles = cycles;
    status_.gain_updates = gain_updates;
    status_.samples_dropped = samples_dropped;
    status_.host_time = std::chrono::duration<double>(Clock::now() - t_start).count();
  }

  void set_state(BenchState s) {
    state_.store(s);
    std::lock_guard<std::mutex> lock(mu);
    status_.state = s;
  }
  void set_reason(DisarmReason r, const std::string& text) {
    std::lock_guard<std::mutex> lock(mu);
    status_.reason = r;
    status_.message = text;
  }
  void set_message(const std::string& text) {
    std::lock_guard<std::mutex> lock(mu);
    status_.message = text;
  }

  // Final words to the rig: disabled, zero torque (twice, in case one is lost).
  void finish() {
    if (state_ == BenchState::kArmed) set_reason(DisarmReason::kStopped, "stopped while armed");
    if (transport->is_open()) {
      send_zero_and_record();
      send_command(false, 0.0);
    }
    if (state_ != BenchState::kError) set_state(BenchState::kStopped);
    shutdown_io();
    transport->close();
  }

  boost::asio::io_context io;
  std::unique_ptr<Transport> transport;
  std::unique_ptr<Controller> controller;
  BenchConfig config;
  std::atomic<BenchState>& state_;
  boost::lockfree::spsc_queue<BenchSample> ring;
  SampleSink* sink = nullptr;
  boost::asio::steady_timer watchdog_timer, handshake_timer, stats_timer, control_timer;
  Clock::time_point next_control{};
  proto::Telemetry pending_tm{};
  BenchSample pending_sample{};
  double pending_dt = 0.0, last_T = 0.0;
  bool have_pending = false, have_sample = false;
  BenchSample last_sample{};
  Clock::time_point t_start{}, handshake_deadline{}, last_rx{}, first_rx{};

  Mailbox<ControllerGains> gains_box;
  Mailbox<Reference> reference_box;
  std::atomic<bool> arm_req{false}, disarm_req{false}, estop_req{false}, clear_estop_req{false};

  std::atomic<bool> stale{false};
  bool handshake = false, have_seq = false, rig_enabled_seen = false;
  proto::RigInfo rig{};
  unsigned nominal_hz = 1000;
  double nominal_us = 1000.0;
  std::uint16_t last_seq = 0, cmd_seq = 0, last_echo = 0xFFFF;
  std::uint32_t last_rig_us = 0;
  double rig_time = 0.0, last_rig_time = 0.0, t_arm = 0.0;
  Reference reference{};
  std::array<Clock::time_point, 65536> sent_at{};
  std::array<bool, 65536> sent_valid{};
  Histogram period_hist, jitter_hist, latency_hist, rtt_hist;
  LinkStats stats{};
  std::uint64_t cycles = 0, gain_updates = 0, samples_dropped = 0;

  mutable std::mutex mu;
  BenchStatus status_{};
  std::vector<GainChange> gain_history;
};

BenchLoop::BenchLoop(std::unique_ptr<Transport> transport, std::unique_ptr<Controller> controller,
                     BenchConfig config)
    : impl_(std::make_unique<Impl>(std::move(transport), std::move(controller), config, state_)) {}

BenchLoop::~BenchLoop() {
  stop();
}

void BenchLoop::set_sink(SampleSink* sink) {
  impl_->sink = sink;
}

void BenchLoop::start() {
  if (thread_.joinable()) return;
  if (started_) throw std::logic_error("BenchLoop::start: a bench loop runs once; make a new one");
  started_ = true;
  impl_->begin();
  thread_ = std::thread([this] {
    if (set_realtime_priority(impl_->config.realtime_priority)) {
      std::lock_guard<std::mutex> lock(impl_->mu);
      impl_->status_.realtime = true;
    }
    impl_->io.run();
  });
}

void BenchLoop::stop() {
  if (!thread_.joinable()) return;
  boost::asio::post(impl_->io, [this] { impl_->finish(); });
  thread_.join();
  // The io_context may have stopped on an error before the post ran: finish here (the control
  // thread is gone, so this thread owns everything now).
  if (state_ != BenchState::kStopped && state_ != BenchState::kError) impl_->finish();
  impl_->transport->close();
  impl_->publish_stats();
}

bool BenchLoop::arm() {
  if (state_ != BenchState::kDisarmed || impl_->stale) return false;
  impl_->arm_req = true;
  return true;
}

void BenchLoop::disarm() {
  impl_->disarm_req = true;
}

void BenchLoop::estop() {
  impl_->estop_req = true;
  // Do not wait for the next telemetry (it may never come): act on the control thread now.
  boost::asio::post(impl_->io, [this] {
    impl_->handle_requests();
    impl_->send_zero_and_record();
  });
}

void BenchLoop::clear_estop() {
  impl_->clear_estop_req = true;
}

void BenchLoop::set_gains(const ControllerGains& gains) {
  impl_->gains_box.put(gains);
}

void BenchLoop::set_reference(const Reference& reference) {
  impl_->reference_box.put(reference);
}

bool BenchLoop::pop_sample(BenchSample& out) {
  return impl_->ring.pop(out);
}

BenchStatus BenchLoop::status() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  BenchStatus s = impl_->status_;
  s.state = state_.load();
  return s;
}

std::vector<GainChange> BenchLoop::gain_history() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->gain_history;
}

BenchState BenchLoop::wait_for(std::initializer_list<BenchState> wanted, double timeout_s) const {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(timeout_s));
  for (;;) {
    const BenchState s = state_.load();
    if (std::find(wanted.begin(), wanted.end(), s) != wanted.end()) return s;
    if (Clock::now() >= end) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace vsa::hw
