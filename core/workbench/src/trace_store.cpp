#include "vsa/workbench/trace_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace vsa::workbench {

namespace {
constexpr std::size_t kColumns = std::size(kSampleColumns);
constexpr std::size_t kWriteBuffer = 4096;  // samples written to the file at once (576 kB)

std::size_t column_index(double Sample::*column) {
  for (std::size_t i = 0; i < kColumns; ++i) {
    if (kSampleColumns[i].member == column) return i;
  }
  throw std::invalid_argument("TraceStore: not a column of vsa::Sample");
}

// An unlinked file in `dir`: O_TMPFILE where the filesystem has it, else mkstemp + unlink.
int open_unlinked(const std::filesystem::path& dir, std::string& error) {
  int fd = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0) return fd;
  std::string name = (dir / "vsa-trace-XXXXXX").string();
  fd = ::mkstemp(name.data());
  if (fd < 0) {
    error =
        "cannot create a file for the raw samples in " + dir.string() + ": " + std::strerror(errno);
    return -1;
  }
  ::unlink(name.c_str());
  return fd;
}
}  // namespace

std::filesystem::path default_spill_dir() {
  const char* tmpdir = std::getenv("TMPDIR");
  if (tmpdir != nullptr && *tmpdir != '\0') return tmpdir;
  if (::access("/var/tmp", W_OK | X_OK) == 0) return "/var/tmp";
  return std::filesystem::temp_directory_path();
}

struct TraceStore::State {
  Options options;
  std::array<MinMaxPyramid, kColumns> envelopes;
  std::vector<double> bin_t;  // t of the first sample of each level-0 bin
  std::size_t size = 0;
  Sample first, last;
  std::vector<Sample> memory;  // all raw samples (not spilled) or those not yet written
  int fd = -1;
  std::size_t written = 0;  // samples in the file
  bool spilled = false, raw_ok = true;
  std::string error;

  ~State() {
    if (fd >= 0) ::close(fd);
  }

  void fail(const std::string& why) {
    error = why;
    raw_ok = false;
    memory.clear();
    memory.shrink_to_fit();
  }

  // Every sample in `memory` to the file, or the store's raw part marked gone with the reason.
  void flush() {
    const auto* bytes = reinterpret_cast<const char*>(memory.data());
    std::size_t left = memory.size() * sizeof(Sample);
    while (left > 0) {
      const ssize_t n = ::write(fd, bytes, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        fail(std::string("the raw samples could not be written to the temporary file (") +
             (n < 0 ? std::strerror(errno) : "nothing written") +
             "): the plot shows their envelope only and the CSV export has no rows");
        return;
      }
      bytes += n;
      left -= static_cast<std::size_t>(n);
    }
    written += memory.size();
    memory.clear();
  }

  void spill() {
    fd = options.spill_fd >= 0 ? options.spill_fd : open_unlinked(options.spill_dir, error);
    spilled = true;
    if (fd < 0) {
      fail(error);
      return;
    }
    flush();
    memory.shrink_to_fit();  // from here at most kWriteBuffer samples in memory
    memory.reserve(kWriteBuffer);
  }
};

TraceStore::TraceStore(Options options) : state_(std::make_shared<State>()) {
  state_->options = std::move(options);
  // One more than memory_samples: the store spills when it would hold more.
  if (state_->options.reserve) state_->memory.reserve(state_->options.memory_samples + 1);
}

TraceStore TraceStore::from(std::span<const Sample> samples, Options options) {
  TraceStore store(std::move(options));
  store.append(samples);
  return store;
}

void TraceStore::append(const Sample& s) {
  State& st = *state_;
  if (st.size % MinMaxPyramid::kBlock == 0) st.bin_t.push_back(s.t);
  for (std::size_t c = 0; c < kColumns; ++c) st.envelopes[c].add(s.*kSampleColumns[c].member);
  if (st.size == 0) st.first = s;
  st.last = s;
  ++st.size;
  if (!st.raw_ok) return;
  st.memory.push_back(s);
  if (!st.spilled) {
    if (st.memory.size() > st.options.memory_samples) st.spill();
  } else if (st.memory.size() >= kWriteBuffer) {
    st.flush();
  }
}

void TraceStore::append(std::span<const Sample> samples) {
  for (const Sample& s : samples) append(s);
}

void TraceStore::drop_raw(const std::string& why) {
  State& st = *state_;
  st.fail(why);
  if (st.fd >= 0) ::close(st.fd);
  st.fd = -1;
}

std::size_t TraceStore::size() const {
  return state_->size;
}
const Sample& TraceStore::front() const {
  return state_->first;
}
const Sample& TraceStore::back() const {
  return state_->last;
}
bool TraceStore::raw_available() const {
  return state_->raw_ok;
}
bool TraceStore::spilled() const {
  return state_->spilled;
}
const std::string& TraceStore::error() const {
  return state_->error;
}
const std::vector<double>& TraceStore::bin_start_t() const {
  return state_->bin_t;
}
const MinMaxPyramid& TraceStore::envelope(double Sample::*column) const {
  return state_->envelopes[column_index(column)];
}

std::vector<Sample> TraceStore::read(std::size_t first, std::size_t count) const {
  const State& st = *state_;
  if (!st.raw_ok || first >= st.size) return {};
  count = std::min(count, st.size - first);
  if (!st.spilled)
    return {st.memory.begin() + static_cast<std::ptrdiff_t>(first),
            st.memory.begin() + static_cast<std::ptrdiff_t>(first + count)};
  std::vector<Sample> out(count);
  // From the file up to `written`, the rest from the write buffer.
  const std::size_t from_file = first < st.written ? std::min(count, st.written - first) : 0;
  auto* bytes = reinterpret_cast<char*>(out.data());
  std::size_t left = from_file * sizeof(Sample);
  auto offset = static_cast<off_t>(first * sizeof(Sample));
  while (left > 0) {
    const ssize_t n = ::pread(st.fd, bytes, left, offset);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return {};  // the file went bad after it was written: nothing rather than junk
    bytes += n;
    offset += n;
    left -= static_cast<std::size_t>(n);
  }
  const std::size_t buffered_from = first + from_file - st.written;
  std::copy_n(st.memory.begin() + static_cast<std::ptrdiff_t>(buffered_from), count - from_file,
              out.begin() + static_cast<std::ptrdiff_t>(from_file));
  return out;
}

std::size_t TraceStore::lower_bound(double t_s) const {
  const State& st = *state_;
  if (st.size == 0 || st.last.t < t_s) return st.size;
  // The bin that holds the answer from the bins' first times, then its samples.
  const auto after = std::upper_bound(st.bin_t.begin(), st.bin_t.end(), t_s);
  if (after == st.bin_t.begin()) return 0;
  const auto bin = static_cast<std::size_t>(after - st.bin_t.begin()) - 1;
  const std::size_t first = bin * MinMaxPyramid::kBlock;
  const std::vector<Sample> block = read(first, MinMaxPyramid::kBlock);
  if (block.empty()) return first;  // raw part gone: the bin's start is as close as it gets
  const auto it = std::lower_bound(block.begin(), block.end(), t_s,
                                   [](const Sample& s, double t) { return s.t < t; });
  return first + static_cast<std::size_t>(it - block.begin());
}

std::size_t TraceStore::bytes() const {
  const State& st = *state_;
  std::size_t n =
      sizeof(State) + st.bin_t.capacity() * sizeof(double) + st.memory.capacity() * sizeof(Sample);
  for (const MinMaxPyramid& e : st.envelopes) n += e.bytes() - sizeof(MinMaxPyramid);
  return n;
}

}  // namespace vsa::workbench
