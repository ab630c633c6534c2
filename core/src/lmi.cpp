#include "vsa/core/lmi.hpp"

#include <charconv>
#include <cmath>

namespace vsa {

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
