#pragma once
// The samples of one run, kept so that memory does not grow with the output step: the min/max
// envelope of every column (MinMaxPyramid) in memory, and the raw samples in memory for a short
// run or, past Options::memory_samples, in an unlinked temporary file written with checked
// write() and read back with pread() (the page cache behind pread is not the process's resident
// memory; touched pages of a mapping would be). Plots draw the envelope at full view and read the
// raw samples of a zoomed-in window; CSV export reads them all back, so nothing is lost.
//
// A TraceStore is a handle: copies share the same samples (a pinned reference, the ghost and the
// results hold one run once). One thread appends; once the store is handed over (the study's
// results are posted) it is only read, from any thread.
#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/workbench/minmax_pyramid.hpp"

namespace vsa::workbench {

// Where spilled raw samples go: $TMPDIR when set, else /var/tmp (on disk by the FHS; /tmp is a
// tmpfs, that is memory, on Arch, Fedora and Debian 13), else temp_directory_path().
std::filesystem::path default_spill_dir();

// Where a TraceStore keeps its raw samples (outside the class: GCC refuses a nested struct with
// default member initializers as a default argument of the enclosing class).
struct TraceStoreOptions {
  // Raw samples kept in memory before they go to the file: 256 k × 144 B = 36 MB, so every
  // shipped study at its own output step stays in memory, as before.
  std::size_t memory_samples = std::size_t{1} << 18;
  // Allocate the memory part whole at the start (address space; its pages are touched only as
  // samples arrive), so that appending never moves the history: the live run appends on the GUI
  // thread, where doubling a vector copied up to 18 MB inside one drain.
  bool reserve = false;
  std::filesystem::path spill_dir = default_spill_dir();
  // An open file to spill into instead of a new temporary one (taken over and closed by the
  // store): the tests give it /dev/full to see a failing write.
  int spill_fd = -1;
};

class TraceStore {
 public:
  using Options = TraceStoreOptions;

  TraceStore() : TraceStore(Options{}) {}
  explicit TraceStore(Options options);
  // A store holding `samples` (in memory below the threshold, as a std::vector did).
  static TraceStore from(std::span<const Sample> samples, Options options = {});

  void append(const Sample& s);
  void append(std::span<const Sample> samples);

  std::size_t size() const;
  bool empty() const { return size() == 0; }
  const Sample& front() const;  // precondition: !empty()
  const Sample& back() const;   // precondition: !empty()

  // False when the spill file could not be written: the envelope is complete, the raw samples
  // are gone (read() returns nothing) and error() says why.
  bool raw_available() const;
  // Gives the raw samples up: the memory part and the file (its disk space comes back); the
  // envelope stays and error() says `why`. The study's ghost does this once it has spilled: it is
  // drawn faintly, from its envelope, at any zoom.
  void drop_raw(const std::string& why);
  bool spilled() const;
  const std::string& error() const;

  // The raw samples [first, first + count) (clamped to size()); empty when !raw_available().
  std::vector<Sample> read(std::size_t first, std::size_t count) const;
  // Calls f(std::span<const Sample>) for the raw samples [first, last) in pieces of at most
  // 64 k samples, in order (for export without holding the run twice).
  template <class F>
  void for_each_piece(std::size_t first, std::size_t last, F&& f) const {
    constexpr std::size_t kPiece = 65536;
    for (std::size_t i = first; i < last && raw_available(); i += kPiece) {
      const std::vector<Sample> piece = read(i, std::min(kPiece, last - i));
      if (piece.empty()) return;
      f(std::span<const Sample>(piece));
    }
  }
  // The index of the first sample with t >= t_s (size() when none); samples are in time order.
  std::size_t lower_bound(double t_s) const;
  // The time of the first sample of level-0 bin `bin` of the envelopes (a plot column's bins).
  const std::vector<double>& bin_start_t() const;
  // The envelope of one column of Sample, e.g. &Sample::T_pm.
  const MinMaxPyramid& envelope(double Sample::*column) const;
  // Memory held, bytes: the envelopes plus the raw samples kept in memory.
  std::size_t bytes() const;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace vsa::workbench
