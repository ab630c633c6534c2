// Logs imported to lay beside the runs (issue 16): a bench log reads on the rig's clock with the
// applied torque as T_pm and its arm instant; a run CSV gives one log per variant; a bad file is
// refused naming the line and what is wrong, never a crash.
#include "vsa/workbench/imported_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../scratch.hpp"
#include "support.hpp"
#include "vsa/workbench/workbench.hpp"

namespace vsa::workbench {
namespace {

class ImportedLogFile : public ::testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove(path_); }
  const std::filesystem::path& write(const std::string& text) {
    std::ofstream(path_, std::ios::binary) << text;
    return path_;
  }
  std::string error_of(const std::string& text) {
    try {
      read_logs(write(text));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "read";
  }
  std::filesystem::path path_ = vsa::test::unique_temp("vsa_imported_log", ".csv");
};

TEST_F(ImportedLogFile, ABenchLogReadsOnTheRigsClockWithTheAppliedTorqueAndItsArm) {
  const auto logs =
      read_logs(write("host_time,rig_time,t,theta,T_cmd,T_meas,armed\n"
                      "0.5,12.000,0,0.10,0,0,0\n"
                      "0.501,12.001,0,0.11,0,0,0\n"
                      "0.502,12.002,0,0.12,1.5,1.25,1\n"
                      "0.503,12.003,0.001,0.13,1.6,1.5,1\n"));
  ASSERT_EQ(logs.size(), 1u);
  const ImportedLog& log = logs.front();
  EXPECT_TRUE(log.bench_log);
  EXPECT_EQ(log.label, path_.filename().string());
  ASSERT_EQ(log.samples.size(), 4u);
  const std::vector<Sample> rows = log.samples.read(0, 4);
  EXPECT_EQ(rows[0].t, 12.0);     // rig_time, not the time since arming
  EXPECT_EQ(rows[2].T_pm, 1.25);  // T_meas, what the rig applied
  EXPECT_EQ(rows[3].theta, 0.13);
  ASSERT_TRUE(log.arm_t_s.has_value());
  EXPECT_EQ(*log.arm_t_s, 12.002);
  EXPECT_EQ(log.columns, (std::vector<std::string>{"t", "theta", "T_pm"}));
}

TEST_F(ImportedLogFile, ARunCsvGivesOneLogPerVariantAndNoArm) {
  const auto logs =
      read_logs(write("variant,t,theta,T_pm,e1\n"
                      "\"LMIDOB+SMC\",0,0,1,0.5\n"
                      "\"SMC, eta1 = 0.5\",0,0,2,0.25\n"
                      "\"LMIDOB+SMC\",0.001,0.1,3,0.4\n"
                      "\"SMC, eta1 = 0.5\",0.001,0.2,4,0.2\n"));
  ASSERT_EQ(logs.size(), 2u);
  EXPECT_EQ(logs[0].label, path_.filename().string() + ": LMIDOB+SMC");
  EXPECT_EQ(logs[1].label, path_.filename().string() + ": SMC, eta1 = 0.5");
  EXPECT_FALSE(logs[0].bench_log);
  EXPECT_FALSE(logs[0].arm_t_s.has_value());
  ASSERT_EQ(logs[1].samples.size(), 2u);
  EXPECT_EQ(logs[1].samples.read(1, 1).front().T_pm, 4.0);
  EXPECT_EQ(logs[1].samples.read(1, 1).front().e1, 0.2);
}

TEST_F(ImportedLogFile, ALastRowCutWhileTheLogWasWrittenIsNotARow) {
  const auto logs = read_logs(write("t,theta\n0,1\n0.001,2\n0.002,"));
  ASSERT_EQ(logs.size(), 1u);
  EXPECT_EQ(logs.front().samples.size(), 2u);
}

TEST_F(ImportedLogFile, BadFilesAreRefusedWithTheLineAndTheReason) {
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("theta,T_pm\n1,2\n").find("no time column"), std::string::npos);
  EXPECT_NE(error_of("t,foo\n0,1\n").find("besides the time"), std::string::npos);
  EXPECT_NE(error_of("t,theta\n").find("no rows"), std::string::npos);
  const std::string word = error_of("t,theta\n0,1\n0.1,abc\n0.2,3\n");
  EXPECT_NE(word.find("line 3"), std::string::npos) << word;
  EXPECT_NE(word.find("theta is not a number: \"abc\""), std::string::npos) << word;
  const std::string short_row = error_of("t,theta\n0,1\n0.1\n0.2,3\n");
  EXPECT_NE(short_row.find("line 3: 1 fields, the header has 2"), std::string::npos) << short_row;
  const std::string back = error_of("t,theta\n0,1\n0.2,2\n0.1,3\n");
  EXPECT_NE(back.find("line 4: the time goes back"), std::string::npos) << back;
  const std::string nan_time = error_of("t,theta\n0,1\nnan,2\n");
  EXPECT_NE(nan_time.find("line 3: the time is nan"), std::string::npos) << nan_time;
  // NaN in a value is a gap in the trace, not an error.
  EXPECT_EQ(error_of("t,theta\n0,1\n0.1,nan\n"), "read");
}

TEST_F(ImportedLogFile, TheModelLaysALogBesideTheRunsAlignedToItsArmOrByHand) {
  test::Inbox inbox;
  test::Recorder seen;
  Workbench wb(&seen, inbox.post());
  ASSERT_TRUE(
      wb.import_log(write("rig_time,t,theta,T_meas,armed\n"
                          "7.5,0,0.1,0,0\n"
                          "7.501,0,0.2,1,1\n"
                          "7.502,0.001,0.3,1,1\n")));
  ASSERT_EQ(wb.logs().size(), 1u);
  EXPECT_EQ(seen.logs, 1);
  EXPECT_NE(seen.last().find("armed at 7.501 s"), std::string::npos) << seen.last();
  EXPECT_EQ(wb.logs()[0].offset_s, -7.501);  // its arm at t = 0, where the runs start
  EXPECT_TRUE(wb.set_log_offset(0, -7.4));
  EXPECT_EQ(wb.logs()[0].offset_s, -7.4);
  wb.align_log(0);
  EXPECT_EQ(wb.logs()[0].offset_s, -7.501);
  EXPECT_NE(seen.last().find("its arm at t = 0"), std::string::npos) << seen.last();
  EXPECT_TRUE(wb.set_log_offset(0, -7.4));
  EXPECT_FALSE(wb.set_log_offset(0, std::nan("")));
  EXPECT_EQ(wb.logs()[0].offset_s, -7.4);
  EXPECT_NE(seen.last().find("finite"), std::string::npos) << seen.last();
  // A bad file changes nothing and says why.
  const int changes = seen.logs;
  EXPECT_FALSE(wb.import_log(write("t,theta\n0,1\n0.1,x\n0.2,1\n")));
  EXPECT_EQ(wb.logs().size(), 1u);
  EXPECT_EQ(seen.logs, changes);
  EXPECT_NE(seen.last().find("Log not imported"), std::string::npos) << seen.last();
  EXPECT_NE(seen.last().find("line 3"), std::string::npos) << seen.last();
  // A run CSV has no arm: aligning puts its first row at t = 0.
  ASSERT_TRUE(wb.import_log(write("t,theta\n2.5,1\n2.6,2\n")));
  EXPECT_EQ(wb.logs()[1].offset_s, -2.5);
  ASSERT_TRUE(wb.set_log_offset(1, 0.0));
  wb.align_log(1);
  EXPECT_EQ(wb.logs()[1].offset_s, -2.5);
  wb.remove_log(0);
  ASSERT_EQ(wb.logs().size(), 1u);
  EXPECT_FALSE(wb.logs()[0].log.bench_log);
}

TEST(ImportedLog, AMatFileThatIsNotOneSaysSo) {
  const std::filesystem::path mat = vsa::test::unique_temp("vsa_imported_log", ".mat");
  std::ofstream(mat) << "t,theta\n0,1\n";  // a CSV under another name
  std::string what;
  try {
    read_logs(mat);
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  std::filesystem::remove(mat);
#ifdef VSA_HAVE_MATIO
  EXPECT_NE(what.find("as a MATLAB file"), std::string::npos) << what;
#else
  EXPECT_NE(what.find("need libmatio"), std::string::npos) << what;
#endif
}

TEST(ImportedLog, AFileThatIsNotThereOrIsAFolderSaysSo) {
  try {
    read_logs("/nonexistent/log.csv");
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open /nonexistent/log.csv"), std::string::npos)
        << e.what();
  }
  try {
    read_logs(std::filesystem::temp_directory_path());
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsa::workbench
