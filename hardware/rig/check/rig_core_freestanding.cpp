// Compiles the rig core's headers the way firmware would: no exceptions, no RTTI, no library
// beyond the freestanding codec. A port that only counts what it is asked is enough to
// instantiate a core and a serial link.
#include "vsa/control/velocity_estimator.hpp"
#include "vsa/rig/rig_core.hpp"
#include "vsa/rig/serial_link.hpp"

namespace {
class NullPort final : public vsa::rig::SerialRigPort {
 public:
  vsa::rig::EncoderSample read_encoders() override { return {}; }
  void apply_torque(double, double) override {}
  std::uint32_t now_us() override { return 0; }
  bool write_bytes(const std::uint8_t*, std::size_t) override { return true; }
  std::size_t read_bytes(std::uint8_t*, std::size_t) override { return 0; }
};

[[maybe_unused]] bool firmware_core() {
  NullPort port;
  vsa::rig::RigCore core(port, vsa::rig::RigConfig{});
  vsa::rig::SerialLink link(core, port);
  link.poll();
  return core.enabled();
}
}  // namespace
