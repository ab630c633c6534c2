// Where the programs find their studies and lessons (issue 17): $VSA_RESOURCE_DIR, the installed
// layout next to the program, the source tree only for a program still in its build tree.
#include "vsa/core/resources.hpp"
#include "../scratch.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

// A fake file system: <root>/build/app/prog, <root>/src/resources, <root>/usr/bin/prog.
class ResourceLookup : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = vsa::test::unique_temp(
        "vsa_resources_" +
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "src" / "resources");
    fs::create_directories(root_ / "build" / "app");
    fs::create_directories(root_ / "usr" / "bin");
    places_.source = root_ / "src" / "resources";
    places_.build = root_ / "build";
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string failure() {
    try {
      vsa::find_resource_dir(places_);
    } catch (const vsa::ResourceError& e) {
      return e.what();
    }
    return "(no error)";
  }

  fs::path root_;
  vsa::ResourcePlaces places_;
};

TEST_F(ResourceLookup, TheEnvironmentWinsWhenItIsAFolder) {
  places_.env = root_ / "src" / "resources";
  places_.executable = root_ / "usr" / "bin" / "vsa-sim";
  fs::create_directories(root_ / "usr" / "share" / "vsa-workbench");
  EXPECT_EQ(vsa::find_resource_dir(places_), root_ / "src" / "resources");
}

TEST_F(ResourceLookup, AnEnvironmentThatIsNotAFolderIsRefusedByName) {
  places_.env = root_ / "nowhere";
  places_.executable = root_ / "build" / "app" / "vsa-sim";
  const std::string what = failure();
  EXPECT_NE(what.find("VSA_RESOURCE_DIR=" + (root_ / "nowhere").string()), std::string::npos)
      << what;
  EXPECT_NE(what.find("is not a folder"), std::string::npos) << what;
}

TEST_F(ResourceLookup, AnInstalledProgramFindsShareNextToItsBin) {
  fs::create_directories(root_ / "usr" / "share" / "vsa-workbench");
  places_.executable = root_ / "usr" / "bin" / "vsa-sim";
  EXPECT_EQ(vsa::find_resource_dir(places_), root_ / "usr" / "share" / "vsa-workbench");
}

TEST_F(ResourceLookup, AProgramInItsBuildTreeUsesTheSourceTree) {
  places_.executable = root_ / "build" / "app" / "vsa-sim";
  EXPECT_EQ(vsa::find_resource_dir(places_), root_ / "src" / "resources");
}

TEST_F(ResourceLookup, AnInstallInsideTheBuildTreeStillPrefersItsOwnShare) {
  fs::create_directories(root_ / "build" / "stage" / "share" / "vsa-workbench");
  fs::create_directories(root_ / "build" / "stage" / "bin");
  places_.executable = root_ / "build" / "stage" / "bin" / "vsa-sim";
  EXPECT_EQ(vsa::find_resource_dir(places_), root_ / "build" / "stage" / "share" / "vsa-workbench");
}

TEST_F(ResourceLookup, AnInstalledProgramWithoutItsShareNeverFallsBackOnTheSourceTree) {
  places_.executable = root_ / "usr" / "bin" / "vsa-sim";
  const std::string what = failure();
  EXPECT_NE(what.find("tried " + (root_ / "usr" / "share" / "vsa-workbench").string()),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("VSA_RESOURCE_DIR"), std::string::npos) << what;
  EXPECT_EQ(what.find((root_ / "src" / "resources").string()), std::string::npos) << what;
}

TEST_F(ResourceLookup, ABuildTreeWithoutItsSourceNamesBothPlaces) {
  fs::remove_all(root_ / "src");
  places_.executable = root_ / "build" / "app" / "vsa-sim";
  const std::string what = failure();
  EXPECT_NE(what.find((root_ / "build" / "share" / "vsa-workbench").string()), std::string::npos)
      << what;
  EXPECT_NE(what.find((root_ / "src" / "resources").string() + " (the source tree)"),
            std::string::npos)
      << what;
}

TEST(Resources, ThisTestInItsBuildTreeFindsTheSourceTreesResources) {
  if (std::getenv("VSA_RESOURCE_DIR") != nullptr) GTEST_SKIP() << "VSA_RESOURCE_DIR is set";
  EXPECT_EQ(vsa::resource_dir(), fs::path(VSA_RESOURCE_DIR));
  EXPECT_EQ(vsa::user_guide_path(),
            (fs::path(VSA_RESOURCE_DIR) / ".." / "docs" / "user-guide.md").lexically_normal());
}

}  // namespace
