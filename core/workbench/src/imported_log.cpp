#include "vsa/workbench/imported_log.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>

#include "vsa/core/csv_fields.hpp"

#ifdef VSA_HAVE_MATIO
#include <matio.h>
#endif

namespace vsa::workbench {

namespace {

std::optional<std::size_t> find(const std::vector<std::string>& header, std::string_view name) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header.begin());
}

// Which column of the file each Sample member is read from.
struct Layout {
  std::vector<std::pair<double Sample::*, std::size_t>> fields;  // t first
  std::vector<std::string> columns;                              // the members' names
  std::optional<std::size_t> variant, armed;
  bool bench = false;
};

Layout layout_of(const std::vector<std::string>& header, const std::string& file) {
  Layout l;
  // A bench log has the rig's torque columns instead of T_pm (as identify_job reads it).
  l.bench = !find(header, "T_pm") && (find(header, "T_meas") || find(header, "T_cmd"));
  for (const SampleColumn& c : kSampleColumns) {
    std::string_view from = c.name;
    // A bench log's t is the time since arming, 0 while disarmed: its clock is the rig's.
    if (l.bench && from == "t" && find(header, "rig_time")) from = "rig_time";
    if (l.bench && from == "T_pm") from = find(header, "T_meas") ? "T_meas" : "T_cmd";
    if (const auto i = find(header, from)) {
      l.fields.emplace_back(c.member, *i);
      l.columns.emplace_back(c.name);
    }
  }
  if (l.fields.empty() || l.fields.front().first != &Sample::t) {
    throw std::runtime_error(file + ": no time column (t) in its header");
  }
  if (l.fields.size() < 2) {
    throw std::runtime_error(
        file + ": no column of a run or a bench log besides the time (theta, T_pm, …)");
  }
  if (!l.bench) l.variant = find(header, "variant");
  if (l.bench) l.armed = find(header, "armed");
  return l;
}

[[noreturn]] void bad_row(const std::string& file, std::size_t line, const std::string& what) {
  throw std::runtime_error(file + ", line " + std::to_string(line) + ": " + what);
}

// A whole field as a number (nan and inf included); false when it is not one.
bool parse(const std::string& field, double& v) {
  const char* end = field.data() + field.size();
  const auto r = std::from_chars(field.data(), end, v);
  return r.ec == std::errc() && r.ptr == end;
}

// Reads `fields` into `s`; what is wrong with them, or empty.
std::string read_row(const std::vector<std::string>& header, const std::vector<std::string>& fields,
                     const Layout& l, Sample& s) {
  if (fields.size() != header.size()) {
    return std::to_string(fields.size()) + " fields, the header has " +
           std::to_string(header.size());
  }
  for (const auto& [member, i] : l.fields) {
    if (!parse(fields[i], s.*member)) return header[i] + " is not a number: \"" + fields[i] + "\"";
  }
  if (!std::isfinite(s.t)) return "the time is " + fields[l.fields.front().second];
  return std::string();
}

// The logs of one file, a row at a time, whatever the file's format.
class LogSink {
 public:
  LogSink(const std::filesystem::path& file, const Layout& layout) : file_(file), layout_(layout) {}
  // What is wrong with the row (the time going back), or empty.
  std::string add(const Sample& s, const std::string& variant, double armed) {
    const auto [at, fresh] = by_variant_.try_emplace(variant, logs_.size());
    if (fresh) {
      std::string label = file_.filename().string();
      if (!variant.empty()) label += ": " + variant;
      logs_.push_back(ImportedLog{std::move(label), TraceStore(), layout_.columns, std::nullopt,
                                  layout_.bench});
    }
    ImportedLog& log = logs_[at->second];
    if (!log.samples.empty() && s.t < log.samples.back().t) {
      return "the time goes back (" + std::to_string(s.t) + " s after " +
             std::to_string(log.samples.back().t) + " s)";
    }
    if (layout_.armed && !log.arm_t_s && armed != 0.0) log.arm_t_s = s.t;
    log.samples.append(s);
    return std::string();
  }
  std::vector<ImportedLog> take() {
    if (logs_.empty()) throw std::runtime_error(file_.string() + ": a header and no rows");
    return std::move(logs_);
  }

 private:
  const std::filesystem::path& file_;
  const Layout& layout_;
  std::vector<ImportedLog> logs_;
  std::map<std::string, std::size_t> by_variant_;
};

std::vector<ImportedLog> read_csv_logs(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + name + ": " + std::strerror(errno));
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(name + ": empty, no header");
  const std::vector<std::string> header = split_csv(line);
  const Layout l = layout_of(header, name);
  LogSink sink(file, l);
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> fields = split_csv(line);
    Sample s;
    const std::string wrong = read_row(header, fields, l, s);
    if (!wrong.empty()) {
      // A last line without its '\n' that does not read is a row cut while the log was written.
      if (in.eof()) break;
      bad_row(name, line_no, wrong);
    }
    double armed = 0.0;
    if (l.armed && !parse(fields[*l.armed], armed)) armed = 0.0;
    const std::string back = sink.add(s, l.variant ? fields[*l.variant] : std::string(), armed);
    if (!back.empty()) bad_row(name, line_no, back);
  }
  if (in.bad()) throw std::runtime_error("cannot read " + name + ": " + std::strerror(errno));
  return sink.take();
}

#ifdef VSA_HAVE_MATIO
// A MATLAB file of one double vector per column, all of one length (the bench's .mat export).
std::vector<ImportedLog> read_mat_logs(const std::filesystem::path& file) {
  const std::string name = file.string();
  mat_t* mat = Mat_Open(name.c_str(), MAT_ACC_RDONLY);
  if (mat == nullptr) throw std::runtime_error("cannot open " + name + " as a MATLAB file");
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;
  std::string wrong;
  while (matvar_t* v = Mat_VarReadNext(mat)) {
    const bool vector = v->class_type == MAT_C_DOUBLE && !v->isComplex && v->rank == 2 &&
                        (v->dims[0] == 1 || v->dims[1] == 1) && v->data != nullptr;
    const std::size_t n = vector ? v->dims[0] * v->dims[1] : 0;
    if (vector && (columns.empty() || n == columns.front().size())) {
      const auto* data = static_cast<const double*>(v->data);
      header.emplace_back(v->name != nullptr ? v->name : "");
      columns.emplace_back(data, data + n);
    } else if (wrong.empty()) {
      wrong = std::string("variable ") + (v->name != nullptr ? v->name : "?") +
              (vector ? " has another length than the first" : " is not a vector of doubles");
    }
    Mat_VarFree(v);
  }
  Mat_Close(mat);
  if (header.empty()) throw std::runtime_error(name + ": no vector of doubles in it");
  if (!wrong.empty()) throw std::runtime_error(name + ": " + wrong);
  const Layout l = layout_of(header, name);
  LogSink sink(file, l);
  for (std::size_t row = 0; row < columns.front().size(); ++row) {
    Sample s;
    for (const auto& [member, i] : l.fields) s.*member = columns[i][row];
    if (!std::isfinite(s.t)) bad_row(name, row + 1, "the time is " + std::to_string(s.t));
    const std::string back = sink.add(s, std::string(), l.armed ? columns[*l.armed][row] : 0.0);
    if (!back.empty()) bad_row(name, row + 1, back);
  }
  return sink.take();
}
#endif

}  // namespace

std::vector<ImportedLog> read_logs(const std::filesystem::path& file) {
  std::error_code ignored;
  if (std::filesystem::is_directory(file, ignored)) {
    throw std::runtime_error(file.string() + ": a folder, not a log");
  }
  if (file.extension() == ".mat") {
#ifdef VSA_HAVE_MATIO
    return read_mat_logs(file);
#else
    throw std::runtime_error(file.string() + ": .mat files need libmatio, which this build lacks");
#endif
  }
  return read_csv_logs(file);
}

double aligning_offset_s(const ImportedLog& log) {
  if (log.arm_t_s) return -*log.arm_t_s;
  return log.samples.empty() ? 0.0 : -log.samples.front().t;
}

}  // namespace vsa::workbench
