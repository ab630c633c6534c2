// CSV logging: rows and sidecar, throughput, crash safety under SIGKILL, .mat export.
#include "vsa/hardware/log.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <string_view>
#include <thread>
#include <vector>

#include "../scratch.hpp"
#include "json_file.hpp"
#include "vsa/core/output_file.hpp"

#ifdef VSA_HAVE_MATIO
#include <matio.h>
#endif

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

vsa::hw::BenchSample sample(std::uint64_t i) {
  vsa::hw::BenchSample s;
  s.host_time = static_cast<double>(i) * 1e-3;
  s.rig_time = s.host_time + 0.5;
  s.seq = static_cast<std::uint16_t>(i);
  s.theta = 0.1 + 1e-7 * static_cast<double>(i);
  s.T_cmd = -1.25;
  s.armed = (i % 2) == 0;
  s.status = 5;
  s.period_us = 1000.5;
  return s;
}

}  // namespace

TEST(Log, RowsAndSidecarRoundTrip) {
  const fs::path csv = vsa::test::unique_temp("vsa_log_rt.csv");
  {
    vsa::hw::CsvLogger log(csv, {{"scenario", {{"name", "x"}}}, {"gains", {{"kp1", 1500}}}});
    // The sidecar exists from the start (a crash still leaves it), marked incomplete.
    const auto early = vsa::test::read_json(log.sidecar_path());
    EXPECT_FALSE(early.at("complete").get<bool>());
    EXPECT_EQ(early.at("protocol_version").get<int>(), vsa::proto::kProtocolVersion);
    EXPECT_EQ(early.at("scenario").at("name"), "x");
    for (std::uint64_t i = 0; i < 1000; ++i) ASSERT_TRUE(log.push(sample(i)));
    log.close({{"link", {{"dropped", 0}}}});
    EXPECT_EQ(log.rows_written(), 1000u);
  }
  const auto parsed = vsa::hw::read_bench_csv(csv);
  ASSERT_EQ(parsed.columns.size(), vsa::hw::bench_columns().size());
  EXPECT_EQ(parsed.columns[0], "host_time");
  ASSERT_EQ(parsed.rows.size(), 1000u);
  for (std::size_t i = 0; i < parsed.rows.size(); ++i) {
    ASSERT_EQ(parsed.rows[i][3], static_cast<double>(i));  // seq
    ASSERT_DOUBLE_EQ(parsed.rows[i][4], 0.1 + 1e-7 * static_cast<double>(i));
  }
  const auto j = vsa::test::read_json(fs::path(csv.string() + ".json"));
  EXPECT_TRUE(j.at("complete").get<bool>());
  EXPECT_EQ(j.at("rows").get<int>(), 1000);
  EXPECT_EQ(j.at("link").at("dropped").get<int>(), 0);
  EXPECT_EQ(j.at("columns").size(), vsa::hw::bench_columns().size());
  EXPECT_TRUE(j.contains("start_time_utc"));
  EXPECT_TRUE(j.contains("app_version"));
  fs::remove(csv);
  fs::remove(fs::path(csv.string() + ".json"));
}

TEST(Log, ReplayGivesBackTheSamples) {
  const fs::path csv = vsa::test::unique_temp("vsa_log_replay.csv");
  {
    vsa::hw::CsvLogger log(csv, {});
    for (std::uint64_t i = 0; i < 50; ++i) {
      auto s = sample(i);
      s.T_d_hat = 0.125 * static_cast<double>(i);
      s.faults = static_cast<std::uint8_t>(i % 4);
      s.saturated = i == 7;
      log.push(s);
    }
    log.close();
  }
  const auto back = vsa::hw::samples_from_log(vsa::hw::read_bench_csv(csv));
  ASSERT_EQ(back.size(), 50u);
  for (std::uint64_t i = 0; i < 50; ++i) {
    const auto want = sample(i);
    const auto& got = back[i];
    EXPECT_EQ(got.seq, want.seq);
    EXPECT_DOUBLE_EQ(got.host_time, want.host_time);
    EXPECT_DOUBLE_EQ(got.theta, want.theta);
    EXPECT_DOUBLE_EQ(got.T_cmd, want.T_cmd);
    EXPECT_DOUBLE_EQ(got.T_d_hat, 0.125 * static_cast<double>(i));
    EXPECT_EQ(got.armed, want.armed);
    EXPECT_EQ(got.saturated, i == 7);
    EXPECT_EQ(got.status, 5);
    EXPECT_EQ(got.faults, i % 4);
    EXPECT_DOUBLE_EQ(got.period_us, 1000.5);
  }
  fs::remove(csv);
  fs::remove(fs::path(csv.string() + ".json"));
}

namespace {

// Every field of a BenchSample a distinct value, and the column each one must appear under,
// written out here by hand (not through the column table): a column whose header and value
// disagree, a field left out or one logged twice shows up as a mismatch.
struct NamedField {
  const char* column;
  double value;
};
std::vector<NamedField> distinct_fields(vsa::hw::BenchSample& s, double base, bool armed) {
  s.host_time = base + 1.5;
  s.rig_time = base + 2.5;
  s.t = base + 3.5;
  s.seq = static_cast<std::uint16_t>(base + 4);
  s.theta = base + 5.5;
  s.omega = base + 6.5;
  s.theta_pm = base + 7.5;
  s.omega_pm = base + 8.5;
  s.theta_d = base + 9.5;
  s.e1 = base + 10.5;
  s.s1 = base + 11.5;
  s.T_cmd = base + 12.5;
  s.T_meas = base + 13.5;
  s.T_d_hat = base + 14.5;
  s.K = base + 15.5;
  s.armed = armed;  // the two flags differ from each other in both rows
  s.saturated = !armed;
  s.status = static_cast<std::uint8_t>(base + 17);
  s.faults = static_cast<std::uint8_t>(base + 18);
  s.period_us = base + 19.5;
  s.latency_us = base + 20.5;
  s.rtt_us = base + 21.5;
  return {{"host_time", base + 1.5},
          {"rig_time", base + 2.5},
          {"t", base + 3.5},
          {"seq", base + 4},
          {"theta", base + 5.5},
          {"omega", base + 6.5},
          {"theta_pm", base + 7.5},
          {"omega_pm", base + 8.5},
          {"theta_d", base + 9.5},
          {"e1", base + 10.5},
          {"s1", base + 11.5},
          {"T_cmd", base + 12.5},
          {"T_meas", base + 13.5},
          {"T_d_hat", base + 14.5},
          {"K", base + 15.5},
          {"armed", armed ? 1.0 : 0.0},
          {"saturated", armed ? 0.0 : 1.0},
          {"status", base + 17},
          {"faults", base + 18},
          {"period_us", base + 19.5},
          {"latency_us", base + 20.5},
          {"rtt_us", base + 21.5}};
}

}  // namespace

TEST(Log, EveryColumnReadsBackItsOwnField) {
  const fs::path csv = vsa::test::unique_temp("vsa_log_fields.csv");
  vsa::hw::BenchSample rows[2];
  const std::vector<NamedField> want[2] = {distinct_fields(rows[0], 0.0, true),
                                           distinct_fields(rows[1], 100.0, false)};
  {
    vsa::hw::CsvLogger log(csv, {});
    for (const auto& r : rows) ASSERT_TRUE(log.push(r));
    log.close();
  }
  const vsa::hw::BenchLog back = vsa::hw::read_bench_csv(csv);
  ASSERT_EQ(back.rows.size(), 2u);
  ASSERT_EQ(back.columns.size(), want[0].size()) << "a field is missing or logged twice";
  for (int r = 0; r < 2; ++r) {
    for (const NamedField& f : want[r]) {
      EXPECT_EQ(back.rows[r][vsa::hw::column_index(back, f.column)], f.value)
          << "column " << f.column << ", row " << r;
    }
  }
  // The reader puts each column back into its own field.
  const auto samples = vsa::hw::samples_from_log(back);
  ASSERT_EQ(samples.size(), 2u);
  for (int r = 0; r < 2; ++r) {
    for (const vsa::hw::BenchColumn& c : vsa::hw::bench_columns()) {
      EXPECT_EQ(c.get(samples[r]), c.get(rows[r])) << "column " << c.name << ", row " << r;
    }
  }
  // The sidecar lists the same columns in the same order, with units and docs.
  const auto j = vsa::test::read_json(fs::path(csv.string() + ".json"));
  const auto& cols = j.at("columns");
  ASSERT_EQ(cols.size(), back.columns.size());
  for (std::size_t i = 0; i < cols.size(); ++i) {
    EXPECT_EQ(cols[i].at("name"), back.columns[i]);
    EXPECT_EQ(cols[i].at("unit"), vsa::hw::bench_columns()[i].unit);
    EXPECT_EQ(cols[i].at("doc"), vsa::hw::bench_columns()[i].doc);
  }
#ifdef VSA_HAVE_MATIO
  // The .mat variables carry the CSV's names: each holds its own field.
  const fs::path mat = vsa::test::unique_temp("vsa_log_fields.mat");
  vsa::hw::export_mat(back, mat);
  mat_t* m = Mat_Open(mat.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(m, nullptr);
  for (const NamedField& f : want[1]) {
    matvar_t* v = Mat_VarRead(m, f.column);
    ASSERT_NE(v, nullptr) << f.column;
    ASSERT_EQ(v->dims[0], 2u);
    EXPECT_EQ(static_cast<const double*>(v->data)[1], f.value) << f.column;
    Mat_VarFree(v);
  }
  Mat_Close(m);
  fs::remove(mat);
#endif
  fs::remove(csv);
  fs::remove(fs::path(csv.string() + ".json"));
}

TEST(Log, EveryColumnHasAUniqueNameAUnitAndADoc) {
  std::set<std::string_view> names;
  for (const vsa::hw::BenchColumn& c : vsa::hw::bench_columns()) {
    EXPECT_TRUE(names.insert(c.name).second) << "twice: " << c.name;
    EXPECT_FALSE(c.unit.empty()) << c.name << " has no unit";
    EXPECT_FALSE(c.doc.empty()) << c.name << " has no doc";
    EXPECT_NE(c.get, nullptr) << c.name;
    EXPECT_NE(c.set, nullptr) << c.name;
  }
}

TEST(Log, TheProtocolDocListsEveryColumnAsTheTableHasIt) {
  std::ifstream in(VSA_PROTOCOL_DOC);
  ASSERT_TRUE(in.good()) << VSA_PROTOCOL_DOC;
  // The rows of the table under "## The bench log", up to the next section.
  std::vector<std::string> rows;
  bool in_section = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## The bench log";
    if (in_section && line.rfind("| ", 0) == 0 && line != "| column | unit | what |") {
      rows.push_back(line);
    }
  }
  const auto cols = vsa::hw::bench_columns();
  ASSERT_EQ(rows.size(), cols.size()) << "docs/protocol.md, \"The bench log\"";
  for (std::size_t i = 0; i < cols.size(); ++i) {
    EXPECT_EQ(rows[i], "| " + std::string(cols[i].name) + " | " + std::string(cols[i].unit) +
                           " | " + std::string(cols[i].doc) + " |");
  }
}

TEST(Log, ReaderRejectsMalformedRowsAndIgnoresAnUnfinishedLastLine) {
  const fs::path csv = vsa::test::unique_temp("vsa_log_bad.csv");
  {
    std::ofstream out(csv);
    out << "a,b\n1,2\n3,4\n5,";
  }
  const auto ok = vsa::hw::read_bench_csv(csv);
  EXPECT_EQ(ok.rows.size(), 2u);
  {
    std::ofstream out(csv);
    out << "a,b\n1,2\n3\n";
  }
  EXPECT_THROW(vsa::hw::read_bench_csv(csv), std::runtime_error);
  {
    std::ofstream out(csv);
    out << "a,b\n1,x\n";
  }
  EXPECT_THROW(vsa::hw::read_bench_csv(csv), std::runtime_error);
  fs::remove(csv);
}

TEST(Log, KeepsUpWithFiveKilohertzWithoutDroppingRows) {
  // 2 s of a 5 kHz loop, paced as the control thread would push it (50 rows every 10 ms), into a
  // ring of only 2048 rows (0.4 s): the writer must keep up, or rows are dropped. A writer that
  // stopped would drop ~8000 of the 10 000; the ring outlasts this machine's ~250 ms stalls.
  const fs::path csv = vsa::test::unique_temp("vsa_log_5k.csv");
  vsa::hw::LogOptions opt;
  opt.ring = 2048;
  vsa::hw::CsvLogger log(csv, {}, opt);
  auto next = std::chrono::steady_clock::now();
  for (std::uint64_t i = 0; i < 10000; ++i) {
    log.push(sample(i));
    if (i % 50 == 49) {
      next += 10ms;
      std::this_thread::sleep_until(next);
    }
  }
  log.close();
  EXPECT_EQ(log.rows_dropped(), 0u);
  EXPECT_EQ(vsa::hw::read_bench_csv(csv).rows.size(), 10000u);
  fs::remove(csv);
  fs::remove(fs::path(csv.string() + ".json"));
}

TEST(Log, KillMinusNineLosesAtMostTheLast100MsAndNoRowIsTorn) {
  const fs::path csv = vsa::test::unique_temp("vsa_log_kill.csv");
  // Shared with the child: how many rows it has pushed.
  auto* pushed = static_cast<std::atomic<std::uint64_t>*>(
      ::mmap(nullptr, sizeof(std::atomic<std::uint64_t>), PROT_READ | PROT_WRITE,
             MAP_SHARED | MAP_ANONYMOUS, -1, 0));
  ASSERT_NE(pushed, MAP_FAILED);
  new (pushed) std::atomic<std::uint64_t>(0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // Child: a bench run at 1 kHz that never ends on its own.
    vsa::hw::CsvLogger log(csv, {{"child", true}});
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t i = 0;; ++i) {
      log.push(sample(i));
      pushed->store(i + 1);
      std::this_thread::sleep_until(t0 + std::chrono::microseconds(1000 * (i + 1)));
    }
  }
  // Parent: let it run, note how far it got 100 ms before the kill, kill it.
  while (pushed->load() < 400) std::this_thread::sleep_for(1ms);
  std::this_thread::sleep_for(137ms);
  const std::uint64_t before = pushed->load();
  std::this_thread::sleep_for(100ms);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  const std::uint64_t at_kill = pushed->load();

  // Every line ends with '\n' (nothing torn), parses, and is the row it should be.
  std::ifstream in(csv, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "torn last row";
  const auto parsed = vsa::hw::read_bench_csv(csv);
  for (std::size_t i = 0; i < parsed.rows.size(); ++i) {
    ASSERT_EQ(parsed.rows[i][3], static_cast<double>(i % 65536)) << "row " << i;
  }
  // Rows pushed 100 ms or more before the kill are all on disk.
  EXPECT_GE(parsed.rows.size(), before) << "pushed " << at_kill << " by the kill";
  EXPECT_LE(parsed.rows.size(), at_kill);
  // The sidecar written at start survives, marked incomplete.
  EXPECT_FALSE(vsa::test::read_json(fs::path(csv.string() + ".json")).at("complete").get<bool>());
  RecordProperty("rows_lost", std::to_string(at_kill - parsed.rows.size()));
  ::munmap(pushed, sizeof(std::atomic<std::uint64_t>));
  fs::remove(csv);
  fs::remove(fs::path(csv.string() + ".json"));
}

// What a child process (which ran under a file size limit) reports back through shared memory.
struct ChildReport {
  bool threw = false;
  bool failed = false;
  std::uint64_t written = 0, failed_rows = 0, dropped = 0;
  char error[512] = {};
};

// Runs `body` in a child with RLIMIT_FSIZE = `limit` bytes: a write past it fails with EFBIG
// part way through (SIGXFSZ ignored, as a full disk sends no signal), deterministically and
// without root. Returns what the child reported.
template <class Body>
ChildReport with_file_size_limit(rlim_t limit, Body body) {
  auto* rep = static_cast<ChildReport*>(::mmap(nullptr, sizeof(ChildReport), PROT_READ | PROT_WRITE,
                                               MAP_SHARED | MAP_ANONYMOUS, -1, 0));
  EXPECT_NE(rep, MAP_FAILED);
  new (rep) ChildReport();
  const pid_t pid = ::fork();
  EXPECT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit rl{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &rl);
    body(*rep);
    ::_exit(0);
  }
  int status = 0;
  EXPECT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;
  const ChildReport out = *rep;
  ::munmap(rep, sizeof(ChildReport));
  return out;
}

void copy_error(ChildReport& rep, const std::string& e) {
  std::strncpy(rep.error, e.c_str(), sizeof rep.error - 1);
}

TEST(Log, AFailedWriteKeepsWholeRowsStopsTheLogAndCountsNoLostRow) {
  const fs::path csv = vsa::test::unique_temp("vsa_log_full.csv");
  const ChildReport rep = with_file_size_limit(64 * 1024, [&](ChildReport& r) {
    vsa::hw::CsvLogger log(csv, {});
    // A first batch that fits, flushed on its own; then far more than the limit allows.
    for (std::uint64_t i = 0; i < 100; ++i) log.push(sample(i));
    std::this_thread::sleep_for(150ms);
    for (std::uint64_t i = 100; i < 3000; ++i) {
      log.push(sample(i));
      if (i % 500 == 0) std::this_thread::sleep_for(60ms);
    }
    log.close({{"outcome", "completed"}});
    r.failed = log.failed();
    r.written = log.rows_written();
    r.failed_rows = log.rows_failed();
    r.dropped = log.rows_dropped();
    copy_error(r, log.error());
  });
  EXPECT_TRUE(rep.failed);
  EXPECT_NE(std::string(rep.error).find("cannot write " + csv.string() + ": File too large"),
            std::string::npos)
      << rep.error;
  // No torn last row: the file ends at a whole row, and every row in it parses.
  std::ifstream in(csv, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "torn last row";
  EXPECT_LE(text.size(), 64u * 1024u);
  const auto parsed = vsa::hw::read_bench_csv(csv);
  // The rows before the failure are all there; rows_written counts exactly those (issue 19),
  // and every pushed row is either written, lost to the failure or dropped.
  EXPECT_GE(parsed.rows.size(), 100u);
  EXPECT_EQ(parsed.rows.size(), rep.written);
  EXPECT_EQ(rep.written + rep.failed_rows + rep.dropped, 3000u);
  for (std::size_t i = 0; i < parsed.rows.size(); ++i) {
    ASSERT_EQ(parsed.rows[i][3], static_cast<double>(i)) << "row " << i;  // seq
  }
  // The sidecar says so.
  const auto j = vsa::test::read_json(fs::path(csv.string() + ".json"));
  EXPECT_FALSE(j.at("complete").get<bool>());
  EXPECT_EQ(j.at("rows").get<std::uint64_t>(), rep.written);
  EXPECT_EQ(j.at("rows_failed").get<std::uint64_t>(), rep.failed_rows);
  EXPECT_EQ(j.at("log_error").get<std::string>(), rep.error);
  EXPECT_EQ(j.at("outcome"), "completed");
  fs::remove(csv);
  fs::remove(fs::path(csv.string() + ".json"));
}

TEST(Log, ASidecarThatCannotBeWrittenFailsTheStartAndLeavesNothing) {
  // The header fits under 1 KiB, the sidecar does not.
  const fs::path dir = vsa::test::unique_temp("vsa_log_sidecar_dir");
  fs::create_directories(dir);
  const fs::path csv = dir / "bench.csv";
  const ChildReport rep = with_file_size_limit(1024, [&](ChildReport& r) {
    try {
      vsa::hw::CsvLogger log(csv, {{"scenario", std::string(2000, 'x')}});
    } catch (const std::runtime_error& e) {
      r.threw = true;
      copy_error(r, e.what());
    }
  });
  EXPECT_TRUE(rep.threw);
  EXPECT_NE(std::string(rep.error).find("cannot write " + csv.string() + ".json: File too large"),
            std::string::npos)
      << rep.error;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  EXPECT_TRUE(left.empty()) << "left behind: " << (left.empty() ? "" : left.front());
  fs::remove_all(dir);
}

TEST(Log, DevFullIsAnErrorAtTheStartNamingThePath) {
  try {
    vsa::hw::CsvLogger log("/dev/full", {});
    FAIL() << "a log on /dev/full started";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot write /dev/full: No space left on device");
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full"));  // a device is never removed
  EXPECT_FALSE(fs::exists("/dev/full.json"));
}

TEST(Log, FlushIntervalAbove100MsIsRefused) {
  vsa::hw::LogOptions o;
  o.flush_interval = 250ms;
  EXPECT_THROW(vsa::hw::CsvLogger(vsa::test::unique_temp("vsa_log_slow.csv"), {}, o),
               std::invalid_argument);
}

#ifdef VSA_HAVE_MATIO
TEST(Log, ExportsEveryColumnToMat) {
  vsa::hw::BenchLog log;
  log.columns = {"t", "theta"};
  log.rows = {{0.0, 1.5}, {0.001, 2.5}, {0.002, -3.5}};
  const fs::path mat = vsa::test::unique_temp("vsa_log.mat");
  vsa::hw::export_mat(log, mat);
  mat_t* f = Mat_Open(mat.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(f, nullptr);
  matvar_t* v = Mat_VarRead(f, "theta");
  ASSERT_NE(v, nullptr);
  ASSERT_EQ(v->dims[0], 3u);
  const auto* d = static_cast<const double*>(v->data);
  EXPECT_EQ(d[0], 1.5);
  EXPECT_EQ(d[2], -3.5);
  Mat_VarFree(v);
  Mat_Close(f);
  fs::remove(mat);
}

TEST(Log, AMatExportThatFailsNamesThePathAndLeavesThePreviousFile) {
  vsa::hw::BenchLog log;
  log.columns = {"t", "theta"};
  for (int i = 0; i < 20000; ++i) log.rows.push_back({1e-3 * i, 0.5 * i});  // 320 kB of data
  const fs::path dir = vsa::test::unique_temp("vsa_mat_dir");
  fs::create_directories(dir);
  const fs::path mat = dir / "bench.mat";
  { std::ofstream(mat) << "previous"; }
  const ChildReport rep = with_file_size_limit(64 * 1024, [&](ChildReport& r) {
    try {
      vsa::hw::export_mat(log, mat);
    } catch (const vsa::IoError& e) {
      r.threw = true;
      copy_error(r, e.what());
    }
  });
  EXPECT_TRUE(rep.threw);
  const std::string error = rep.error;
  EXPECT_EQ(error.rfind("cannot write " + mat.string() + ": ", 0), 0u) << error;
  EXPECT_NE(error.find("File too large"), std::string::npos) << error;
  std::ifstream in(mat);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "previous");
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"bench.mat"});
  try {
    vsa::hw::export_mat(log, "/dev/full");
    ADD_FAILURE() << "a .mat export to /dev/full succeeded";
  } catch (const vsa::IoError& e) {
    EXPECT_STREQ(e.what(), "cannot write /dev/full: No space left on device");
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  fs::remove_all(dir);
}
#endif

// Issue 19, item 6: the log's branches no other test reached.

TEST(Log, AFullRingDropsAndCountsRowsAndTheFileHoldsTheRest) {
  // 20 000 rows pushed at once into a ring of 16: the writer cannot keep up, push() says so, the
  // rows it refused are counted, and the file and the sidecar account for every row pushed.
  const fs::path csv = vsa::test::unique_temp("vsa_log_overflow.csv");
  vsa::hw::LogOptions opt;
  opt.ring = 16;
  vsa::hw::CsvLogger log(csv, {}, opt);
  std::uint64_t refused = 0;
  for (std::uint64_t i = 0; i < 20000; ++i) refused += log.push(sample(i)) ? 0 : 1;
  log.close();
  EXPECT_GT(log.rows_dropped(), 0u);
  EXPECT_EQ(log.rows_dropped(), refused);
  const auto parsed = vsa::hw::read_bench_csv(csv);
  EXPECT_EQ(parsed.rows.size() + log.rows_dropped(), 20000u);
  EXPECT_EQ(parsed.rows.size(), log.rows_written());
  const auto side = vsa::test::read_json(log.sidecar_path());
  EXPECT_EQ(side.at("rows_dropped").get<std::uint64_t>(), log.rows_dropped());
  EXPECT_EQ(side.at("rows").get<std::uint64_t>(), log.rows_written());
  fs::remove(csv);
  fs::remove(log.sidecar_path());
}

TEST(Log, AFileWithoutAHeaderIsRefusedWithItsName) {
  const fs::path csv = vsa::test::unique_temp("vsa_log_empty.csv");
  { std::ofstream out(csv); }
  try {
    vsa::hw::read_bench_csv(csv);
    ADD_FAILURE() << "an empty file was read as a log";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(csv.string() + ": no header"), std::string::npos)
        << e.what();
  }
  fs::remove(csv);
}
