// Port discovery on a fake /dev and /sys tree.
#include "vsa/hardware/ports.hpp"
#include "../scratch.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace fs = std::filesystem;

TEST(Ports, ListsUsbSerialWithByIdNamesAndCanInterfaces) {
  const fs::path root = vsa::test::unique_temp("vsa_ports");
  fs::remove_all(root);
  fs::create_directories(root / "dev/serial/by-id");
  fs::create_directories(root / "sys/class/tty/ttyUSB0/device");
  fs::create_directories(root / "sys/class/tty/ttyS0");  // no device: not a real UART
  fs::create_directories(root / "sys/drivers/ftdi_sio");
  fs::create_directory_symlink(root / "sys/drivers/ftdi_sio",
                               root / "sys/class/tty/ttyUSB0/device/driver");
  std::ofstream(root / "dev/ttyUSB0").put('x');
  std::ofstream(root / "dev/ttyS0").put('x');
  std::ofstream(root / "dev/null").put('x');
  fs::create_symlink("../../ttyUSB0", root / "dev/serial/by-id/usb-FTDI_rig-if00-port0");
  for (const char* n : {"can0", "eth0"}) fs::create_directories(root / "sys/class/net" / n);
  std::ofstream(root / "sys/class/net/can0/type") << "280\n";
  std::ofstream(root / "sys/class/net/eth0/type") << "1\n";

  const auto ports = vsa::hw::list_ports(root);
  ASSERT_EQ(ports.size(), 2u);
  EXPECT_EQ(ports[0].path, "/dev/ttyUSB0");
  EXPECT_EQ(ports[0].kind, vsa::hw::PortInfo::Kind::kSerial);
  EXPECT_EQ(ports[0].description, "usb-FTDI_rig-if00-port0");
  EXPECT_EQ(ports[1].path, "can0");
  EXPECT_EQ(ports[1].kind, vsa::hw::PortInfo::Kind::kCan);
  fs::remove_all(root);
}

TEST(Ports, MissingTreesGiveAnEmptyList) {
  EXPECT_TRUE(vsa::hw::list_ports("/nonexistent-vsa-root").empty());
}
