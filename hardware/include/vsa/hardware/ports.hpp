#pragma once
// The ports a user can pick in Bench mode: USB/serial ttys and SocketCAN interfaces.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vsa::hw {

struct PortInfo {
  enum class Kind { kSerial, kCan };
  Kind kind = Kind::kSerial;
  std::string path;         // /dev/ttyUSB0, or the interface name (can0)
  std::string description;  // /dev/serial/by-id name or driver, if known
};

// Serial: /dev/ttyUSB*, /dev/ttyACM* and /dev/ttyS* that have a driver (sysfs device link), with
// their /dev/serial/by-id names; CAN: interfaces of type 280 (ARPHRD_CAN) in /sys/class/net.
// `root` is "/" except in tests. Never throws; missing directories give an empty list.
std::vector<PortInfo> list_ports(const std::filesystem::path& root = "/");

// A port the user typed rather than picked from the scan: the pty vsa-rig-sim prints, its --link
// path, /dev/serial/by-id/…, ttyAMA0, ttyTHS1, rfcomm0, can0. Text with a '/' is a serial port as
// typed; a bare name is a CAN interface when root/sys/class/net has it, else /dev/<name>.
// Surrounding blanks are ignored; blank text is nullopt. Whether the port opens is the
// transport's to say (it names the reason).
std::optional<PortInfo> port_from_text(const std::string& text,
                                       const std::filesystem::path& root = "/");

}  // namespace vsa::hw
