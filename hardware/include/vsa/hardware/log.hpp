#pragma once
// Bench logging off the control thread: every cycle to CSV, plus a JSON sidecar (<csv>.json).
// The control thread pushes into a wait-free SPSC ring; a writer thread formats whole rows and
// hands them to the kernel with single write() calls at least every flush interval, so a kill -9
// loses at most the last flush interval (+ one poll) and never leaves half a row behind.
// Every write is checked. On a write failure (a full disk, a file size limit, an I/O error) the
// logger truncates the CSV back to its last whole row, stops writing (later rows are counted in
// rows_failed(), not rows_written()) and reports the path and the reason through failed() and
// error(); close() still writes the sidecar, with "log_error" and "complete": false.
#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "vsa/hardware/bench.hpp"

namespace vsa::hw {

struct LogOptions {
  std::chrono::milliseconds flush_interval{50};  // ≤ 100 ms is the crash-safety promise
  std::size_t ring = 1 << 17;                    // rows buffered between the threads
};

// One column of the bench log, declared once in bench_columns(): the CSV header, each row's value
// (read through `get` from the column's own BenchSample field, never by position), the sidecar's
// column list (name, unit, doc), the reader samples_from_log (`set`) and the .mat variables (named
// by the header) all come from it.
struct BenchColumn {
  enum class Kind {
    kReal,   // written as the shortest exact decimal
    kCount,  // an integer field (sequence number, flag, bit set): written as an integer
  };
  std::string_view name;
  std::string_view unit;  // "1" for dimensionless counts and flags
  std::string_view doc;   // one line
  Kind kind;
  double (*get)(const BenchSample&);
  void (*set)(BenchSample&, double);
};
// The columns in CSV order.
std::span<const BenchColumn> bench_columns();
// One CSV row (with its '\n') for a sample.
std::string format_row(const BenchSample& s);

class CsvLogger : public SampleSink {
 public:
  // Creates (truncates) the CSV, writes the header row and the sidecar with `meta` (scenario,
  // gains, …) plus protocol and app versions and the start time. Throws std::runtime_error
  // naming the path and the reason when the CSV or the sidecar cannot be written.
  CsvLogger(const std::filesystem::path& csv, nlohmann::json meta, LogOptions options = {});
  ~CsvLogger() override;
  CsvLogger(const CsvLogger&) = delete;
  CsvLogger& operator=(const CsvLogger&) = delete;

  bool push(const BenchSample& s) override;  // wait-free; false (and counted) if the ring is full
  // Drains the ring, writes the last rows, closes the CSV and rewrites the sidecar with `final`
  // merged in (link statistics, end reason). Idempotent. A write failure of the CSV does not
  // throw (see failed()); the sidecar's does (std::runtime_error, path and reason), after
  // recording it in error(). The sidecar is replaced by rename, never left half written.
  void close(const nlohmann::json& final_info = {});

  std::uint64_t rows_written() const { return rows_written_.load(); }  // whole rows in the CSV
  std::uint64_t rows_dropped() const { return rows_dropped_.load(); }  // the ring was full
  std::uint64_t rows_failed() const { return rows_failed_.load(); }    // lost to a write failure
  // A write of the CSV (or of the sidecar) failed: the log holds only the rows before it.
  // Thread-safe; may be polled while logging.
  bool failed() const { return failed_.load(); }
  std::string error() const;  // "cannot write <path>: <strerror>", empty unless failed()
  const std::filesystem::path& csv_path() const { return csv_; }
  std::filesystem::path sidecar_path() const;

 private:
  void run();
  bool write_rows(const std::string& text);  // false (and failed) on a write failure
  void fail(const std::string& what, int err);
  void write_sidecar(const nlohmann::json& j) const;

  std::filesystem::path csv_;
  nlohmann::json meta_;
  LogOptions options_;
  int fd_ = -1;
  boost::lockfree::spsc_queue<BenchSample> ring_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> rows_written_{0}, rows_dropped_{0}, rows_failed_{0};
  std::atomic<bool> failed_{false};
  std::uint64_t good_bytes_ = 0;  // the CSV's size up to its last whole row (writer thread)
  mutable std::mutex error_mutex_;
  std::string error_;
  std::thread writer_;
  bool closed_ = false;
};

// The rows of a bench CSV (header checked); a trailing line without '\n' is not a row.
// Throws std::runtime_error naming the line of a malformed row.
struct BenchLog {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};
BenchLog read_bench_csv(const std::filesystem::path& csv);
// The index of the column `name` in `log`; throws std::runtime_error naming it if there is none.
std::size_t column_index(const BenchLog& log, std::string_view name);
// The samples of a bench log, for replay (columns matched by name; missing ones stay zero).
std::vector<BenchSample> samples_from_log(const BenchLog& log);

// Writes every column of a bench CSV as a double vector of that name to a MATLAB .mat file
// (MAT 5, libmatio); the file appears complete or not at all. Throws vsa::IoError (a
// std::runtime_error) naming the path and the reason; throws if built without libmatio.
void export_mat(const BenchLog& log, const std::filesystem::path& mat);

}  // namespace vsa::hw
