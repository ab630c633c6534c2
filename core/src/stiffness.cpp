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

StiffnessProfile StiffnessProfile::constant(double K0) {
  StiffnessProfile p;
  p.mode_ = StiffnessMode::kConstant;
  p.K0_ = K0;
  return p;
}

StiffnessProfile StiffnessProfile::sine(double K0, double amplitude, double frequency_hz,
                                        double phase_rad) {
  StiffnessProfile p;
  p.mode_ = StiffnessMode::kSine;
  p.K0_ = K0;
  p.amplitude_ = amplitude;
  p.frequency_hz_ = frequency_hz;
  p.phase_rad_ = phase_rad;
  p.omega_ = 2.0 * std::numbers::pi * frequency_hz;
  return p;
}

StiffnessProfile StiffnessProfile::mechanism(const MechanismGeometry& geometry,
                                             StiffnessDrive drive) {
  StiffnessProfile p;
  p.mode_ = StiffnessMode::kMechanism;
  p.drive_ = drive;
  p.geometry_ = geometry;
  p.slope_ = geometry.slope();
  return p;
}

StiffnessProfile StiffnessProfile::table(StiffnessTable table, StiffnessDrive drive) {
  if (table.x.size() < 2 || table.x.size() != table.K.size()) {
    throw std::invalid_argument("stiffness table needs at least two points of (x, K)");
  }
  table.area.assign(table.x.size(), 0.0);
  for (std::size_t i = 1; i < table.x.size(); ++i) {
    if (!(table.x[i] > table.x[i - 1])) {
      throw std::invalid_argument("stiffness table x values must be strictly increasing");
    }
    table.area[i] =
        table.area[i - 1] + 0.5 * (table.K[i] + table.K[i - 1]) * (table.x[i] - table.x[i - 1]);
  }
  StiffnessProfile p;
  p.mode_ = StiffnessMode::kTable;
  p.drive_ = drive;
  p.table_ = std::move(table);
  return p;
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
