#include "vsa/core/stiffness.hpp"

#include <stdexcept>
#include <utility>

namespace vsa {

namespace {

// Why `table` cannot be used, or nullptr.
const char* table_problem_of(const StiffnessTable& table) {
  return control::table_problem(table.x.data(), table.x.size(), table.K.size());
}

}  // namespace

StiffnessProfile::StiffnessProfile(const StiffnessProfile& other)
    : mode_(other.mode_),
      drive_(other.drive_),
      K0_(other.K0_),
      amplitude_(other.amplitude_),
      frequency_hz_(other.frequency_hz_),
      phase_rad_(other.phase_rad_),
      geometry_(other.geometry_),
      table_(other.table_) {
  build_core();
}

StiffnessProfile::StiffnessProfile(StiffnessProfile&& other) noexcept
    : mode_(other.mode_),
      drive_(other.drive_),
      K0_(other.K0_),
      amplitude_(other.amplitude_),
      frequency_hz_(other.frequency_hz_),
      phase_rad_(other.phase_rad_),
      geometry_(other.geometry_),
      table_(std::move(other.table_)) {
  build_core();
}

StiffnessProfile& StiffnessProfile::operator=(const StiffnessProfile& other) {
  if (this != &other) *this = StiffnessProfile(other);
  return *this;
}

StiffnessProfile& StiffnessProfile::operator=(StiffnessProfile&& other) noexcept {
  mode_ = other.mode_;
  drive_ = other.drive_;
  K0_ = other.K0_;
  amplitude_ = other.amplitude_;
  frequency_hz_ = other.frequency_hz_;
  phase_rad_ = other.phase_rad_;
  geometry_ = other.geometry_;
  table_ = std::move(other.table_);
  build_core();
  return *this;
}

void StiffnessProfile::build_core() {
  control::StiffnessParams p;
  p.mode = mode_;
  p.drive = drive_;
  p.K0 = K0_;
  p.amplitude = amplitude_;
  p.frequency_hz = frequency_hz_;
  p.phase_rad = phase_rad_;
  p.geometry = geometry_;
  p.table.over_time = table_.over_time;
  if (table_problem_of(table_) == nullptr) {
    p.table.x = table_.x.data();
    p.table.K = table_.K.data();
    p.table.area = table_.area.data();
    p.table.size = table_.x.size();
  }
  core_ = control::StiffnessProfile::from_params(p);
}

StiffnessProfile StiffnessProfile::from_settings(StiffnessSettings k) {
  StiffnessProfile p;
  p.mode_ = k.mode;
  p.drive_ = k.drive;
  p.K0_ = k.K0;
  p.amplitude_ = k.amplitude;
  p.frequency_hz_ = k.frequency_hz;
  p.phase_rad_ = k.phase_rad;
  p.geometry_ = k.geometry;
  p.table_ = std::move(k.table);
  p.table_.area.clear();
  if (table_problem_of(p.table_) == nullptr) {
    StiffnessTable& t = p.table_;
    t.area.assign(t.x.size(), 0.0);
    control::table_areas(t.x.data(), t.K.data(), t.x.size(), t.area.data());
  }
  p.build_core();
  return p;
}

StiffnessSettings StiffnessProfile::settings() const {
  StiffnessSettings k;
  k.mode = mode_;
  k.drive = drive_;
  k.K0 = K0_;
  k.amplitude = amplitude_;
  k.frequency_hz = frequency_hz_;
  k.phase_rad = phase_rad_;
  k.geometry = geometry_;
  k.table = table_;
  k.table.area.clear();
  return k;
}

const char* StiffnessProfile::table_problem() const {
  return mode_ == StiffnessMode::kTable ? table_problem_of(table_) : nullptr;
}

StiffnessProfile StiffnessProfile::constant(double K0) {
  StiffnessSettings k;
  k.K0 = K0;
  return from_settings(std::move(k));
}

StiffnessProfile StiffnessProfile::sine(double K0, double amplitude, double frequency_hz,
                                        double phase_rad) {
  StiffnessSettings k;
  k.mode = StiffnessMode::kSine;
  k.K0 = K0;
  k.amplitude = amplitude;
  k.frequency_hz = frequency_hz;
  k.phase_rad = phase_rad;
  return from_settings(std::move(k));
}

StiffnessProfile StiffnessProfile::mechanism(const MechanismGeometry& geometry,
                                             StiffnessDrive drive) {
  StiffnessSettings k;
  k.mode = StiffnessMode::kMechanism;
  k.drive = drive;
  k.geometry = geometry;
  return from_settings(std::move(k));
}

StiffnessProfile StiffnessProfile::table(StiffnessTable table, StiffnessDrive drive) {
  if (const char* problem = table_problem_of(table)) throw std::invalid_argument(problem);
  StiffnessSettings k;
  k.mode = StiffnessMode::kTable;
  k.drive = drive;
  k.table = std::move(table);
  return from_settings(std::move(k));
}

}  // namespace vsa
