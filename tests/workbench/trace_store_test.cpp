// The trace store: the raw samples read back equal those appended, in memory and spilled to its
// temporary file; the envelope is the columns' min/max; a failing write gives a message and an
// envelope-only store, not a crash.
#include "vsa/workbench/trace_store.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../scratch.hpp"
#include "vsa/workbench/csv_export.hpp"

namespace vsa::workbench {
namespace {

Sample numbered(std::size_t i) {
  Sample s;
  s.t = 1e-6 * static_cast<double>(i);
  s.theta = std::sin(static_cast<double>(i));
  s.T_pm = (i % 2) != 0 ? 1.0 : -1.0;  // switching every sample, like the SMC torque
  s.theta1 = static_cast<double>(i);
  return s;
}

std::vector<Sample> run(std::size_t first, std::size_t n) {
  std::vector<Sample> out;
  for (std::size_t i = first; i < first + n; ++i) out.push_back(numbered(i));
  return out;
}

void expect_equal(const std::vector<Sample>& got, const std::vector<Sample>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    for (const SampleColumn& c : kSampleColumns) {
      ASSERT_EQ(got[i].*c.member, want[i].*c.member) << c.name << " of sample " << i;
    }
  }
}

TEST(TraceStore, ARawWindowReadBackEqualsWhatWasAppendedWithAndWithoutSpill) {
  for (const std::size_t memory : {std::size_t{1} << 20, std::size_t{1000}}) {
    TraceStore::Options options;
    options.memory_samples = memory;
    TraceStore store(options);
    const std::size_t n = 50000;
    // Odd batch sizes: windows straddle the file and the write buffer.
    for (std::size_t i = 0; i < n;) {
      const std::size_t batch = std::min<std::size_t>(1 + i % 777, n - i);
      store.append(run(i, batch));
      i += batch;
    }
    ASSERT_EQ(store.spilled(), memory < n);
    ASSERT_TRUE(store.raw_available()) << store.error();
    ASSERT_EQ(store.size(), n);
    expect_equal(store.read(0, n), run(0, n));
    expect_equal(store.read(12345, 1000), run(12345, 1000));
    expect_equal(store.read(n - 10, 100), run(n - 10, 10));  // clamped at the end
    EXPECT_TRUE(store.read(n, 5).empty());
    EXPECT_EQ(store.back().t, numbered(n - 1).t);
    EXPECT_EQ(store.lower_bound(numbered(31415).t), 31415u);
    EXPECT_EQ(store.lower_bound(numbered(31415).t - 0.5e-6), 31415u);
    EXPECT_EQ(store.lower_bound(-1.0), 0u);
    EXPECT_EQ(store.lower_bound(1.0), n);
  }
}

TEST(TraceStore, ASpilledRunKeepsOnlyItsEnvelopeAndABufferInMemory) {
  TraceStore::Options options;
  options.memory_samples = 4096;
  TraceStore store(options);
  const std::size_t n = 400000;  // 57.6 MB of samples
  for (std::size_t i = 0; i < n; ++i) store.append(numbered(i));
  ASSERT_TRUE(store.spilled());
  // Envelopes: 18 columns × 8 B per 64 samples (+ a third) ≈ 0.9 MB; buffer ≤ 4096 samples.
  EXPECT_LT(store.bytes(), std::size_t{3} << 20);
  const MinMaxPyramid& torque = store.envelope(&Sample::T_pm);
  EXPECT_EQ(torque.query(0, n).lo, -1.0f);
  EXPECT_EQ(torque.query(0, n).hi, 1.0f);
  EXPECT_EQ(store.envelope(&Sample::theta1).query(0, n).hi, static_cast<float>(n - 1));
  expect_equal(store.read(n - 5000, 5000), run(n - 5000, 5000));
}

TEST(TraceStore, AReservedStoreHoldsItsMemoryPartFromTheFirstSampleSoAppendsNeverGrowIt) {
  // The live run's store: a drain must not copy the history, so the memory part is allocated
  // whole at the start and appending up to memory_samples leaves its size where it was.
  TraceStore::Options options;
  options.memory_samples = 20000;
  options.reserve = true;
  TraceStore reserved(options);
  reserved.append(numbered(0));
  const std::size_t at_start = reserved.bytes();
  EXPECT_GE(at_start, (options.memory_samples + 1) * sizeof(Sample));
  for (std::size_t i = 1; i < options.memory_samples; ++i) reserved.append(numbered(i));
  EXPECT_FALSE(reserved.spilled());
  // What grew is the envelopes and the bins' times (60–120 kB): under a tenth of the raw samples.
  EXPECT_LT(reserved.bytes() - at_start, options.memory_samples * sizeof(Sample) / 10);
  expect_equal(reserved.read(0, options.memory_samples), run(0, options.memory_samples));
  // Without the reservation the vector grows as samples come (and copies itself as it does).
  options.reserve = false;
  TraceStore grown(options);
  grown.append(numbered(0));
  EXPECT_LT(grown.bytes(), at_start / 100);
}

TEST(TraceStore, CopiesShareTheSamples) {
  TraceStore a;
  a.append(run(0, 10));
  const TraceStore b = a;  // a pin or a ghost: no copy of the samples
  a.append(numbered(10));
  EXPECT_EQ(b.size(), 11u);
}

TEST(TraceStore, AFullDiskGivesAMessageAndTheEnvelopeNotACrash) {
  const int full = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
  ASSERT_GE(full, 0);
  TraceStore::Options options;
  options.memory_samples = 100;
  options.spill_fd = full;  // every write: ENOSPC
  TraceStore store(options);
  store.append(run(0, 1000));
  EXPECT_FALSE(store.raw_available());
  EXPECT_NE(store.error().find("No space left"), std::string::npos) << store.error();
  EXPECT_TRUE(store.read(0, 10).empty());
  EXPECT_EQ(store.size(), 1000u);
  EXPECT_EQ(store.envelope(&Sample::T_pm).query(0, 1000).hi, 1.0f);
  EXPECT_EQ(store.back().t, numbered(999).t);
}

TEST(TraceStore, DroppingTheRawSamplesKeepsTheEnvelopeAndClosesTheFile) {
  const std::filesystem::path file = vsa::test::unique_temp("vsa_trace_drop", ".raw");
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  ASSERT_GE(fd, 0);
  std::filesystem::remove(file);  // the store's file is unlinked, as its own would be
  TraceStore::Options options;
  options.memory_samples = 100;
  options.spill_fd = fd;
  TraceStore store(options);
  store.append(run(0, 1000));
  ASSERT_TRUE(store.spilled());
  ASSERT_TRUE(store.raw_available());
  const TraceStore shared = store;  // the results' handle, the ghost's: one store
  store.drop_raw("the ghost keeps its envelope only");
  EXPECT_FALSE(shared.raw_available());
  EXPECT_EQ(shared.error(), "the ghost keeps its envelope only");
  EXPECT_TRUE(shared.read(0, 10).empty());
  EXPECT_EQ(shared.size(), 1000u);
  EXPECT_EQ(shared.envelope(&Sample::T_pm).query(0, 1000).lo, -1.0f);
  EXPECT_EQ(shared.envelope(&Sample::theta1).query(0, 1000).hi, 999.0f);
  // The file is closed, so its blocks are free.
  EXPECT_EQ(::fcntl(fd, F_GETFD), -1);
  EXPECT_EQ(errno, EBADF);
  EXPECT_LT(shared.bytes(), std::size_t{64} << 10);
}

TEST(TraceStore, SpillsToTmpdirWhenSetElseToVarTmpNotToATmpfsTmp) {
  const char* was = std::getenv("TMPDIR");
  const std::string saved = was != nullptr ? was : "";
  ::setenv("TMPDIR", "/some/where", 1);
  EXPECT_EQ(default_spill_dir(), std::filesystem::path("/some/where"));
  ::unsetenv("TMPDIR");
  if (::access("/var/tmp", W_OK | X_OK) == 0) {
    EXPECT_EQ(default_spill_dir(), std::filesystem::path("/var/tmp"));
  } else {
    EXPECT_EQ(default_spill_dir(), std::filesystem::temp_directory_path());
  }
  if (was != nullptr) ::setenv("TMPDIR", saved.c_str(), 1);
}

TEST(TraceStore, AFolderThatCannotHoldTheFileGivesAMessage) {
  TraceStore::Options options;
  options.memory_samples = 10;
  options.spill_dir = "/nonexistent/folder";
  TraceStore store(options);
  store.append(run(0, 100));
  EXPECT_FALSE(store.raw_available());
  EXPECT_NE(store.error().find("/nonexistent/folder"), std::string::npos) << store.error();
}

TEST(TraceStore, CsvExportOfASpilledRunWritesEverySampleInTheRange) {
  TraceStore::Options options;
  options.memory_samples = 1000;
  RunResult r;
  r.label = "every step";
  r.samples = TraceStore(options);
  r.samples.append(run(0, 200000));  // 0 … 0.199999 s
  ASSERT_TRUE(r.samples.spilled());
  const auto file = vsa::test::unique_temp("vsa_trace_store_export", ".csv");
  write_csv(file, {r}, false, 0.1, 0.15);
  std::size_t in_range = 0;  // counted on the samples themselves (1e-6 · i is not exact)
  for (const Sample& x : run(0, 200000)) in_range += x.t >= 0.1 && x.t <= 0.15 ? 1 : 0;
  ASSERT_GT(in_range, 49990u);
  std::ifstream in(file);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 1 + in_range);  // the header and every sample
  std::filesystem::remove(file);
}

TEST(TraceStore, CsvExportOfARunWhoseRawSamplesAreGoneSaysWhy) {
  TraceStore::Options options;
  options.memory_samples = 10;
  options.spill_dir = "/nonexistent/folder";
  RunResult r;
  r.label = "lost";
  r.samples = TraceStore(options);
  r.samples.append(run(0, 100));
  const auto file = vsa::test::unique_temp("vsa_trace_store_lost", ".csv");
  EXPECT_THROW(write_csv(file, {r}, false), std::runtime_error);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace vsa::workbench
