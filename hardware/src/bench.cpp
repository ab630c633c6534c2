#include "vsa/hardware/bench.hpp"

#include <algorithm>
#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <vector>

#include "vsa/core/mailbox.hpp"
#include "vsa/hardware/gain_check.hpp"
#include "vsa/hardware/telemetry_check.hpp"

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
    case DisarmReason::kTelemetry:
      return "implausible telemetry";
    case DisarmReason::kRigClock:
      return "rig clock";
    case DisarmReason::kStale:
      return "stale telemetry";
    case DisarmReason::kSaturation:
      return "sustained saturation";
    case DisarmReason::kSharedLink:
      return "another host";
  }
  return "?";
}

std::string to_string(GainCheckState s) {
  switch (s) {
    case GainCheckState::kPending:
      return "checking";
    case GainCheckState::kPassed:
      return "verified";
    case GainCheckState::kFailed:
      return "refused";
    case GainCheckState::kOverridden:
      return "not verified (override)";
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

std::string hex(unsigned v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", v & 0xFFu);
  return buf;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The wire's largest torque (int16 counts of 4 mN·m): a rig announcing more is not believed.
constexpr double kWireTorqueMax_Nm = 32767 * proto::kTorqueScale;

DisarmReason reason_of(TelemetryFault f) {
  switch (f) {
    case TelemetryFault::kAngle:
      return DisarmReason::kAngleLimit;
    case TelemetryFault::kVelocity:
      return DisarmReason::kVelocityLimit;
    case TelemetryFault::kImplausible:
      return DisarmReason::kTelemetry;
  }
  return DisarmReason::kTelemetry;
}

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
    const BenchLimits& l = config.limits;
    if (!(l.torque_Nm > 0 && l.torque_Nm <= kWireTorqueMax_Nm)) {
      throw std::invalid_argument("the host's torque limit must be in (0, " +
                                  num(kWireTorqueMax_Nm) + "] N·m (got " + num(l.torque_Nm) + ")");
    }
    if (!(l.angle_rad > 0 && l.angle_rad <= 2147.0)) {
      throw std::invalid_argument("the host's angle limit must be in (0, 2147] rad");
    }
    if (!(l.velocity_rad_s > 0 && l.velocity_rad_s <= 2147.0)) {
      throw std::invalid_argument("the host's velocity limit must be in (0, 2147] rad/s");
    }
    if (config.telemetry_rate_hz < 1 || config.telemetry_rate_hz > 20000) {
      throw std::invalid_argument("telemetry_rate_hz must be in 1…20000");
    }
    set_nominal_rate(config.telemetry_rate_hz);
    watchdog_s = config.watchdog_periods / static_cast<double>(config.telemetry_rate_hz);
    rig_clock = RigClock(watchdog_s);
    bounds = telemetry_bounds(config.limits, config.model, 0);
    status_.limits = config.limits;
    status_.watchdog_s = watchdog_s;
    if (config.allow_unverified_gains) {
      gains_state = GainCheckState::kOverridden;
      status_.gains = gains_state;
      status_.gains_verdict = "gains not verified: the expert override is on";
    } else if (!config.scenario) {
      gains_state = GainCheckState::kFailed;
      status_.gains = gains_state;
      status_.gains_verdict = "no scenario to verify the gains with: arming is refused";
    }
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
      fail(handshake_failure());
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

  // Why no handshake: silence, or frames that arrived and were rejected (and why).
  std::string handshake_failure() const {
    const proto::DecodeCounters d = transport->counters().decode;
    const std::string within = " within " + num(config.handshake_timeout_s) + " s";
    if (d.rejected() == 0 && d.ok == 0) {
      return "no answer to the handshake from " + transport->describe() + within +
             " (rig powered and connected? right port, baud, interface?)";
    }
    std::string why;
    const auto add = [&why](std::uint32_t n, const std::string& what) {
      if (n == 0) return;
      why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + what;
    };
    add(d.version, "of another protocol version (this host speaks version " +
                       std::to_string(proto::kProtocolVersion) + ")");
    add(d.crc, "with a bad CRC");
    add(d.value, "with values out of range");
    add(d.length + d.too_short + d.oversize + d.cobs, "malformed");
    add(d.unknown_type, "of unknown type");
    add(d.sequence, "out of sequence");
    if (d.ok > 0) why += (why.empty() ? "" : ", ") + std::to_string(d.ok) + " valid but no RigInfo";
    return "no handshake with " + transport->describe() + within + ": frames arrived but were " +
           "rejected (" + why + ")";
  }

  // The rig's announcement, against what the host asked for and allows. Empty when acceptable.
  std::string refuse_rig_info(const proto::RigInfo& r) const {
    const unsigned asked = config.telemetry_rate_hz;
    if (r.telemetry_rate_hz * 2u < asked || r.telemetry_rate_hz > 2u * asked) {
      return "the rig announces " + std::to_string(r.telemetry_rate_hz) + " Hz; the host asked " +
             "for " + std::to_string(asked) + " Hz and accepts half to twice that";
    }
    if (r.torque_limit_cNm * 0.01 > kWireTorqueMax_Nm) {
      return "the rig announces a torque limit of " + num(r.torque_limit_cNm * 0.01) +
             " N·m, above what the wire can carry (" + num(kWireTorqueMax_Nm) + " N·m)";
    }
    if (r.watchdog_ms == 0) return "the rig announces no command watchdog (0 ms)";
    if (r.watchdog_ms * 1e-3 > config.max_rig_watchdog_s) {
      return "the rig's command watchdog (" + std::to_string(r.watchdog_ms) +
             " ms) is longer than the host allows (" + num(config.max_rig_watchdog_s * 1e3) +
             " ms)";
    }
    if (r.encoder_bits != 0 && (r.encoder_bits < 8 || r.encoder_bits > 31)) {
      return "the rig announces an encoder of " + std::to_string(r.encoder_bits) + " bits";
    }
    return {};
  }

  // The rig's limits tighten the host's, never loosen them.
  void apply_rig_limits(const proto::RigInfo& r) {
    BenchLimits& l = config.limits;
    if (r.torque_limit_cNm > 0) l.torque_Nm = std::min(l.torque_Nm, r.torque_limit_cNm * 0.01);
    if (r.angle_limit_mrad > 0) l.angle_rad = std::min(l.angle_rad, r.angle_limit_mrad * 1e-3);
    if (r.velocity_limit_cradps > 0) {
      l.velocity_rad_s = std::min(l.velocity_rad_s, r.velocity_limit_cradps * 0.01);
    }
    // The host's watchdog is its own period count at the faster of the two rates.
    watchdog_s = config.watchdog_periods / static_cast<double>(std::max<unsigned>(
                                               config.telemetry_rate_hz, r.telemetry_rate_hz));
    rig_clock = RigClock(watchdog_s);
    bounds = telemetry_bounds(l, config.model, r.encoder_bits);
    std::lock_guard<std::mutex> lock(mu);
    status_.limits = l;
    status_.watchdog_s = watchdog_s;
  }

  // The pre-arm gain check runs on its own thread (tens of ms) while telemetry flows.
  void start_gain_check() {
    if (gains_state != GainCheckState::kPending) return;
    const Scenario sc = *config.scenario;
    const double rate = nominal_hz;
    const BenchLimits limits = config.limits;
    gain_thread = std::thread([this, sc, rate, limits] {
      const GainCheck c = check_gains_at_rate(sc, rate, limits);
      {
        std::lock_guard<std::mutex> lock(mu);
        status_.gains = c.passed ? GainCheckState::kPassed : GainCheckState::kFailed;
        status_.gains_verdict = c.verdict;
      }
      gains_state = c.passed ? GainCheckState::kPassed : GainCheckState::kFailed;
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
    const auto timeout =
        std::chrono::microseconds(static_cast<long long>(std::ceil(watchdog_s * 1e6)));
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
          if (const std::string why = refuse_rig_info(m.rig_info); !why.empty()) {
            {
              std::lock_guard<std::mutex> lock(mu);
              status_.rig = m.rig_info;
            }
            fail("rig info refused: " + why);
            return;
          }
          handshake = true;
          rig = m.rig_info;
          set_nominal_rate(rig.telemetry_rate_hz);
          apply_rig_limits(rig);
          handshake_timer.cancel();
          {
            std::lock_guard<std::mutex> lock(mu);
            status_.handshake = true;
            status_.rig = rig;
          }
          // An e-stop pressed before the handshake stays latched.
          set_state(estop_latched ? BenchState::kEStopped : BenchState::kDisarmed);
          start_gain_check();
          arm_watchdog();
          if (config.pacing == BenchPacing::kHostTimer) start_control_timer();
        }
        break;
      case proto::MsgType::kTelemetry:
        if (handshake) cycle(m.telemetry);
        break;
      case proto::MsgType::kCommand:
      case proto::MsgType::kHello:
        on_other_host(m);
        break;
      case proto::MsgType::kFault: {
        std::string text = "rig fault code " + std::to_string(m.fault.code) + " (bits " +
                           hex(m.fault.faults) + ")";
        if (state_ == BenchState::kArmed) disarm_now(DisarmReason::kRigFault, text);
        break;
      }
      default:
        break;
    }
  }

  // Only hosts send Commands and Hellos: one that reaches us comes from another host on the same
  // bus (CAN, or a shared adapter). Two controllers would fight over the rig: never arm again.
  void on_other_host(const proto::Message& m) {
    shared_link = true;
    const std::string text =
        "another host is on this link (its " +
        (m.type == proto::MsgType::kCommand ? "Command seq " + std::to_string(m.command.seq)
                                            : std::string("Hello")) +
        " arrived): one host per rig";
    if (state_ == BenchState::kArmed) {
      disarm_now(DisarmReason::kSharedLink, text);
      send_command(false, 0.0);
    } else {
      set_message(text);
    }
  }

  void on_watchdog() {
    stale = true;
    const std::string text = "no valid telemetry for " + num(watchdog_s * 1e3) + " ms (" +
                             std::to_string(config.watchdog_periods) + " periods)";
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
      if (was_armed) {
        status_.reason = DisarmReason::kLinkError;
        status_.reason_text = e;
      }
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
      // Latched in every state: before the handshake it takes effect when the handshake ends.
      estop_latched = true;
      const bool was = state_ == BenchState::kArmed;
      if (state_ == BenchState::kArmed || state_ == BenchState::kDisarmed) {
        set_state(BenchState::kEStopped);
      }
      set_reason(DisarmReason::kEStop, was ? "e-stop while armed" : "e-stop");
      arm_req = false;
    }
    if (clear_estop_req.exchange(false) && estop_latched) {
      estop_latched = false;
      if (state_ == BenchState::kEStopped) set_state(BenchState::kDisarmed);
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
    } else {
      first_rx = now;
    }
    last_rx = now;

    if (tm.cmd_seq != last_echo && sent_valid[tm.cmd_seq]) {
      s.rtt_us = us_between(sent_at[tm.cmd_seq], now);
      rtt_hist.add(s.rtt_us);
      sent_valid[tm.cmd_seq] = false;
    }
    last_echo = tm.cmd_seq;

    // Nothing the control law uses is believed before it is checked: the rig's clock first, then
    // every value's range and its consistency with the previous believed frame.
    const TelemetryValues v{tm.theta * proto::kAngleScale, tm.omega * proto::kVelocityScale,
                            tm.theta_pm * proto::kAngleScale, tm.omega_pm * proto::kVelocityScale};
    const RigClock::Result clk = rig_clock.accept(s.host_time, tm.rig_time_us);
    if (clk.verdict != RigClock::Verdict::kOk) {
      // A stale frame keeps the baseline (the frames are old, the clock is right); any other
      // clock fault starts a new one, and the frame before it is no reference for the next.
      if (clk.verdict != RigClock::Verdict::kStale) {
        rig_clock.rebase();
        have_believed = false;
      }
      refuse(
          tm, s, v, clk.rig_time_s,
          clk.verdict == RigClock::Verdict::kStale ? DisarmReason::kStale : DisarmReason::kRigClock,
          clk.text);
      return;
    }
    const bool continuous = have_believed && clk.dt_s > 0;
    const double since_believed =
        static_cast<double>(clk.rig_time_us - believed_rig_time_us) * 1e-6;
    if (auto bad = check_telemetry(v, continuous ? &believed : nullptr, since_believed, bounds)) {
      refuse(tm, s, v, clk.rig_time_s, reason_of(bad->fault), bad->text);
      return;
    }
    const double dt = continuous ? since_believed : 1.0 / nominal_hz;
    believed = v;
    believed_rig_time_us = clk.rig_time_us;
    have_believed = true;
    ++believed_streak;
    rig_time = clk.rig_time_s;
    rig_time_us = clk.rig_time_us;
    stale = false;
    arm_watchdog();
    ++stats.telemetry;

    if (config.pacing == BenchPacing::kHostTimer) {
      pending_tm = tm;  // the newest wins; the control timer uses it
      pending_sample = s;
      pending_dt = dt;
      have_pending = true;
      return;
    }
    control(tm, s, dt, now);
  }

  // A frame the host does not believe: never controlled on. Armed, it disarms in this cycle; the
  // rig is told zero torque, disabled, and the user why (status message, reason).
  void refuse(const proto::Telemetry& tm, BenchSample s, const TelemetryValues& v, double t_rig,
              DisarmReason why, const std::string& text) {
    ++stats.refused;
    believed_streak = 0;
    have_pending = false;
    handle_requests();
    if (state_ == BenchState::kArmed) {
      disarm_now(why, text);
    } else {
      // A pending arm request is dropped: the link it was asked on is not believed.
      set_message(arm_req.exchange(false) ? "arm refused: " + text : text);
    }
    last_T = 0.0;
    send_command(false, 0.0);
    s.rig_time = t_rig;
    s.seq = tm.seq;
    s.theta = v.theta;
    s.omega = v.omega;
    s.theta_pm = v.theta_pm;
    s.omega_pm = v.omega_pm;
    s.T_meas = tm.torque_pm * proto::kTorqueScale;
    s.status = tm.status;
    s.faults = tm.faults;
    emit(s);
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
    if (const std::optional<ControllerGains> taken = gains_box.take()) {
      const ControllerGains& g = *taken;
      try {
        controller->set_gains(g);
        ++gain_updates;
        GainChange change;
        change.host_time = s.host_time;
        change.rig_time = rig_time;
        change.t = state_ == BenchState::kArmed ? since_arm_s() : 0.0;
        change.gains = g;
        std::lock_guard<std::mutex> lock(mu);
        gain_history.push_back(change);
      } catch (const std::exception& e) {
        set_message(std::string("gains rejected: ") + e.what());
      }
    }
    if (const std::optional<Reference> ref = reference_box.take()) reference = *ref;

    // An arm request waits (a few cycles) until the rig has cleared latched faults (the disable
    // commands sent while disarmed clear them), the link has been believable for a while and the
    // gains have been verified at the rig's rate.
    const GainCheckState gains = gains_state.load();
    if (arm_req && gains == GainCheckState::kFailed) {
      arm_req = false;
      say_gains_refused();
    }
    const bool gains_ok = gains == GainCheckState::kPassed || gains == GainCheckState::kOverridden;
    // A request the rig's faults keep waiting expires: a fault that clears minutes later must not
    // arm the motor by surprise. (The wait for the gain check does not count: it ends by itself.)
    if (!arm_req) {
      arm_wait_s = 0.0;
    } else if (gains_ok && (arm_wait_s += dt) > kArmRequestExpiry_s) {
      arm_req = false;
      arm_wait_s = 0.0;
      set_message(tm.faults != 0 ? "arm refused: the rig reports faults " + hex(tm.faults)
                                 : "arm refused: the link was not believable long enough to arm");
    }
    if (arm_req && shared_link) {
      arm_req = false;
      set_message("arm refused: another host is on this link");
    }
    if (arm_req && tm.faults == 0 && gains_ok && state_ == BenchState::kDisarmed && !stale &&
        believed_streak >= kArmAfterBelievedFrames) {
      arm_req = false;
      arm_wait_s = 0.0;
      controller->reset();
      t_arm_us = rig_time_us;
      rig_enabled_seen = false;
      reset_saturation_window();
      set_state(BenchState::kArmed);
      set_reason(DisarmReason::kNone, "armed");
    }

    double T = 0.0;
    if (state_ == BenchState::kArmed) {
      const bool rig_on = (tm.status & proto::kStatusEnabled) != 0;
      if (tm.faults != 0 || (rig_enabled_seen && !rig_on)) {
        disarm_now(DisarmReason::kRigFault,
                   "rig reports faults " + hex(tm.faults) + (rig_on ? "" : ", drive disabled"));
      }
      if (rig_on) rig_enabled_seen = true;
    }
    if (state_ == BenchState::kArmed) {
      s.t = since_arm_s();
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
          if (const std::string why = count_saturation(s.saturated); !why.empty()) {
            disarm_now(DisarmReason::kSaturation, why);
          }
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

  void reset_saturation_window() {
    const auto n = static_cast<std::size_t>(
        std::max(10L, std::lround(kSaturationWindowS * static_cast<double>(nominal_hz))));
    sat_window.assign(n, 0);
    sat_next = 0;
    sat_count = 0;
    sat_filled = false;
  }

  // One armed cycle into the saturation window (reset at every arm); the disarm text once it is
  // sustained.
  std::string count_saturation(bool saturated) {
    sat_count -= sat_window[sat_next];
    sat_window[sat_next] = saturated ? 1 : 0;
    sat_count += sat_window[sat_next];
    sat_next = (sat_next + 1) % sat_window.size();
    if (sat_next == 0) sat_filled = true;
    const double n = static_cast<double>(sat_window.size());
    if (!sat_filled || sat_count <= kSaturationFraction * n) return {};
    // The limit may be the controller's own (a live gain), below the host's.
    return "the command sat at the torque limit in " + std::to_string(sat_count) + " of the last " +
           std::to_string(sat_window.size()) + " cycles (" + num(kSaturationWindowS) +
           " s; bound " + num(100 * kSaturationFraction) + " %)";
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
    status_.reason_text = text;
    status_.message = text;
  }
  // The gain check's verdict as the latest message (arm() and the control thread).
  void say_gains_refused() {
    std::lock_guard<std::mutex> lock(mu);
    status_.message = "arm refused: " + status_.gains_verdict;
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

  Mailbox<ControllerGains> gains_box;  // the GUI's live gains, taken once per cycle
  Mailbox<Reference> reference_box;
  std::atomic<bool> arm_req{false}, disarm_req{false}, estop_req{false}, clear_estop_req{false};

  std::atomic<bool> stale{false};
  bool handshake = false, have_seq = false, rig_enabled_seen = false, estop_latched = false;
  std::atomic<bool> shared_link{false};  // another host's message was seen: arming is refused
  double watchdog_s = 0.01;              // host watchdog period in force
  RigClock rig_clock{0.01};
  TelemetryBounds bounds{};
  TelemetryValues believed{};
  std::int64_t believed_rig_time_us = 0;  // the last believed frame's rig time
  bool have_believed = false;
  int believed_streak = 0;
  double arm_wait_s = 0.0;  // rig time an arm request has waited with the gains verified
  std::atomic<GainCheckState> gains_state{GainCheckState::kPending};
  std::thread gain_thread;
  std::vector<std::uint8_t> sat_window;
  std::size_t sat_next = 0, sat_count = 0;
  bool sat_filled = false;
  proto::RigInfo rig{};
  unsigned nominal_hz = 1000;
  double nominal_us = 1000.0;
  std::uint16_t last_seq = 0, cmd_seq = 0, last_echo = 0xFFFF;
  double rig_time = 0.0;                       // s, the newest believed frame's
  std::int64_t rig_time_us = 0, t_arm_us = 0;  // the same and the arm's, in whole µs
  // The law's time (θd's t): from whole µs, so that it is the same number however long the rig
  // ran before the arm (a difference of two rounded seconds is not).
  double since_arm_s() const { return static_cast<double>(rig_time_us - t_arm_us) * 1e-6; }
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
  if (impl_->gain_thread.joinable()) impl_->gain_thread.join();
  impl_->transport->close();
  impl_->publish_stats();
}

bool BenchLoop::arm() {
  if (state_ != BenchState::kDisarmed || impl_->stale || impl_->shared_link) return false;
  if (impl_->gains_state == GainCheckState::kFailed) {
    impl_->say_gains_refused();
    return false;
  }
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
  impl_->gains_box.post(gains);
}

void BenchLoop::set_reference(const Reference& reference) {
  impl_->reference_box.post(reference);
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
