// The live run's chunked sample log: appending never moves what is stored, clear() keeps the
// chunks, and the contents are the samples appended, in order.
#include "vsa/workbench/sample_log.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace vsa::workbench {
namespace {

std::vector<Sample> numbered(std::size_t first, std::size_t n) {
  std::vector<Sample> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i].t = static_cast<double>(first + i);
  return out;
}

TEST(SampleLog, AppendingAcrossChunksKeepsOrderAndNeverMovesAStoredSample) {
  SampleLog log;
  log.append(numbered(0, 10));
  const Sample* first = &log.front();
  // Batches of odd sizes, so that batches straddle chunk boundaries; a std::vector would have
  // reallocated (and copied its history) several times by 5 chunks.
  std::size_t n = 10;
  while (n < 5 * SampleLog::kChunkSamples + 17) {
    const std::size_t batch = 1 + n % 997;
    log.append(numbered(n, batch));
    n += batch;
    ASSERT_EQ(&log.front(), first) << "after " << n << " samples";
  }
  ASSERT_EQ(log.size(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(log[i].t, static_cast<double>(i)) << i;
  EXPECT_EQ(log.back().t, static_cast<double>(n - 1));
  std::size_t seen = 0;
  log.for_each([&](const Sample& s) { EXPECT_EQ(s.t, static_cast<double>(seen++)); });
  EXPECT_EQ(seen, n);
  const std::vector<Sample> copy = log.to_vector();
  ASSERT_EQ(copy.size(), n);
  EXPECT_EQ(copy[SampleLog::kChunkSamples].t, static_cast<double>(SampleLog::kChunkSamples));
}

TEST(SampleLog, ClearKeepsTheChunksSoTheNextRunAllocatesNothing) {
  SampleLog log;
  log.append(numbered(0, 3 * SampleLog::kChunkSamples));
  const std::size_t capacity = log.capacity();
  const Sample* first = &log.front();
  log.clear();
  EXPECT_TRUE(log.empty());
  log.append(numbered(100, 2 * SampleLog::kChunkSamples));
  EXPECT_EQ(log.capacity(), capacity);
  EXPECT_EQ(&log.front(), first);
  EXPECT_EQ(log.front().t, 100.0);
  EXPECT_EQ(log.size(), 2 * SampleLog::kChunkSamples);
}

}  // namespace
}  // namespace vsa::workbench
