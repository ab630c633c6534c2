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

#include "vsa/core/output_file.hpp"

#ifdef VSA_HAVE_MATIO
#include <matio.h>
#endif

#ifndef VSA_APP_VERSION
#define VSA_APP_VERSION "unknown"
#endif

namespace vsa::hw {

const std::vector<std::pair<std::string, std::string>>& bench_columns() {
  static const std::vector<std::pair<std::string, std::string>> cols = {
      {"host_time", "s"},   {"rig_time", "s"},  {"t", "s"},          {"seq", "1"},
      {"theta", "rad"},     {"omega", "rad/s"}, {"theta_pm", "rad"}, {"omega_pm", "rad/s"},
      {"theta_d", "rad"},   {"e1", "rad"},      {"s1", "rad/s"},     {"T_cmd", "N*m"},
      {"T_meas", "N*m"},    {"T_d_hat", "N*m"}, {"K", "N*m/rad"},    {"armed", "1"},
      {"saturated", "1"},   {"status", "bits"}, {"faults", "bits"},  {"period_us", "us"},
      {"latency_us", "us"}, {"rtt_us", "us"}};
  return cols;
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
  const double vals1[] = {s.host_time, s.rig_time, s.t};
  for (double v : vals1) {
    put(r, v);
    r += ',';
  }
  put(r, static_cast<std::uint64_t>(s.seq));
  r += ',';
  const double vals2[] = {s.theta, s.omega, s.theta_pm, s.omega_pm, s.theta_d, s.e1,
                          s.s1,    s.T_cmd, s.T_meas,   s.T_d_hat,  s.K};
  for (double v : vals2) {
    put(r, v);
    r += ',';
  }
  const std::uint64_t ints[] = {s.armed ? 1u : 0u, s.saturated ? 1u : 0u, s.status, s.faults};
  for (std::uint64_t v : ints) {
    put(r, v);
    r += ',';
  }
  put(r, s.period_us);
  r += ',';
  put(r, s.latency_us);
  r += ',';
  put(r, s.rtt_us);
  r += '\n';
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
  for (const auto& [name, unit] : bench_columns()) {
    if (!header.empty()) header += ',';
    header += name;
  }
  header += '\n';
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
  for (const auto& [name, unit] : bench_columns()) cols.push_back({{"name", name}, {"unit", unit}});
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

std::vector<BenchSample> samples_from_log(const BenchLog& log) {
  auto index = [&](const char* name) -> long {
    const auto it = std::find(log.columns.begin(), log.columns.end(), name);
    return it == log.columns.end() ? -1 : static_cast<long>(it - log.columns.begin());
  };
  struct Field {
    long col;
    double BenchSample::*member;
  };
  const Field doubles[] = {{index("host_time"), &BenchSample::host_time},
                           {index("rig_time"), &BenchSample::rig_time},
                           {index("t"), &BenchSample::t},
                           {index("theta"), &BenchSample::theta},
                           {index("omega"), &BenchSample::omega},
                           {index("theta_pm"), &BenchSample::theta_pm},
                           {index("omega_pm"), &BenchSample::omega_pm},
                           {index("theta_d"), &BenchSample::theta_d},
                           {index("e1"), &BenchSample::e1},
                           {index("s1"), &BenchSample::s1},
                           {index("T_cmd"), &BenchSample::T_cmd},
                           {index("T_meas"), &BenchSample::T_meas},
                           {index("T_d_hat"), &BenchSample::T_d_hat},
                           {index("K"), &BenchSample::K},
                           {index("period_us"), &BenchSample::period_us},
                           {index("latency_us"), &BenchSample::latency_us},
                           {index("rtt_us"), &BenchSample::rtt_us}};
  const long cseq = index("seq"), carmed = index("armed"), csat = index("saturated"),
             cstatus = index("status"), cfaults = index("faults");
  std::vector<BenchSample> out;
  out.reserve(log.rows.size());
  for (const auto& row : log.rows) {
    BenchSample s;
    for (const Field& f : doubles) {
      if (f.col >= 0) s.*f.member = row[static_cast<std::size_t>(f.col)];
    }
    auto get = [&](long c) { return c >= 0 ? row[static_cast<std::size_t>(c)] : 0.0; };
    s.seq = static_cast<std::uint16_t>(get(cseq));
    s.armed = get(carmed) != 0.0;
    s.saturated = get(csat) != 0.0;
    s.status = static_cast<std::uint8_t>(get(cstatus));
    s.faults = static_cast<std::uint8_t>(get(cfaults));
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
