#include "vsa/core/lmi.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace vsa {

LmiRange lmi_feasible_range(double xi, double Omega) {
  if (!(xi >= 0.0) || !(Omega > 0.0) || !std::isfinite(xi) || !std::isfinite(Omega)) return {};
  if (xi == 0.0) return {true, 0.5 * Omega, std::numeric_limits<double>::infinity()};
  const double disc = 1.0 - xi * Omega;
  if (disc < 0.0) return {};
  const double root = std::sqrt(disc);
  return {true, (1.0 - root) / xi, (1.0 + root) / xi};
}

bool lmi_feasible(double X, double xi, double Omega) {
  const LmiRange r = lmi_feasible_range(xi, Omega);
  return r.feasible && X >= r.lo && X <= r.hi;
}

namespace {
std::string shortest(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}
}  // namespace

std::string lmi_bounds_text(const LmiRange& r) {
  if (!r.feasible) return "no X (xi*Omega > 1)";
  if (std::isinf(r.hi)) return "X >= " + shortest(r.lo);
  return shortest(r.lo) + " <= X <= " + shortest(r.hi);
}

double lmi_margin(const Eigen::MatrixXd& X, double xi, const Eigen::MatrixXd& Omega) {
  const Eigen::MatrixXd M = X + X.transpose() - xi * X.transpose() * X - Omega;
  const Eigen::MatrixXd sym = 0.5 * (M + M.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sym, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().minCoeff();
}

}  // namespace vsa
