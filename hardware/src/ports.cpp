#include "vsa/hardware/ports.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <system_error>

namespace vsa::hw {

namespace fs = std::filesystem;

std::vector<PortInfo> list_ports(const fs::path& root) {
  std::vector<PortInfo> out;
  std::error_code ec;
  // by-id names: symlinks to ../../ttyUSB0 and the like.
  std::map<std::string, std::string> by_id;
  for (const auto& e : fs::directory_iterator(root / "dev/serial/by-id", ec)) {
    std::error_code ec2;
    const fs::path target = fs::read_symlink(e.path(), ec2);
    if (!ec2) by_id[target.filename().string()] = e.path().filename().string();
  }
  for (const auto& e : fs::directory_iterator(root / "dev", ec)) {
    const std::string name = e.path().filename().string();
    const bool usb = name.rfind("ttyUSB", 0) == 0 || name.rfind("ttyACM", 0) == 0;
    const bool uart = name.rfind("ttyS", 0) == 0;
    if (!usb && !uart) continue;
    // A ttyS without a real UART has no device link in sysfs (or the platform 'serial8250' one
    // with no port behind it): list only those with a device.
    std::error_code ec2;
    const fs::path dev = root / "sys/class/tty" / name / "device";
    if (!fs::exists(dev, ec2)) continue;
    std::string driver;
    const fs::path drv = fs::read_symlink(dev / "driver", ec2);
    if (!ec2) driver = drv.filename().string();
    if (uart && driver == "serial8250") continue;
    PortInfo p;
    p.path = "/dev/" + name;
    const auto it = by_id.find(name);
    p.description = it != by_id.end() ? it->second : driver;
    out.push_back(p);
  }
  for (const auto& e : fs::directory_iterator(root / "sys/class/net", ec)) {
    std::ifstream type(e.path() / "type");
    int t = 0;
    if (type >> t && t == 280) {
      PortInfo p;
      p.kind = PortInfo::Kind::kCan;
      p.path = e.path().filename().string();
      p.description = "SocketCAN";
      out.push_back(p);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const PortInfo& a, const PortInfo& b) { return a.path < b.path; });
  return out;
}

std::optional<PortInfo> port_from_text(const std::string& text, const fs::path& root) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return std::nullopt;
  const auto last = text.find_last_not_of(" \t\r\n");
  const std::string name = text.substr(first, last - first + 1);
  PortInfo p;
  if (name.find('/') != std::string::npos) {
    p.path = name;
    return p;
  }
  std::error_code ec;
  if (fs::exists(root / "sys/class/net" / name, ec)) {
    p.kind = PortInfo::Kind::kCan;
    p.path = name;
    return p;
  }
  p.path = "/dev/" + name;
  return p;
}

}  // namespace vsa::hw
