#include "vsa/hardware/on_rig_session.hpp"

#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/lockfree/spsc_queue.hpp>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <future>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "vsa/core/controller.hpp"
#include "vsa/rig/wire_control.hpp"

namespace vsa::hw {

std::string to_string(OnRigState s) {
  switch (s) {
    case OnRigState::kStopped:
      return "stopped";
    case OnRigState::kConnecting:
      return "connecting";
    case OnRigState::kUploading:
      return "uploading";
    case OnRigState::kReady:
      return "ready";
    case OnRigState::kArmed:
      return "armed";
    case OnRigState::kFailed:
      return "failed";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string type_name(proto::MsgType t) {
  switch (t) {
    case proto::MsgType::kMode:
      return "Mode";
    case proto::MsgType::kGains:
      return "Gains";
    case proto::MsgType::kReference:
      return "Reference";
    case proto::MsgType::kStiffness:
      return "Stiffness";
    case proto::MsgType::kCommand:
      return "Command";
    case proto::MsgType::kHello:
      return "Hello";
    case proto::MsgType::kHeartbeat:
      return "Heartbeat";
    default:
      return "type " + std::to_string(static_cast<int>(t));
  }
}

std::string fault_text(const proto::Fault& f) {
  std::string what;
  switch (static_cast<proto::FaultCode>(f.code)) {
    case proto::FaultCode::kWatchdog:
      what = "heartbeat watchdog (the rig heard no host for its heartbeat timeout)";
      break;
    case proto::FaultCode::kAngleLimit:
      what = "angle limit";
      break;
    case proto::FaultCode::kVelocityLimit:
      what = "velocity limit";
      break;
    case proto::FaultCode::kEncoder:
      what = "encoder";
      break;
    case proto::FaultCode::kDrive:
      what = "drive";
      break;
  }
  return "the rig faulted: " + what + " at rig time " + num(f.rig_time_us * proto::kTimeScale) +
         " s";
}

// The gains as the host lets them travel: the torque limit never above the host's.
ControllerGains capped(ControllerGains g, double torque_limit_Nm) {
  if (g.torque_limit_Nm <= 0.0 || g.torque_limit_Nm > torque_limit_Nm) {
    g.torque_limit_Nm = torque_limit_Nm;
  }
  return g;
}

// Why a sample cannot be believed, or nothing. A disarmed rig applies no torque.
std::optional<std::string> check_sample(const OnRigSample& s, const BenchLimits& l) {
  const double v[] = {s.theta, s.theta_pm, s.omega, s.T_pm, s.e1, s.s1, s.T_d_hat};
  for (double x : v) {
    if (!std::isfinite(x)) return "a non-finite value in the rig's Samples";
  }
  if (std::abs(s.theta) > l.angle_rad) {
    return "|theta| = " + num(std::abs(s.theta)) + " rad beyond the host's angle limit " +
           num(l.angle_rad) + " rad";
  }
  if (std::abs(s.omega) > l.velocity_rad_s) {
    return "|omega| = " + num(std::abs(s.omega)) + " rad/s beyond the host's velocity limit " +
           num(l.velocity_rad_s) + " rad/s";
  }
  // One torque count of rounding on the wire.
  if (std::abs(s.T_pm) > l.torque_Nm + proto::kTorqueScale) {
    return "|T_pm| = " + num(std::abs(s.T_pm)) + " N*m beyond the host's torque limit " +
           num(l.torque_Nm) + " N*m";
  }
  if (!s.armed && s.T_pm != 0.0) {
    return "T_pm = " + num(s.T_pm) + " N*m while the rig says its loop is disarmed";
  }
  return std::nullopt;
}

}  // namespace

struct OnRigSession::Impl {
  Impl(OnRigSession& o, std::unique_ptr<Transport> t, const Scenario& s, OnRigConfig c)
      : owner(o),
        tr(std::move(t)),
        timer(io),
        scenario(s),
        model(controller_model(s)),
        cfg(c),
        uploads(on_rig_uploads(s, c.settings)),
        ring(std::max<std::size_t>(c.sample_ring, 16)) {
    const double hb_s = cfg.settings.heartbeat_ms * 1e-3;
    // Five heartbeats per timeout at least, and no more than 100 a second (protocol.md budget).
    hb_period_s = std::min(0.01, hb_s / 5.0);
    control_period_us = 1'000'000u / cfg.settings.control_rate_hz;
    sample_period_us = control_period_us * cfg.settings.decimation;
    frame_period_us = sample_period_us * static_cast<std::uint32_t>(proto::kSamplesPerFrame);
    limits = cfg.limits;
    gains = scenario.controller;
  }

  OnRigSession& owner;
  boost::asio::io_context io;
  std::unique_ptr<Transport> tr;
  boost::asio::steady_timer timer;
  Scenario scenario;
  ControllerModel model;
  OnRigConfig cfg;
  OnRigUploads uploads;
  SampleSink* sink = nullptr;
  boost::lockfree::spsc_queue<BenchSample> ring;
  double hb_period_s = 0.01;
  std::uint32_t control_period_us = 100, sample_period_us = 200, frame_period_us = 400;

  // Everything below: the session's thread (the io_context), status under mu.
  mutable std::mutex mu;
  mutable std::condition_variable cv;
  OnRigStatus st;  // published copy
  BenchLimits limits;
  ControllerGains gains;

  Clock::time_point t0{}, phase_since{}, last_tick{}, last_believed{};
  bool fallback_hello = false;
  proto::MsgType awaiting = proto::MsgType::kMode;  // the upload whose Ack is due
  std::uint16_t awaiting_seq = 0;
  bool on_rig = false;  // the rig accepted Mode: Samples flow, heartbeats are due
  bool arm_pending = false, disarm_pending = false;
  Clock::time_point arm_since{}, disarm_since{};
  bool loop_ran = false;    // an arming Command went out: stop() disarms
  int disarms_to_send = 0;  // after a failure: the disarm is repeated on the next ticks
  std::uint16_t cmd_seq = 0, hb_seq = 0, upload_seq = 5;
  // The newest believed frame.
  bool have_frame = false;
  std::uint16_t last_seq = 0;
  std::uint32_t last_rig_us = 0, last_loop_us = 0;
  bool last_armed = false;
  std::uint64_t rig_us64 = 0;  // unwrapped rig time of the newest frame
  std::optional<proto::Fault> fault;
  struct PendingGains {
    std::uint16_t seq = 0;
    ControllerGains gains{};
    Clock::time_point since{};
    std::promise<OnRigAck> done;
  };
  std::optional<PendingGains> pending;

  double since(Clock::time_point t) const {
    return std::chrono::duration<double>(Clock::now() - t).count();
  }
  void set_state(OnRigState s) {
    std::lock_guard<std::mutex> lock(mu);
    st.state = s;
    owner.state_.store(s);
    cv.notify_all();
  }
  template <class F>
  void publish(F&& f) {
    std::lock_guard<std::mutex> lock(mu);
    f(st);
  }

  void send(const proto::Message& m) {
    try {
      tr->write(m);
    } catch (const TransportError& e) {
      fail(std::string("link error: ") + e.what(), false);
    }
  }
  void send_disarm() {
    proto::Command c;
    c.seq = cmd_seq++;
    c.flags = 0;  // enable clear: zero torque, the rig's loop disarmed
    send(proto::make_message(c));
  }

  // Latches kFailed with `why`; a rig whose loop may run is sent a disarm now and on the next
  // two ticks (a lost frame must not leave it armed). Never an enable after this.
  void fail(const std::string& why, bool disarm = true) {
    if (owner.state_.load() == OnRigState::kFailed) return;
    arm_pending = false;
    publish([&](OnRigStatus& o) { o.reason = why; });
    set_state(OnRigState::kFailed);
    if (pending) {
      pending->done.set_value({false, "not sent to completion: " + why});
      pending.reset();
    }
    if (disarm && tr->is_open()) {
      disarms_to_send = 2;
      send_disarm();
    }
  }

  void begin() {
    t0 = Clock::now();
    last_tick = t0;
    phase_since = t0;
    set_state(OnRigState::kConnecting);
    proto::Hello h;
    h.version = proto::kProtocolVersion2;
    send(proto::make_message(h));
    schedule();
  }

  void schedule() {
    timer.expires_after(
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(hb_period_s)));
    timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      tick();
      schedule();
    });
  }

  void tick() {
    // One instant for the whole tick: a host stopped inside it (SIGSTOP after this line) must
    // not find the rig silent over a time it did not run itself.
    const auto now = Clock::now();
    const auto age = [now](Clock::time_point t) {
      return std::chrono::duration<double>(now - t).count();
    };
    // A timer this late means the host did not run (descheduled, SIGSTOP): the rig's silence over
    // that time is not the rig's, its backlog and its Acks are still in the port. The time the
    // host stood still counts against no timeout.
    if (age(last_tick) > 5 * hb_period_s) {
      const Clock::duration stood = now - last_tick;
      last_believed = now;
      phase_since += stood;
      arm_since += stood;
      disarm_since += stood;
      if (pending) pending->since += stood;
      publish([](OnRigStatus& o) { ++o.stats.host_stalls; });
    }
    last_tick = now;
    const OnRigState state = owner.state_.load();
    if (state == OnRigState::kFailed) {
      if (disarms_to_send > 0 && tr->is_open()) {
        --disarms_to_send;
        send_disarm();
      }
      return;
    }
    if (on_rig) {
      proto::Heartbeat hb;
      hb.seq = hb_seq++;
      send(proto::make_message(hb));
      publish([](OnRigStatus& o) { ++o.stats.heartbeats; });
      if (age(last_believed) > cfg.silence_timeout_s) {
        fail("the rig is silent: no believable Samples for " +
             num(std::round(age(last_believed) * 1e3)) + " ms (frozen rig or link)");
        return;
      }
    }
    if (state == OnRigState::kConnecting) {
      if (!fallback_hello && age(phase_since) > cfg.handshake_timeout_s / 2) {
        // A version-1 rig refuses a version-2 Hello without an answer: ask again in version 1 so
        // that it can say what it is.
        fallback_hello = true;
        proto::Hello h;
        h.version = proto::kProtocolVersion;
        send(proto::make_message(h));
      } else if (age(phase_since) > cfg.handshake_timeout_s) {
        fail("no answer to Hello (version 2, then 1) within " + num(cfg.handshake_timeout_s) + " s",
             false);
      }
      return;
    }
    if (state == OnRigState::kUploading && age(phase_since) > cfg.ack_timeout_s) {
      fail("no Ack for " + type_name(awaiting) + " within " + num(cfg.ack_timeout_s) + " s", false);
      return;
    }
    if (arm_pending && age(arm_since) > cfg.ack_timeout_s) {
      fail("the rig did not arm its loop within " + num(cfg.ack_timeout_s) + " s");
      return;
    }
    if (disarm_pending && age(disarm_since) > cfg.ack_timeout_s) {
      fail("the rig's loop still ran " + num(cfg.ack_timeout_s) + " s after the disarm");
      return;
    }
    if (pending && age(pending->since) > cfg.ack_timeout_s) {
      const std::string t = "no Ack for the gain upload within " + num(cfg.ack_timeout_s) + " s";
      publish([&](OnRigStatus& o) { o.last_ack = t; });
      pending->done.set_value({false, t});
      pending.reset();
    }
  }

  void upload(proto::MsgType what) {
    awaiting = what;
    phase_since = Clock::now();
    switch (what) {
      case proto::MsgType::kMode:
        awaiting_seq = uploads.mode.seq;
        send(proto::make_message(uploads.mode));
        break;
      case proto::MsgType::kGains:
        awaiting_seq = uploads.gains.seq;
        send(proto::make_message(uploads.gains));
        break;
      case proto::MsgType::kReference:
        awaiting_seq = uploads.reference.seq;
        send(proto::make_message(uploads.reference));
        break;
      default:
        awaiting_seq = uploads.stiffness.seq;
        send(proto::make_message(uploads.stiffness));
        break;
    }
  }

  void on_rig_info(const proto::RigInfo& r) {
    if (owner.state_.load() != OnRigState::kConnecting) return;
    publish([&](OnRigStatus& o) { o.rig = r; });
    if (r.version < proto::kProtocolVersion2) {
      fail(
          "the rig speaks protocol version 1 only; the on-rig loop needs version 2 (use the "
          "host loop)",
          false);
      return;
    }
    // The rig's limits only tighten the host's.
    if (r.torque_limit_cNm > 0)
      limits.torque_Nm = std::min(limits.torque_Nm, r.torque_limit_cNm * 0.01);
    if (r.angle_limit_mrad > 0)
      limits.angle_rad = std::min(limits.angle_rad, r.angle_limit_mrad * 1e-3);
    if (r.velocity_limit_cradps > 0) {
      limits.velocity_rad_s = std::min(limits.velocity_rad_s, r.velocity_limit_cradps * 0.01);
    }
    gains = capped(scenario.controller, limits.torque_Nm);
    uploads.gains = rig::gains_to_wire(gains, uploads.gains.seq);
    publish([&](OnRigStatus& o) {
      o.limits = limits;
      o.gains = gains;
    });
    set_state(OnRigState::kUploading);
    upload(proto::MsgType::kMode);
  }

  void on_ack(const proto::Ack& a) {
    const auto what = static_cast<proto::MsgType>(a.what);
    const bool ok = a.result == static_cast<std::uint8_t>(proto::AckResult::kAccepted);
    const std::string text = type_name(what) + " " + ack_text(a);
    if (pending && what == proto::MsgType::kGains && a.seq == pending->seq) {
      if (ok) gains = pending->gains;
      publish([&](OnRigStatus& o) {
        o.last_ack = text;
        o.gains = gains;
      });
      pending->done.set_value({ok, ack_text(a)});
      pending.reset();
      return;
    }
    if (owner.state_.load() != OnRigState::kUploading || what != awaiting ||
        a.seq != awaiting_seq) {
      return;  // not an answer to anything outstanding (a late or foreign Ack)
    }
    publish([&](OnRigStatus& o) { o.last_ack = text; });
    if (!ok) {
      fail(text, false);
      return;
    }
    switch (what) {
      case proto::MsgType::kMode:
        on_rig = true;  // Samples from now on; the heartbeat watchdog is armed with the loop
        last_believed = Clock::now();
        upload(proto::MsgType::kGains);
        break;
      case proto::MsgType::kGains:
        upload(proto::MsgType::kReference);
        break;
      case proto::MsgType::kReference:
        upload(proto::MsgType::kStiffness);
        break;
      default:
        set_state(OnRigState::kReady);
        break;
    }
  }

  void on_samples(const proto::Samples& f) {
    if (!on_rig) return;  // Samples before Mode was accepted are not ours to believe
    const OnRigState state = owner.state_.load();
    const bool armed = (f.status & proto::kStatusLoopArmed) != 0;
    std::uint32_t gap = 1;
    if (have_frame) {
      gap = static_cast<std::uint16_t>(f.seq - last_seq);
      if (gap == 0 || gap > 0x8000) {
        publish([](OnRigStatus& o) { ++o.stats.out_of_order; });
        return;
      }
      // Rig time advances by exactly one frame period per frame, missing frames included: a
      // frozen clock, a clock that steps, or a loop that misses its deadlines is not believed.
      const std::uint32_t dt = f.rig_time_us - last_rig_us;
      const std::uint64_t expect = static_cast<std::uint64_t>(gap) * frame_period_us;
      const double err = std::abs(static_cast<double>(dt) - static_cast<double>(expect));
      if (dt == 0 || dt > 0x80000000u) {
        fail("the rig's clock stopped: rig time " + num(f.rig_time_us * proto::kTimeScale) +
             " s after " + num(last_rig_us * proto::kTimeScale) + " s (frozen rig)");
        return;
      }
      if (err > control_period_us / 2.0) {
        fail("rig time advanced " + std::to_string(dt) + " us over " + std::to_string(gap) +
             " Samples frame(s), expected " + std::to_string(expect) + " us");
        return;
      }
      // While the loop runs its time (θd's t) advances with the rig's.
      if (armed && last_armed && f.loop_time_us - last_loop_us != dt) {
        fail("the rig's loop time advanced " + std::to_string(f.loop_time_us - last_loop_us) +
             " us while its clock advanced " + std::to_string(dt) + " us");
        return;
      }
    }
    OnRigSample s[proto::kSamplesPerFrame];
    unpack(f, sample_period_us, s);
    for (const OnRigSample& x : s) {
      if (const auto why = check_sample(x, limits)) {
        fail(*why);
        return;
      }
    }
    const double host_time = since(t0);
    last_believed = Clock::now();
    const std::uint64_t prev_rig_us64 = rig_us64;
    rig_us64 = have_frame ? rig_us64 + (f.rig_time_us - last_rig_us) : f.rig_time_us;
    const bool first = !have_frame;
    have_frame = true;
    last_seq = f.seq;
    last_rig_us = f.rig_time_us;
    last_loop_us = f.loop_time_us;
    last_armed = armed;
    if (state != OnRigState::kFailed) {
      if (armed && arm_pending) {
        arm_pending = false;
        set_state(OnRigState::kArmed);
      } else if (armed && state == OnRigState::kReady && !disarm_pending) {
        fail("the rig's loop runs without the host arming it");
      } else if (!armed && disarm_pending) {
        disarm_pending = false;
      } else if (!armed && state == OnRigState::kArmed) {
        fail(fault ? fault_text(*fault)
                   : "the rig's loop stopped on its own (faults " + std::to_string(f.faults) + ")");
      }
    }
    std::uint64_t dropped = 0;
    for (std::size_t k = 0; k < proto::kSamplesPerFrame; ++k) {
      const OnRigSample& x = s[k];
      BenchSample b;
      b.host_time = host_time;
      const std::uint64_t us = rig_us64 + k * sample_period_us;
      b.rig_time = static_cast<double>(us) * proto::kTimeScale;
      b.t = x.t;
      b.seq = f.seq;
      b.theta = x.theta;
      b.omega = x.omega;
      b.theta_pm = x.theta_pm;
      b.theta_d = x.theta - x.e1;
      b.e1 = x.e1;
      b.s1 = x.s1;
      b.T_cmd = x.T_pm;  // the rig's controller commands what it applies
      b.T_meas = x.T_pm;
      b.T_d_hat = x.T_d_hat;
      b.K = model.stiffness.stiffness(x.t, x.theta, 0.0);
      b.armed = x.armed;
      b.saturated = x.saturated;
      b.status = f.status;
      b.faults = f.faults;
      // The rig-time spacing of samples (the first after a gap shows the gap).
      b.period_us =
          k == 0 ? (first ? 0.0 : static_cast<double>(rig_us64 - prev_rig_us64) - sample_period_us)
                 : static_cast<double>(sample_period_us);
      if (sink != nullptr && !sink->push(b)) ++dropped;
      if (!ring.push(b)) ++dropped;
    }
    publish([&](OnRigStatus& o) {
      ++o.stats.frames;
      o.stats.samples += proto::kSamplesPerFrame;
      o.stats.gaps += gap - 1;
      o.stats.sink_dropped += dropped;
      o.stats.rig_time_s = static_cast<double>(rig_us64) * proto::kTimeScale +
                           static_cast<double>(sample_period_us) * proto::kTimeScale;
      if (armed) o.stats.loop_time_s = s[proto::kSamplesPerFrame - 1].t;
    });
  }

  void on_message(const proto::Message& m) {
    switch (m.type) {
      case proto::MsgType::kRigInfo:
        on_rig_info(m.rig_info);
        break;
      case proto::MsgType::kAck:
        on_ack(m.ack);
        break;
      case proto::MsgType::kSamples:
        on_samples(m.samples);
        break;
      case proto::MsgType::kFault:
        fault = m.fault;
        if (owner.state_.load() == OnRigState::kArmed || arm_pending) fail(fault_text(m.fault));
        break;
      case proto::MsgType::kTelemetry:
        break;  // the host-loop stream before Mode: nothing to act on
      default:
        // A host → rig message: another host on this link (a shared CAN bus).
        fail("another host's " + type_name(m.type) + " on this link: two hosts on one rig");
        break;
    }
  }

  void arm() {
    if (owner.state_.load() != OnRigState::kReady || arm_pending) return;
    proto::Command c;
    c.seq = cmd_seq++;
    c.flags = proto::kCmdEnable;  // on-rig: arms the rig's loop; the torque fields are unused
    loop_ran = true;
    arm_pending = true;
    disarm_pending = false;
    arm_since = Clock::now();
    send(proto::make_message(c));
  }

  void disarm() {
    arm_pending = false;
    if (owner.state_.load() == OnRigState::kArmed) {
      disarm_pending = true;
      disarm_since = Clock::now();
      publish([](OnRigStatus& o) { o.reason = "disarmed by the user"; });
      set_state(OnRigState::kReady);
    }
    if (loop_ran) send_disarm();
  }

  void send_gains(const ControllerGains& g, std::promise<OnRigAck> done) {
    const OnRigState state = owner.state_.load();
    if (state != OnRigState::kReady && state != OnRigState::kArmed) {
      done.set_value({false, "not sent: the session is " + to_string(state)});
      return;
    }
    if (pending) {
      done.set_value({false, "not sent: another gain upload waits for its Ack"});
      return;
    }
    PendingGains p;
    p.seq = upload_seq++;
    p.gains = g;
    p.since = Clock::now();
    p.done = std::move(done);
    pending = std::move(p);
    send(proto::make_message(rig::gains_to_wire(g, pending->seq)));
  }

  void finish() {
    timer.cancel();
    if (loop_ran && tr->is_open()) send_disarm();
    if (pending) {
      pending->done.set_value({false, "not sent to completion: the session stopped"});
      pending.reset();
    }
    tr->close();
    publish([&](OnRigStatus& o) { o.link = tr->counters(); });
    if (owner.state_.load() != OnRigState::kFailed) set_state(OnRigState::kStopped);
    io.stop();
  }
};

OnRigSession::OnRigSession(std::unique_ptr<Transport> transport, const Scenario& scenario,
                           OnRigConfig config)
    : impl_(std::make_unique<Impl>(*this, std::move(transport), scenario, config)) {
  impl_->st.limits = impl_->limits;
  impl_->st.gains = impl_->gains;
  impl_->st.heartbeat_period_s = impl_->hb_period_s;
}

OnRigSession::~OnRigSession() {
  stop();
}

void OnRigSession::set_sink(SampleSink* sink) {
  impl_->sink = sink;
}

void OnRigSession::start() {
  if (started_) throw std::logic_error("OnRigSession::start: a session runs once");
  started_ = true;
  impl_->tr->open(impl_->io);
  impl_->tr->async_read([this](const proto::Message& m) { impl_->on_message(m); },
                        [this](const std::string& e) { impl_->fail("link error: " + e, false); });
  boost::asio::post(impl_->io, [this] { impl_->begin(); });
  thread_ = std::thread([this] {
    set_realtime_priority(impl_->cfg.realtime_priority);
    impl_->io.run();
  });
}

void OnRigSession::stop() {
  if (!thread_.joinable()) return;
  boost::asio::post(impl_->io, [this] { impl_->finish(); });
  thread_.join();
  if (impl_->tr->is_open()) impl_->finish();  // the io_context stopped before the post ran
}

bool OnRigSession::arm() {
  if (state_.load() != OnRigState::kReady) return false;
  boost::asio::post(impl_->io, [this] { impl_->arm(); });
  return true;
}

void OnRigSession::disarm() {
  boost::asio::post(impl_->io, [this] { impl_->disarm(); });
}

OnRigAck OnRigSession::upload_gains(const ControllerGains& gains) {
  // The host's torque limit applies to every upload; the gain check can be left to the rig.
  const ControllerGains g = capped(gains, status().limits.torque_Nm);
  if (impl_->cfg.host_gain_check) {
    try {
      validate_gains(g);
    } catch (const std::invalid_argument& e) {
      OnRigAck a{false, std::string("refused by the host: ") + e.what()};
      impl_->publish([&](OnRigStatus& o) { o.last_ack = "Gains " + a.text; });
      return a;
    }
  }
  std::promise<OnRigAck> done;
  std::future<OnRigAck> f = done.get_future();
  boost::asio::post(
      impl_->io, [this, g, d = std::move(done)]() mutable { impl_->send_gains(g, std::move(d)); });
  // The session's own timeout answers first; this bound only covers a session that stopped.
  if (f.wait_for(std::chrono::duration<double>(impl_->cfg.ack_timeout_s + 1.0)) !=
      std::future_status::ready) {
    return {false, "no answer from the session"};
  }
  try {
    return f.get();
  } catch (const std::future_error&) {  // the session stopped before the upload ran
    return {false, "not sent: the session stopped"};
  }
}

bool OnRigSession::pop_sample(BenchSample& out) {
  return impl_->ring.pop(out);
}

OnRigStatus OnRigSession::status() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->st;
}

OnRigState OnRigSession::wait_for(std::initializer_list<OnRigState> wanted,
                                  double timeout_s) const {
  std::unique_lock<std::mutex> lock(impl_->mu);
  const auto is_wanted = [&] {
    return std::find(wanted.begin(), wanted.end(), state_.load()) != wanted.end();
  };
  impl_->cv.wait_for(lock, std::chrono::duration<double>(timeout_s), is_wanted);
  return state_.load();
}

}  // namespace vsa::hw
