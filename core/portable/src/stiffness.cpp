#include "vsa/control/stiffness.hpp"

#include <algorithm>
#include <cmath>

namespace vsa::control {

double MechanismGeometry::slope() const {
  const double beam = 12.0 * E * inertia_moment() / (l * l * l);  // N/m, cantilever tip stiffness
  return beam * (e - r_t * e / r) * h / (theta0 * theta0);        // Eq. 2
}

const char* table_problem(const double* x, std::size_t n_x, std::size_t n_K) {
  if (n_x < 2 || n_x != n_K) return "stiffness table needs at least two points of (x, K)";
  for (std::size_t i = 1; i < n_x; ++i) {
    if (!(x[i] > x[i - 1])) return "stiffness table x values must be strictly increasing";
  }
  return nullptr;
}

void table_areas(const double* x, const double* K, std::size_t n, double* area) {
  area[0] = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    area[i] = area[i - 1] + 0.5 * (K[i] + K[i - 1]) * (x[i] - x[i - 1]);
  }
}

StiffnessProfile StiffnessProfile::from_params(const StiffnessParams& k) {
  StiffnessProfile p;
  p.mode_ = k.mode;
  p.drive_ = k.drive;
  p.K0_ = k.K0;
  p.amplitude_ = k.amplitude;
  p.phase_rad_ = k.phase_rad;
  p.omega_ = 2.0 * 3.14159265358979323846 * k.frequency_hz;
  p.theta0_ = k.geometry.theta0;
  p.slope_ = k.geometry.slope();
  p.table_ = k.table;
  return p;
}

StiffnessProfile StiffnessProfile::constant(double K0) {
  StiffnessParams k;
  k.K0 = K0;
  return from_params(k);
}

StiffnessProfile StiffnessProfile::sine(double K0, double amplitude, double frequency_hz,
                                        double phase_rad) {
  StiffnessParams k;
  k.mode = StiffnessMode::kSine;
  k.K0 = K0;
  k.amplitude = amplitude;
  k.frequency_hz = frequency_hz;
  k.phase_rad = phase_rad;
  return from_params(k);
}

StiffnessProfile StiffnessProfile::mechanism(const MechanismGeometry& geometry,
                                             StiffnessDrive drive) {
  StiffnessParams k;
  k.mode = StiffnessMode::kMechanism;
  k.drive = drive;
  k.geometry = geometry;
  return from_params(k);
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
  const double theta0 = theta0_;
  double phi = std::fmod(std::abs(angle), theta0);
  if (phi >= 0.5 * theta0) phi = theta0 - phi;
  return slope_ * phi;
}

double StiffnessProfile::mechanism_integral(double angle) const {
  const double theta0 = theta0_;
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

// A NaN x (a diverged state) compares false with every point: upper_bound would return the end.
// It is answered by NaN, before any lookup, so that the divergence is reported where it began.
double StiffnessProfile::table_k(double x) const {
  const double* xs = table_.x;
  const std::size_t n = table_.size;
  if (std::isnan(x)) return x;
  if (x <= xs[0]) return table_.K[0];
  if (x >= xs[n - 1]) return table_.K[n - 1];
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(xs, xs + n, x) - xs);
  const double w = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return table_.K[i - 1] + w * (table_.K[i] - table_.K[i - 1]);
}

double StiffnessProfile::table_integral(double x) const {
  const double* xs = table_.x;
  const std::size_t n = table_.size;
  if (std::isnan(x)) return x;
  if (x <= xs[0]) return table_.K[0] * (x - xs[0]);
  if (x >= xs[n - 1]) return table_.area[n - 1] + table_.K[n - 1] * (x - xs[n - 1]);
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(xs, xs + n, x) - xs);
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

// Eq. 1, last row: T_vs = ∫₀^θ K dθ'.
double StiffnessProfile::elastic_torque_slow(double t, double theta, double theta1) const {
  // For a K that does not depend on θ itself, the integral over θ is K·θ.
  if (angle_dependent() && drive_ == StiffnessDrive::kLoadAngle) {
    if (mode_ == StiffnessMode::kMechanism) return mechanism_integral(theta);
    return table_integral(theta) - table_integral(0.0);
  }
  return stiffness(t, theta, theta1) * theta;
}

}  // namespace vsa::control
