#pragma once
// The rig core (issue 12): the rig side of protocols 1 and 2 as firmware runs it, freestanding like
// the codec (no heap, no exceptions, no RTTI, no clock but the port's). It owns every firmware
// rule: the Hello/RigInfo handshake, the telemetry schedule at the negotiated rate, Command
// handling, the drive's torque clamp, the command watchdog, the angle and velocity limits, latched
// faults, enable/disable and the Fault messages. The hardware sits behind a RigPort. The virtual
// rig (hardware/src/virtual_rig.cpp) runs this very code on a simulated plant.
//
// Firmware calls service() from its main loop: the command watchdog on every call, and at each
// telemetry instant finish_period() (encoders, θ̇ estimate, limits, the period's frame). The
// virtual rig calls check_watchdog() and finish_period() itself around its plant integration.
//
// Version 2 adds the on-rig loop (a Mode message selects it): control_step() every control
// period runs the control core's controller on the encoders and the estimator's θ̇, switches
// uploaded gains, reference and stiffness at that period boundary, and reports decimated Samples;
// the watchdog then guards the host's heartbeat. service() calls control_step() on the control
// grid; the virtual rig calls it every control period of plant time.
#include <cstdint>

#include "vsa/control/controller.hpp"
#include "vsa/control/reference.hpp"
#include "vsa/control/velocity_estimator.hpp"
#include "vsa/hardware/protocol.hpp"
#include "vsa/rig/rig_port.hpp"

namespace vsa::rig {

struct RigConfig {
  unsigned telemetry_rate_hz = 1000;  // until a Hello asks for another (1…20000)
  std::uint32_t watchdog_us = 20000;  // no command for this long while enabled → zero torque
  double torque_limit_Nm = 100.0;     // |T_pm| the drive never exceeds; 0 = none
  double angle_limit_rad = 0.0;       // |θ| beyond → angle fault, zero torque; 0 = none
  double velocity_limit_rad_s = 0.0;  // |θ̇| beyond → velocity fault, zero torque; 0 = none
  int encoder_bits = 0;               // counts per revolution 2^bits; 0 = 1 µrad per count
  double velocity_cutoff_Hz = control::kDefaultVelocityCutoff_Hz;  // of the θ̇ estimator
  bool stream_before_hello = false;  // firmware that streams telemetry from power-up
  // On-rig loop (version 2).
  unsigned max_control_rate_hz = 20000;  // a Mode asking for more is refused (kUnsupported)
  control::ControllerModel model{};      // the controller's nominal model (Table 1)
};

class RigCore {
 public:
  RigCore(RigPort& port, const RigConfig& config);

  // One valid message from the host (a serial port's SerialLink, a CAN reassembler, the virtual
  // rig's transport). Applies a command at once.
  void handle(const proto::Message& m);

  // The command watchdog: enabled, and no valid command for watchdog_us of the port's clock →
  // zero torque, the watchdog fault, a Fault message. The clock is the rig's own, so a rig whose
  // clock stalls (the virtual rig on a loaded host) does not trip falsely; a clock that jumps
  // (forward, or back: the unsigned age is then huge) trips it, which is the safe side.
  void check_watchdog();
  // The end of a telemetry period: both encoders, θ̇, the angle and velocity limits, and (if
  // report) the telemetry frame. report = false: the period is checked but its frame is not
  // sent (the virtual rig's skipped or silent periods); the host counts a missed cycle.
  void finish_period(bool report = true);
  // On-rig mode: one control period at the port's clock. Pending uploads take effect first (and
  // are acknowledged with this instant), then encoders, θ̇, limits, the controller (armed) or
  // zero torque, and every decimation-th period a sample (two per Samples frame).
  void control_step();

  // Firmware main loop: the watchdog, then the period that is due by the port's clock. A
  // deadline more than half a period past is not caught up with a burst of stale frames: the
  // missed periods are counted and skipped, and the schedule stays on its grid. A clock that
  // jumped back by more than a period restarts the grid at now.
  void service();

  bool connected() const { return connected_; }  // a Hello has been received
  bool enabled() const { return enabled_; }      // the drive is applying the commanded torque
  std::uint8_t faults() const { return faults_; }
  double torque_pm_Nm() const { return T_pm_; }  // applied, after the clamp
  unsigned telemetry_rate_hz() const { return rate_hz_; }
  std::uint32_t period_us() const { return 1'000'000u / rate_hz_; }
  double rad_per_count() const { return q_; }
  std::uint64_t commands() const { return commands_; }
  std::uint64_t watchdog_trips() const { return watchdog_trips_; }
  std::uint64_t missed_deadlines() const { return missed_deadlines_; }  // service() ran late
  proto::RigInfo info() const;
  // Version 2.
  std::uint8_t version() const { return version_; }  // negotiated in the last Hello
  bool on_rig() const { return on_rig_; }
  unsigned control_rate_hz() const { return control_rate_hz_; }
  std::uint32_t control_period_us() const { return 1'000'000u / control_rate_hz_; }
  const control::Controller& controller() const { return controller_; }
  std::uint64_t control_steps() const { return control_steps_; }

 private:
  void on_command(const proto::Command& c);
  void on_mode(const proto::Mode& m);
  void on_gains(const proto::Gains& g);
  void on_reference(const proto::Reference& r);
  void on_stiffness(const proto::Stiffness& k);
  void ack(proto::MsgType what, std::uint16_t seq, proto::AckResult result,
           std::uint32_t rig_time_us, std::uint8_t code = 0, std::uint8_t field = 0);
  bool v2_refused(proto::MsgType what, std::uint16_t seq);
  void apply_pending(std::uint32_t now);
  void drop_partial_samples();
  void set_rate(unsigned hz);
  void trip(std::uint8_t bit, proto::FaultCode code, std::int16_t detail);
  void zero_torque();
  std::uint8_t status() const;

  RigPort& port_;
  RigConfig cfg_;
  double q_;  // rad per count
  unsigned rate_hz_ = 1000;
  control::VelocityEstimator omega_est_, omega_pm_est_;

  bool connected_ = false, enabled_ = false, limited_ = false, stiffness_active_ = false;
  std::uint8_t faults_ = 0;
  double T_pm_ = 0.0, T_sm_ = 0.0;  // N·m, applied
  std::uint16_t tlm_seq_ = 0, last_cmd_seq_ = 0;
  std::uint32_t last_command_us_ = 0;  // on-rig: the last Heartbeat or Command

  // Version 2: the on-rig loop. Uploads wait in pending_* for the next period boundary.
  std::uint8_t version_ = proto::kProtocolVersion;
  bool on_rig_ = false;
  unsigned control_rate_hz_ = 10000, decimation_ = 1;
  std::uint32_t heartbeat_us_ = 50000;
  std::uint16_t last_heartbeat_seq_ = 0;
  control::Controller controller_;
  control::Reference reference_{};
  bool pending_gains_ = false, pending_reference_ = false, pending_stiffness_ = false;
  std::uint16_t gains_seq_ = 0, reference_seq_ = 0, stiffness_seq_ = 0;
  ControllerGains next_gains_{};
  control::Reference next_reference_{};
  control::StiffnessProfile next_stiffness_ = control::StiffnessProfile::constant(0.0);
  std::uint32_t arm_us_ = 0;   // rig time of the loop's first control step (loop time 0)
  bool first_step_ = false;    // armed, the first control step not run yet
  unsigned since_sample_ = 0;  // control periods since the last sample
  proto::Samples batch_{};
  std::size_t batch_fill_ = 0;
  std::uint64_t control_steps_ = 0;
  std::uint64_t commands_ = 0, watchdog_trips_ = 0, missed_deadlines_ = 0;
  bool scheduled_ = false;
  std::uint32_t deadline_us_ = 0;
};

}  // namespace vsa::rig
