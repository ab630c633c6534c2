#include "vsa/core/stiffness.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace vsa {

double MechanismGeometry::slope() const {
  const double beam = 12.0 * E * inertia_moment() / (l * l * l);  // N/m, cantilever tip stiffness
  return beam * (e - r_t * e / r) * h / (theta0 * theta0);
}

namespace {

// Why `table` cannot be used, or nullptr.
const char* table_problem_of(const StiffnessTable& table) {
  if (table.x.size() < 2 || table.x.size() != table.K.size()) {
    return "stiffness table needs at least two points of (x, K)";
  }
  for (std::size_t i = 1; i < table.x.size(); ++i) {
    if (!(table.x[i] > table.x[i - 1])) {
      return "stiffness table x values must be strictly increasing";
    }
  }
  return nullptr;
}

}  // namespace

StiffnessProfile StiffnessProfile::from_settings(StiffnessSettings k) {
  StiffnessProfile p;
  p.mode_ = k.mode;
  p.drive_ = k.drive;
  p.K0_ = k.K0;
  p.amplitude_ = k.amplitude;
  p.frequency_hz_ = k.frequency_hz;
  p.phase_rad_ = k.phase_rad;
  p.omega_ = 2.0 * std::numbers::pi * k.frequency_hz;
  p.geometry_ = k.geometry;
  p.slope_ = k.geometry.slope();
  p.table_ = std::move(k.table);
  p.table_.area.clear();
  if (table_problem_of(p.table_) == nullptr) {
    const StiffnessTable& t = p.table_;
    p.table_.area.assign(t.x.size(), 0.0);
    for (std::size_t i = 1; i < t.x.size(); ++i) {
      p.table_.area[i] = t.area[i - 1] + 0.5 * (t.K[i] + t.K[i - 1]) * (t.x[i] - t.x[i - 1]);
    }
  }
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

bool StiffnessProfile::angle_dependent() const {
  return mode_ == StiffnessMode::kMechanism ||
         (mode_ == StiffnessMode::kTable && !table_.over_time);
}

bool StiffnessProfile::time_dependent() const {
  return mode_ == StiffnessMode::kSine || (mode_ == StiffnessMode::kTable && table_.over_time);
}

// Eq. 2 as a triangle over one cam stroke [0, θ0], rising to its peak at θ0/2 (the paper's π/2 for
// θ0 = π), extended evenly to negative angles and periodically beyond θ0 (the cam keeps turning).
double StiffnessProfile::mechanism_k(double angle) const {
  const double theta0 = geometry_.theta0;
  double phi = std::fmod(std::abs(angle), theta0);
  if (phi >= 0.5 * theta0) phi = theta0 - phi;
  return slope_ * phi;
}

double StiffnessProfile::mechanism_integral(double angle) const {
  const double theta0 = geometry_.theta0;
  const double a = std::abs(angle);
  const double periods = std::floor(a / theta0);
  const double phi = a - periods * theta0;
  const double half = 0.5 * theta0;
  const double per_period = slope_ * half * half;  // area of one triangle
  double part;
  if (phi < half) {
    part = 0.5 * slope_ * phi * phi;
  } else {
    const double rest = theta0 - phi;
    part = per_period - 0.5 * slope_ * rest * rest;
  }
  const double value = periods * per_period + part;
  return angle < 0.0 ? -value : value;
}

// A NaN x (a diverged state) compares false with every point: upper_bound would return end().
// It is answered by NaN, before any lookup, so that the divergence is reported where it began.
double StiffnessProfile::table_k(double x) const {
  const auto& xs = table_.x;
  if (std::isnan(x)) return x;
  if (x <= xs.front()) return table_.K.front();
  if (x >= xs.back()) return table_.K.back();
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - xs.begin());
  const double w = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return table_.K[i - 1] + w * (table_.K[i] - table_.K[i - 1]);
}

double StiffnessProfile::table_integral(double x) const {
  const auto& xs = table_.x;
  if (std::isnan(x)) return x;
  if (x <= xs.front()) return table_.K.front() * (x - xs.front());
  if (x >= xs.back()) return table_.area.back() + table_.K.back() * (x - xs.back());
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - xs.begin());
  return table_.area[i - 1] + 0.5 * (table_.K[i - 1] + table_k(x)) * (x - xs[i - 1]);
}

double StiffnessProfile::stiffness_slow(double t, double theta, double theta1) const {
  const double q = drive_ == StiffnessDrive::kLoadAngle ? theta : theta1;
  switch (mode_) {
    case StiffnessMode::kConstant:
      return K0_;
    case StiffnessMode::kSine:
      return K0_ + amplitude_ * std::sin(omega_ * t + phase_rad_);
    case StiffnessMode::kMechanism:
      return mechanism_k(q);
    case StiffnessMode::kTable:
      return table_k(table_.over_time ? t : q);
  }
  return K0_;
}

double StiffnessProfile::elastic_torque_slow(double t, double theta, double theta1) const {
  // For a K that does not depend on θ itself, the integral over θ is K·θ.
  if (angle_dependent() && drive_ == StiffnessDrive::kLoadAngle) {
    if (mode_ == StiffnessMode::kMechanism) return mechanism_integral(theta);
    return table_integral(theta) - table_integral(0.0);
  }
  return stiffness(t, theta, theta1) * theta;
}

}  // namespace vsa
