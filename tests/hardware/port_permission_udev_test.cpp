// A port the user may not open names both fixes (issue 17): the dialout group, and the udev rule
// the package ships, which must exist under that name.
#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <string>

#include "vsa/hardware/transport.hpp"

TEST(PortPermission, TheMessageNamesTheShippedUdevRuleAndTheDialoutGroup) {
  const std::string what = vsa::hw::port_open_error("/dev/ttyUSB99", EACCES);
  EXPECT_NE(what.find("dialout"), std::string::npos) << what;
  EXPECT_NE(what.find("70-vsa-workbench.rules"), std::string::npos) << what;
  EXPECT_NE(what.find("/usr/lib/udev/rules.d"), std::string::npos) << what;
  EXPECT_TRUE(std::filesystem::is_regular_file(std::filesystem::path(VSA_RESOURCE_DIR) / "udev" /
                                               "70-vsa-workbench.rules"));
}
