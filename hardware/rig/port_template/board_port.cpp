#include "board_port.hpp"

vsa::rig::EncoderSample BoardPort::read_encoders() {
  vsa::rig::EncoderSample s;
  s.theta_counts = board::encoder_theta_counts();
  s.theta_pm_counts = board::encoder_theta_pm_counts();
  s.ok = board::encoders_ok();
  // has_velocity stays false: the core estimates θ̇ from the counts (velocity_estimator.hpp).
  // A drive that measures velocity itself may set it and fill omega_rad_s / omega_pm_rad_s.
  return s;
}

void BoardPort::apply_torque(double T_pm_Nm, double T_sm_Nm) {
  board::drive_set_torque(T_pm_Nm, T_sm_Nm);
}

std::uint32_t BoardPort::now_us() {
  return board::micros();
}

bool BoardPort::write_bytes(const std::uint8_t* data, std::size_t n) {
  return board::uart_write(data, n);
}

std::size_t BoardPort::read_bytes(std::uint8_t* out, std::size_t cap) {
  return board::uart_read(out, cap);
}
