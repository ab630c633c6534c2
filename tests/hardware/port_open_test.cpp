// Ports a user types (issue 11, item 5): what a typed name means, and why a port that cannot be
// opened could not be, in words the user can act on.
#include <fcntl.h>
#include <grp.h>
#include <gtest/gtest.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <boost/asio/io_context.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "../port_denied.hpp"
#include "../scratch.hpp"
#include "vsa/hardware/ports.hpp"
#include "vsa/hardware/pty.hpp"
#include "vsa/hardware/transport.hpp"

namespace fs = std::filesystem;

namespace {

// What opening `device` as a serial port throws.
std::string open_failure(const std::string& device) {
  boost::asio::io_context io;
  auto t = vsa::hw::make_serial_transport(device, 115200);
  try {
    t->open(io);
  } catch (const vsa::hw::TransportError& e) {
    return e.what();
  }
  return "opened";
}

// A fresh folder, removed with its contents when the test ends: also when it skips or fails (a
// skipped test as a user had left one in /tmp per run).
class ScratchDir {
 public:
  explicit ScratchDir(const char* name) : path_(vsa::test::unique_temp(name)) {
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;  // a test's leftovers are not worth a failure
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

TEST(PortOpen, APortThatDoesNotExistSaysSo) {
  const std::string what = open_failure("/dev/serial/by-id/usb-no-such-rig-if00");
  EXPECT_NE(what.find("cannot open /dev/serial/by-id/usb-no-such-rig-if00"), std::string::npos)
      << what;
  EXPECT_NE(what.find("no such port"), std::string::npos) << what;
}

TEST(PortOpen, APermissionDeniedNamesTheGroupToJoin) {
  const ScratchDir dir("vsa_port_open_");
  const std::string denied = vsa::test::path_denied(dir.path());
  if (denied.empty()) GTEST_SKIP() << "no path this process is refused (EACCES) on this machine";
  const std::string what = open_failure(denied);
  EXPECT_NE(what.find("cannot open " + denied + ": Permission denied"), std::string::npos) << what;
  const std::string join = vsa::test::group_to_join(denied);
  EXPECT_NE(what.find("usermod -aG " + join + " $USER"), std::string::npos) << what;
}

TEST(PortOpen, APermissionDeniedNamesTheGroupThatOwnsThePort) {
  // A port owned by another group than root is named by that group (uucp on Arch, say). The
  // message is made from the errno and the port's owner, tested here without needing the kernel
  // to refuse (the tests may run as root).
  const ScratchDir dir("vsa_port_group_");
  const std::string port = (dir.path() / "ttyFAKE0").string();
  std::ofstream(port).put('x');
  const group* g = ::getgrnam("dialout");
  if (g == nullptr) g = ::getgrnam("nogroup");
  if (g == nullptr || ::chown(port.c_str(), static_cast<uid_t>(-1), g->gr_gid) != 0) {
    GTEST_SKIP() << "cannot give a file another group here";
  }
  const std::string name = g->gr_name;
  const std::string what = vsa::hw::port_open_error(port, EACCES);
  EXPECT_NE(what.find("the port belongs to the group " + name), std::string::npos) << what;
  EXPECT_NE(what.find("sudo usermod -aG " + name + " $USER"), std::string::npos) << what;
}

TEST(PortOpen, AFileIsNotASerialPort) {
  const ScratchDir dir("vsa_port_file_");
  const std::string file = (dir.path() / "rig.log").string();
  std::ofstream(file).put('x');
  EXPECT_NE(open_failure(file).find("not a serial port"), std::string::npos);
}

TEST(PortText, PathsAreSerialPortsAsTypedAndBareNamesAreLookedUp) {
  const ScratchDir root("vsa_port_text_");
  fs::create_directories(root.path() / "sys/class/net/can0");
  using Kind = vsa::hw::PortInfo::Kind;
  const auto pty = vsa::hw::port_from_text("  /dev/pts/7 \n", root.path());
  ASSERT_TRUE(pty);
  EXPECT_EQ(pty->path, "/dev/pts/7");
  EXPECT_EQ(pty->kind, Kind::kSerial);
  const auto link = vsa::hw::port_from_text("/tmp/vsa-rig", root.path());
  ASSERT_TRUE(link);
  EXPECT_EQ(link->path, "/tmp/vsa-rig");
  const auto uart = vsa::hw::port_from_text("ttyAMA0", root.path());
  ASSERT_TRUE(uart);
  EXPECT_EQ(uart->path, "/dev/ttyAMA0");
  EXPECT_EQ(uart->kind, Kind::kSerial);
  const auto can = vsa::hw::port_from_text("can0", root.path());
  ASSERT_TRUE(can);
  EXPECT_EQ(can->path, "can0");
  EXPECT_EQ(can->kind, Kind::kCan);
  EXPECT_FALSE(vsa::hw::port_from_text("  ", root.path()));
}

TEST(PortOpen, APtyIsHeldByItsHostAloneAndFreeTheMomentTheHostIsGone) {
  // The virtual rig keeps its pty's slave open between hosts. TIOCEXCL would last until that
  // keep-alive closes: a host that died would leave the rig refusing every later (non-root) host
  // with EBUSY. The host holds a pty by the flock alone, which goes with the host.
  vsa::hw::PtyPair pty;
  boost::asio::io_context io;
  auto first = vsa::hw::make_serial_transport(pty.slave_path(), 0);
  first->open(io);
  const int probe = ::open(pty.slave_path().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(probe, 0) << "a non-root process may open the pty while its host holds it";
  int exclusive = -1;
  ASSERT_EQ(::ioctl(probe, TIOCGEXCL, &exclusive), 0);
  EXPECT_EQ(exclusive, 0) << "the pty is TIOCEXCL: a killed host would lock the rig out";
  ::close(probe);
  const std::string second = open_failure(pty.slave_path());
  EXPECT_NE(second.find("is in use by another host"), std::string::npos) << second;
  first->close();
  EXPECT_EQ(open_failure(pty.slave_path()), "opened");
}
