#include "vsa/hardware/log.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "vsa/core/output_file.hpp"

#ifdef VSA_HAVE_MATIO
#include <matio.h>
#endif

#ifndef VSA_APP_VERSION
#define VSA_APP_VERSION "unknown"
#endif

namespace vsa::hw {

namespace {

using Kind = BenchColumn::Kind;

template <auto Field>
double get_field(const BenchSample& s) {
  return static_cast<double>(s.*Field);
}
template <auto Field>
void set_field(BenchSample& s, double v) {
  s.*Field = static_cast<std::remove_cvref_t<decltype(s.*Field)>>(v);
}

// A column is named after its BenchSample field and reads that field: the header cannot disagree
// with the value.
// clang-format off
#define VSA_BENCH_COLUMN(field, kind, unit, doc)                        \
  BenchColumn{#field, unit, doc, kind, &get_field<&BenchSample::field>, \
              &set_field<&BenchSample::field>}
// clang-format on

constexpr BenchColumn kColumns[] = {
    VSA_BENCH_COLUMN(host_time, Kind::kReal, "s", "host clock since the loop started"),
    VSA_BENCH_COLUMN(rig_time, Kind::kReal, "s", "the rig's clock, from its telemetry"),
    VSA_BENCH_COLUMN(t, Kind::kReal, "s", "time since arming (the reference's time); 0 disarmed"),
    VSA_BENCH_COLUMN(seq, Kind::kCount, "1", "telemetry sequence number (wraps at 65536)"),
    VSA_BENCH_COLUMN(theta, Kind::kReal, "rad", "load angle θ, measured"),
    VSA_BENCH_COLUMN(omega, Kind::kReal, "rad/s", "load velocity dθ/dt, measured"),
    VSA_BENCH_COLUMN(theta_pm, Kind::kReal, "rad", "motor angle θ_pm, measured"),
    VSA_BENCH_COLUMN(omega_pm, Kind::kReal, "rad/s", "motor velocity dθ_pm/dt, measured"),
    VSA_BENCH_COLUMN(theta_d, Kind::kReal, "rad", "reference angle θd"),
    VSA_BENCH_COLUMN(e1, Kind::kReal, "rad", "tracking error e1 = θ − θd"),
    VSA_BENCH_COLUMN(s1, Kind::kReal, "rad/s", "sliding variable s1 of the control law"),
    VSA_BENCH_COLUMN(T_cmd, Kind::kReal, "N*m", "torque commanded, after the host's limit"),
    VSA_BENCH_COLUMN(T_meas, Kind::kReal, "N*m", "torque the rig reports applying"),
    VSA_BENCH_COLUMN(T_d_hat, Kind::kReal, "N*m", "disturbance estimate of the observer"),
    VSA_BENCH_COLUMN(K, Kind::kReal, "N*m/rad", "nominal stiffness at this instant"),
    VSA_BENCH_COLUMN(armed, Kind::kCount, "1", "1 while the controller drives the rig"),
    VSA_BENCH_COLUMN(saturated, Kind::kCount, "1", "1 when the command hit the torque limit"),
    VSA_BENCH_COLUMN(status, Kind::kCount, "bits",
                     "the telemetry's status bits (docs/protocol.md, Telemetry)"),
    VSA_BENCH_COLUMN(faults, Kind::kCount, "bits",
                     "the telemetry's fault bits (docs/protocol.md, Telemetry)"),
    VSA_BENCH_COLUMN(period_us, Kind::kReal, "us", "time since the previous telemetry"),
    VSA_BENCH_COLUMN(latency_us, Kind::kReal, "us", "telemetry received to command written"),
    VSA_BENCH_COLUMN(rtt_us, Kind::kReal, "us",
                     "command written to the telemetry echoing it; 0 if none this cycle"),
};

#undef VSA_BENCH_COLUMN

}  // namespace

std::span<const BenchColumn> bench_columns() {
  return kColumns;
}

namespace {

void put(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact round trip
  out.append(buf, r.ptr);
}
void put(std::string& out, std::uint64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

std::string format_row(const BenchSample& s) {
  std::string r;
  r.reserve(256);
  for (const BenchColumn& c : kColumns) {
    if (c.kind == Kind::kCount) {
      put(r, static_cast<std::uint64_t>(c.get(s)));
    } else {
      put(r, c.get(s));
    }
    r += ',';
  }
  r.back() = '\n';
  return r;
}

CsvLogger::CsvLogger(const std::filesystem::path& csv, nlohmann::json meta, LogOptions options)
    : csv_(csv),
      meta_(std::move(meta)),
      options_(options),
      ring_(std::max<std::size_t>(options.ring, 16)) {
  if (options_.flush_interval.count() <= 0 || options_.flush_interval.count() > 100) {
    throw std::invalid_argument("log flush interval must be 1…100 ms");
  }
  fd_ = ::open(csv_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw IoError("cannot create log " + csv_.string() + ": " + std::strerror(errno));
  }
  std::string header;
  for (const BenchColumn& c : kColumns) {
    header += c.name;
    header += ',';
  }
  header.back() = '\n';
  // A log that cannot even start leaves nothing behind: no CSV (if a regular file), no sidecar.
  auto give_up = [this] {
    struct stat st {};
    const bool regular = ::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode);
    ::close(fd_);
    fd_ = -1;
    if (regular) ::unlink(csv_.c_str());
  };
  if (!write_rows(header)) {
    give_up();
    throw IoError(error());
  }
  nlohmann::json cols = nlohmann::json::array();
  for (const BenchColumn& c : kColumns) {
    cols.push_back({{"name", c.name}, {"unit", c.unit}, {"doc", c.doc}});
  }
  meta_["columns"] = cols;
  meta_["protocol_version"] = proto::kProtocolVersion;
  meta_["app_version"] = VSA_APP_VERSION;
  meta_["start_time_utc"] = utc_now();
  meta_["csv"] = csv_.filename().string();
  meta_["complete"] = false;
  try {
    write_sidecar(meta_);
  } catch (...) {
    give_up();
    throw;
  }
  writer_ = std::thread([this] { run(); });
}

CsvLogger::~CsvLogger() {
  try {
    close();
  } catch (...) {
  }
}

std::filesystem::path CsvLogger::sidecar_path() const {
  std::filesystem::path p = csv_;
  p += ".json";
  return p;
}

bool CsvLogger::push(const BenchSample& s) {
  if (ring_.push(s)) return true;
  rows_dropped_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

std::string CsvLogger::error() const {
  std::lock_guard lock(error_mutex_);
  return error_;
}

void CsvLogger::fail(const std::string& what, int err) {
  {
    std::lock_guard lock(error_mutex_);
    if (error_.empty()) error_ = what + ": " + std::strerror(err);
  }
  failed_ = true;
}

bool CsvLogger::write_rows(const std::string& text) {
  if (failed_.load()) return false;
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t r = ::write(fd_, text.data() + off, text.size() - off);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) {
      const int err = r < 0 ? errno : ENOSPC;
      // Cut what did get out back to the last whole row: no torn row is left behind.
      if (off > 0 && ::ftruncate(fd_, static_cast<off_t>(good_bytes_)) != 0) {
        fail("cannot write " + csv_.string() +
                 " (and cannot cut its torn last row: " + std::strerror(errno) + ")",
             err);
      } else {
        fail("cannot write " + csv_.string(), err);
      }
      return false;
    }
    off += static_cast<std::size_t>(r);
  }
  good_bytes_ += text.size();
  return true;
}

void CsvLogger::run() {
  using Clock = std::chrono::steady_clock;
  std::string buf;
  buf.reserve(1 << 20);
  auto last_flush = Clock::now();
  std::uint64_t pending_rows = 0;
  BenchSample s;
  for (;;) {
    const bool stopping = stop_.load();
    if (failed_.load()) {
      // The log has stopped at its last whole row; what still comes is counted, not written.
      while (ring_.pop(s)) rows_failed_.fetch_add(1);
      if (stopping && ring_.read_available() == 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    while (ring_.pop(s)) {
      buf += format_row(s);
      ++pending_rows;
      if (buf.size() > (1u << 19)) break;
    }
    const auto now = Clock::now();
    if (!buf.empty() &&
        (stopping || buf.size() > (1u << 19) || now - last_flush >= options_.flush_interval)) {
      // Whole rows only, one write() call (loops only on a short write); a row counts once the
      // kernel has all of it.
      if (write_rows(buf)) {
        rows_written_.fetch_add(pending_rows);
      } else {
        rows_failed_.fetch_add(pending_rows);
      }
      pending_rows = 0;
      buf.clear();
      last_flush = now;
    } else if (buf.empty()) {
      last_flush = now;
    }
    if (stopping && ring_.read_available() == 0 && buf.empty()) break;
    if (ring_.read_available() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void CsvLogger::write_sidecar(const nlohmann::json& j) const {
  // A temporary, checked, fsynced and renamed: the sidecar is always either the old or the new
  // one, and a failed write leaves no temporary behind. Throws vsa::IoError (a runtime_error).
  write_file_atomically(sidecar_path(), j.dump(2) + '\n');
}

void CsvLogger::close(const nlohmann::json& final_info) {
  if (closed_) return;
  closed_ = true;
  stop_ = true;
  if (writer_.joinable()) writer_.join();
  if (fd_ >= 0) {
    // A full disk or an I/O error may only show here (delayed allocation, NFS). A FIFO or a
    // terminal cannot be synced, which is no error.
    if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS && errno != ENOTSUP) {
      fail("cannot write " + csv_.string(), errno);
    }
    if (::close(fd_) != 0 && errno != EINTR) fail("cannot write " + csv_.string(), errno);
    fd_ = -1;
  }
  nlohmann::json j = meta_;
  if (final_info.is_object()) {
    for (auto it = final_info.begin(); it != final_info.end(); ++it) j[it.key()] = it.value();
  }
  j["rows"] = rows_written_.load();
  j["rows_dropped"] = rows_dropped_.load();
  j["rows_failed"] = rows_failed_.load();
  j["end_time_utc"] = utc_now();
  j["complete"] = !failed_.load();  // false: the CSV stops at its last whole row before the error
  if (failed_.load()) j["log_error"] = error();
  try {
    write_sidecar(j);
  } catch (const std::exception& e) {
    {
      std::lock_guard lock(error_mutex_);
      if (error_.empty()) error_ = e.what();
    }
    failed_ = true;
    throw;
  }
}

BenchLog read_bench_csv(const std::filesystem::path& csv) {
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + csv.string());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  BenchLog log;
  std::size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // an unfinished last line is not a row
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    std::vector<std::string> fields;
    std::size_t a = 0;
    for (;;) {
      const std::size_t c = line.find(',', a);
      fields.push_back(line.substr(a, c == std::string::npos ? std::string::npos : c - a));
      if (c == std::string::npos) break;
      a = c + 1;
    }
    if (line_no == 1) {
      log.columns = fields;
      continue;
    }
    if (fields.size() != log.columns.size()) {
      throw std::runtime_error(csv.string() + ":" + std::to_string(line_no) + ": " +
                               std::to_string(fields.size()) + " fields, expected " +
                               std::to_string(log.columns.size()));
    }
    std::vector<double> row(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const char* b = fields[i].data();
      const char* e = b + fields[i].size();
      const auto r = std::from_chars(b, e, row[i]);
      if (r.ec != std::errc() || r.ptr != e) {
        throw std::runtime_error(csv.string() + ":" + std::to_string(line_no) + ": bad number '" +
                                 fields[i] + "'");
      }
    }
    log.rows.push_back(std::move(row));
  }
  if (log.columns.empty()) throw std::runtime_error(csv.string() + ": no header");
  return log;
}

std::size_t column_index(const BenchLog& log, std::string_view name) {
  const auto it = std::find(log.columns.begin(), log.columns.end(), name);
  if (it == log.columns.end()) {
    throw std::runtime_error("bench log has no column '" + std::string(name) + "'");
  }
  return static_cast<std::size_t>(it - log.columns.begin());
}

std::vector<BenchSample> samples_from_log(const BenchLog& log) {
  // Matched by name; a column the log lacks stays zero.
  std::vector<std::pair<const BenchColumn*, std::size_t>> present;
  for (const BenchColumn& c : kColumns) {
    const auto it = std::find(log.columns.begin(), log.columns.end(), c.name);
    if (it != log.columns.end()) {
      present.emplace_back(&c, static_cast<std::size_t>(it - log.columns.begin()));
    }
  }
  std::vector<BenchSample> out;
  out.reserve(log.rows.size());
  for (const auto& row : log.rows) {
    BenchSample s;
    for (const auto& [c, i] : present) c->set(s, row[i]);
    out.push_back(s);
  }
  return out;
}

void export_mat(const BenchLog& log, const std::filesystem::path& mat) {
#ifdef VSA_HAVE_MATIO
  // matio writes by name and seeks, so the .mat is built in a scratch file first and then copied
  // through an OutputFile: every write checked, and the destination appears complete or not at all.
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() /
      ("vsa-mat-" + std::to_string(::getpid()) + "-" + mat.filename().string());
  struct Scratch {
    const std::filesystem::path& p;
    ~Scratch() { ::unlink(p.c_str()); }
  } cleanup{scratch};
  auto fail = [&](const std::string& what, int err) {
    throw IoError("cannot write " + mat.string() + ": " + what +
                  (err != 0 ? std::string(": ") + std::strerror(err) : std::string()));
  };
  errno = 0;
  mat_t* f = Mat_CreateVer(scratch.c_str(), "VSA Workbench bench log", MAT_FT_MAT5);
  if (f == nullptr) fail("cannot create the scratch file " + scratch.string(), errno);
  const std::size_t n = log.rows.size();
  std::vector<double> col(n);
  for (std::size_t c = 0; c < log.columns.size(); ++c) {
    for (std::size_t i = 0; i < n; ++i) col[i] = log.rows[i][c];
    std::size_t dims[2] = {n, 1};
    matvar_t* v = Mat_VarCreate(log.columns[c].c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                col.data(), MAT_F_DONT_COPY_DATA);
    errno = 0;
    if (v == nullptr || Mat_VarWrite(f, v, MAT_COMPRESSION_NONE) != 0) {
      const int err = errno;
      if (v != nullptr) Mat_VarFree(v);
      Mat_Close(f);
      fail("cannot write variable " + log.columns[c], err);
    }
    Mat_VarFree(v);
  }
  errno = 0;
  if (Mat_Close(f) != 0) fail("cannot close the scratch file", errno);
  // matio does not report every failed write (a full disk, a file size limit): read each
  // variable back in full before the file is trusted.
  mat_t* back = Mat_Open(scratch.c_str(), MAT_ACC_RDONLY);
  if (back == nullptr) fail("the scratch file " + scratch.string() + " is unreadable", EIO);
  for (const std::string& name : log.columns) {
    matvar_t* v = Mat_VarRead(back, name.c_str());
    const bool whole = v != nullptr && v->rank == 2 && v->dims[0] == n && v->dims[1] == 1 &&
                       (n == 0 || v->data != nullptr);
    if (v != nullptr) Mat_VarFree(v);
    if (!whole) {
      Mat_Close(back);
      // The scratch file is short: the reason is the one a write of it would give.
      const int fd = ::open(scratch.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
      int err = EIO;
      if (fd >= 0) {
        const std::vector<char> probe(1 << 16, 0);
        if (::write(fd, probe.data(), probe.size()) < 0) err = errno;
        ::close(fd);
      }
      fail("cannot write variable " + name, err);
    }
  }
  Mat_Close(back);
  std::ifstream in(scratch, std::ios::binary);
  if (!in) fail("cannot read back the scratch file " + scratch.string(), errno);
  OutputFile out(mat);
  std::vector<char> chunk(1 << 20);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    out.write(std::string_view(chunk.data(), static_cast<std::size_t>(in.gcount())));
  }
  if (in.bad()) fail("cannot read back the scratch file " + scratch.string(), errno);
  out.commit();
#else
  (void)log;
  throw std::runtime_error("built without libmatio: cannot write " + mat.string());
#endif
}

}  // namespace vsa::hw
