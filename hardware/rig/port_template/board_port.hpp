#pragma once
// The port template (issue 12): the rig core's RigPort on a board with a serial link. Copy this
// folder into your firmware project, implement board.hpp, and keep this file as it is.
#include "board.hpp"
#include "vsa/rig/rig_port.hpp"

class BoardPort final : public vsa::rig::SerialRigPort {
 public:
  vsa::rig::EncoderSample read_encoders() override;
  void apply_torque(double T_pm_Nm, double T_sm_Nm) override;
  std::uint32_t now_us() override;
  bool write_bytes(const std::uint8_t* data, std::size_t n) override;
  std::size_t read_bytes(std::uint8_t* out, std::size_t cap) override;
};
