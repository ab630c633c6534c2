#include "vsa/core/linearise.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "vsa/core/constants.hpp"

namespace vsa {

namespace {

Root make_root(std::complex<double> s) {
  Root r;
  r.s = s;
  const double w = std::abs(s);
  r.frequency_hz = w / kTwoPi;
  r.damping = w > 0.0 ? -s.real() / w : 1.0;
  return r;
}

void sort_roots(std::vector<Root>& roots) {
  std::sort(roots.begin(), roots.end(), [](const Root& a, const Root& b) {
    if (a.frequency_hz != b.frequency_hz) return a.frequency_hz < b.frequency_hz;
    return a.s.imag() < b.s.imag();
  });
}

// The natural frequencies of the complex pairs (Im s > 0, one per pair), ascending.
std::vector<double> pair_frequencies(const std::vector<Root>& roots) {
  std::vector<double> out;
  for (const Root& r : roots) {
    if (r.s.imag() > 1e-9 * std::max(1.0, std::abs(r.s))) out.push_back(r.frequency_hz);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

const char* friction_linearisation_name(FrictionLinearisation f) {
  switch (f) {
    case FrictionLinearisation::kOff:
      return "off";
    case FrictionLinearisation::kPresliding:
      return "presliding";
    case FrictionLinearisation::kSliding:
      return "sliding";
  }
  return "?";
}

LinearPlant linearise_plant(const Scenario& s, const OperatingPoint& point) {
  LinearPlant lp;
  lp.point = point;
  lp.params = s.plant;
  const PlantParams& p = s.plant;
  // ∂T_vs/∂θ = K(t0, θ0, θ1): T_vs = ∫₀^θ K dθ' (Eq. 1, last row), K frozen at the point.
  lp.K_Nm_per_rad = s.stiffness.stiffness(point.t0_s, point.theta0_rad, point.theta1_rad);
  // ∂(m·g·L1·sin θ)/∂θ = m·g·L1·cos θ0: gravity acts as a spring (negative beyond ±90°).
  lp.k_g_Nm_per_rad = s.gravity ? p.m * p.g * p.L1 * std::cos(point.theta0_rad) : 0.0;
  if (!s.friction.enabled) {
    lp.friction = FrictionLinearisation::kOff;
  } else if (point.omega0_rad_s == 0.0) {
    // Eq. 3 at θ̇0 = 0, z0 = 0: ż = θ̇ − δ0·|θ̇|·z/g(θ̇) has ∂ż/∂θ̇ = 1 and ∂ż/∂z = 0, so z = δθ
    // and T_f1 = δ0·z + δ1·ż + δ2·θ̇ = δ0·δθ + (δ1 + δ2)·δθ̇.
    lp.friction = FrictionLinearisation::kPresliding;
    lp.k_f_Nm_per_rad = s.friction.delta0;
    lp.c_f_Nms_per_rad = s.friction.delta1 + s.friction.delta2;
  } else {
    // Steady sliding at θ̇0: z = g(θ̇)·sgn θ̇/δ0, T_f1 = g(θ̇)·sgn θ̇ + δ2·θ̇, whose slope is
    // g'(θ̇0)·sgn θ̇0 + δ2 with g'(v) = −2·v/v_s²·(T_s − T_c)·exp(−(v/v_s)²). The bristle mode
    // (pole −δ0·|θ̇0|/g(θ̇0)) is left out: the quasi-static limit (docs/model.md).
    lp.friction = FrictionLinearisation::kSliding;
    const FrictionParams& f = s.friction;
    const double v = point.omega0_rad_s, x = v / f.v_s;
    const double dg = -2.0 * v / (f.v_s * f.v_s) * (f.T_s - f.T_c) * std::exp(-x * x);
    lp.c_f_Nms_per_rad = dg * (v > 0.0 ? 1.0 : -1.0) + f.delta2;
  }
  const double k_load = lp.K_Nm_per_rad + lp.k_g_Nm_per_rad + lp.k_f_Nm_per_rad;
  const double c_load = p.C + lp.c_f_Nms_per_rad;
  // Eq. 1, rows 1 and 2, with T_a = K_a(θ_pm − θ) + C_a(θ̇_pm − θ̇).
  Eigen::Matrix4d& A = lp.A;
  A(0, 1) = 1.0;
  A(1, 0) = -(p.K_a + k_load) / p.J;
  A(1, 1) = -(p.C_a + c_load) / p.J;
  A(1, 2) = p.K_a / p.J;
  A(1, 3) = p.C_a / p.J;
  A(2, 3) = 1.0;
  A(3, 0) = p.K_a / p.J_pm;
  A(3, 1) = p.C_a / p.J_pm;
  A(3, 2) = -p.K_a / p.J_pm;
  A(3, 3) = -(p.C_a + p.C_pm) / p.J_pm;
  lp.B(3) = 1.0 / p.J_pm;
  lp.C(LinearPlant::kThetaPm, 2) = 1.0;
  lp.C(LinearPlant::kTheta, 0) = 1.0;
  lp.C(LinearPlant::kOmega, 1) = 1.0;
  return lp;
}

std::vector<Root> plant_poles(const LinearPlant& p) {
  // Dynamic size on purpose, here and in discretise(): one EigenSolver / matrix exponential
  // instantiation for the whole file instead of one per fixed size (this file took minutes
  // to compile, in each of CI's three builds).
  Eigen::EigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(p.A), false);
  std::vector<Root> out;
  for (int i = 0; i < 4; ++i) out.push_back(make_root(es.eigenvalues()(i)));
  sort_roots(out);
  return out;
}

std::vector<Root> plant_zeros(const LinearPlant& p, LinearPlant::Output output) {
  // The Rosenbrock pencil of the states scaled x = D·x̃ with the velocities in units of
  // w = √(K_a/J_pm) (entries near 1 instead of up to 1e8) and s in units of w: the finite
  // generalised eigenvalues are the zeros divided by w.
  const double w = std::sqrt(std::abs(p.A(3, 2)));
  Eigen::Matrix<double, 5, 1> d;
  d << 1.0, w, 1.0, w, 1.0;
  Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
  M.topLeftCorner<4, 4>() = p.A;
  M.topRightCorner<4, 1>() = p.B;
  M.bottomLeftCorner<1, 4>() = p.C.row(output);
  M(4, 4) = p.D(output);
  const Eigen::Matrix<double, 5, 5> Ms = d.cwiseInverse().asDiagonal() * M * d.asDiagonal() / w;
  Eigen::MatrixXd Es = Eigen::MatrixXd::Zero(5, 5);
  Es.topLeftCorner(4, 4).setIdentity();
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(Eigen::MatrixXd(Ms), Es, false);
  std::vector<Root> out;
  const auto alphas = ges.alphas();
  const auto betas = ges.betas();
  for (Eigen::Index i = 0; i < alphas.size(); ++i) {
    const double b = betas(i);
    const std::complex<double> a = alphas(i);
    if (std::abs(b) <= 1e-10 * std::max(1.0, std::abs(a))) continue;  // infinite
    out.push_back(make_root(a / b * w));
  }
  sort_roots(out);
  return out;
}

ModalFrequencies modal_frequencies(const LinearPlant& p) {
  ModalFrequencies m;
  m.antiresonances_hz = pair_frequencies(plant_zeros(p, LinearPlant::kThetaPm));
  m.resonances_hz = pair_frequencies(plant_poles(p));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.antiresonance_hz = m.antiresonances_hz.empty() ? nan : m.antiresonances_hz.front();
  m.resonance_hz = nan;
  for (double f : m.resonances_hz) {
    if (!(f > m.antiresonance_hz)) continue;
    m.resonance_hz = f;
    break;
  }
  return m;
}

LinearController linearise_controller(const Scenario& s, const OperatingPoint& point,
                                      double sample_period_s) {
  if (!s.closed_loop()) throw std::invalid_argument("the scenario has no controller");
  if (!(sample_period_s > 0.0)) throw std::invalid_argument("sample period must be > 0");
  LinearController c;
  c.sample_period_s = sample_period_s;
  const ControllerGains& g = s.controller;
  const ControllerModel m = controller_model(s);
  Eigen::RowVector4d Dc = Eigen::RowVector4d::Zero();  // ∂T_pm/∂(θ, θ̇, θ_pm, θ̇_pm)
  if (g.type == ControllerType::kPd) {
    // T_pm = −Kp·e1 − Kd·ė1
    Dc << -g.Kp, -g.Kd, 0.0, 0.0;
    c.Ac.resize(0, 0);
    c.Bc.resize(0, 4);
    c.Cc.resize(1, 0);
    c.Dc = Dc;
    c.switching_note = "PD: no switching term";
    return c;
  }
  switch (g.switching) {
    case SwitchingFunction::kSign:
      c.switching_slope = 0.0;
      c.switching_note = "sgn(s1): dropped (slope 0 away from s1 = 0)";
      break;
    case SwitchingFunction::kSat:
    case SwitchingFunction::kTanh:
      c.switching_slope = g.eta1 / g.boundary_layer;
      c.switching_note = "boundary layer: slope eta1/phi";
      break;
  }
  const double kp1 = g.kp1, kp2 = g.kp2 + c.switching_slope;
  const double k_gc = m.mgL * std::cos(point.theta0_rad);  // ∂G2/∂θ, the nominal model's
  const double K_c = m.stiffness.stiffness(point.t0_s, point.theta0_rad, point.theta1_rad);
  const bool dob = g.type == ControllerType::kDobSmc;
  // Eq. 20–24, 29 with the reference held: δe1 = δθ, δs1 = δθ̇ + kp1·δθ, δė2 = −kp1·δθ,
  // δë2 = −kp1·δθ̇, δT̂d = δz1 − δθ̇/X (Eq. 11) and
  //   δT_pm = (J + J_pm)·δë2 + (C + C_pm)·δė2 + k_g·δθ + K·δθ + δT̂d − (kp2 + σ)·δs1.
  Dc(0) = -(m.C + m.C_pm) * kp1 + k_gc + K_c - kp2 * kp1;
  Dc(1) = -(m.J + m.J_pm) * kp1 - kp2 - (dob ? 1.0 / g.X : 0.0);
  c.Dc = Dc;
  if (!dob) {
    c.Ac.resize(0, 0);
    c.Bc.resize(0, 4);
    c.Cc.resize(1, 0);
    return c;
  }
  // Eq. 9 as DisturbanceObserver::advance: z1⁺ = (p1 + u) + (z1 − p1 − u)·e^{−L1·T} with
  // p1 = θ̇/X, u = T_a − C·θ̇ − G2 − T_vs and L1 = 1/(X·J) (Eq. 10).
  const double L1 = 1.0 / (g.X * m.J);
  const double d = std::exp(-L1 * sample_period_s);
  Eigen::RowVector4d target;  // ∂(p1 + u)/∂y
  target << -m.K_a - k_gc - K_c, 1.0 / g.X - m.C_a - m.C, m.K_a, m.C_a;
  c.Ac = Eigen::MatrixXd::Constant(1, 1, d);
  c.Bc = (1.0 - d) * target;
  c.Cc = Eigen::MatrixXd::Constant(1, 1, 1.0);
  c.switching_note += dob ? "; observer z1 exact over the period" : "";
  return c;
}

DiscretePlant discretise(const LinearPlant& p, double sample_period_s) {
  if (!(sample_period_s > 0.0)) throw std::invalid_argument("sample period must be > 0");
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(5, 5);
  M.topLeftCorner<4, 4>() = p.A * sample_period_s;
  M.topRightCorner<4, 1>() = p.B * sample_period_s;
  const Eigen::MatrixXd E = M.exp();  // [Ad Bd; 0 1]
  DiscretePlant d;
  d.Ad = E.topLeftCorner<4, 4>();
  d.Bd = E.topRightCorner<4, 1>();
  d.sample_period_s = sample_period_s;
  return d;
}

Eigen::MatrixXd SampledLoop::closed_loop_matrix() const {
  const auto nc = controller.Ac.rows();
  const Eigen::Index dly = delay_periods;
  const Eigen::Index n = 4 + nc + dly;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  // v = Cc·x_c + Dc·x (y = x: the four measured states)
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(1, n);
  v.leftCols(4) = controller.Dc;
  if (nc > 0) v.block(0, 4, 1, nc) = controller.Cc;
  M.topLeftCorner(4, 4) = discrete.Ad;
  if (dly == 0) {
    M.topRows(4) += discrete.Bd * v;
  } else {
    M.block(0, 4 + nc + dly - 1, 4, 1) = discrete.Bd;  // u = q_d
    M.row(4 + nc) = v;                                 // q_1⁺ = v
    for (Eigen::Index i = 1; i < dly; ++i) M(4 + nc + i, 4 + nc + i - 1) = 1.0;
  }
  if (nc > 0) {
    M.block(4, 0, nc, 4) = controller.Bc;
    M.block(4, 4, nc, nc) = controller.Ac;
  }
  return M;
}

double SampledLoop::spectral_radius() const {
  const Eigen::MatrixXd M = closed_loop_matrix();
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  double r = 0.0;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    r = std::max(r, std::abs(es.eigenvalues()(i)));
  }
  return r;
}

std::complex<double> SampledLoop::loop_gain(double f_hz) const {
  using cd = std::complex<double>;
  const double T = discrete.sample_period_s;
  const cd z = std::polar(1.0, kTwoPi * f_hz * T);
  // P(z) = (zI − Ad)⁻¹·Bd: the four measured states per unit T_pm.
  const Eigen::Matrix4cd Zp = z * Eigen::Matrix4cd::Identity() - discrete.Ad.cast<cd>();
  const Eigen::Vector4cd P = Zp.partialPivLu().solve(discrete.Bd.cast<cd>());
  // K(z) = Cc·(zI − Ac)⁻¹·Bc + Dc
  Eigen::RowVector4cd K = controller.Dc.cast<cd>();
  const auto nc = controller.Ac.rows();
  if (nc > 0) {
    const Eigen::MatrixXcd Zc = z * Eigen::MatrixXcd::Identity(nc, nc) - controller.Ac.cast<cd>();
    K += controller.Cc.cast<cd>() * Zc.partialPivLu().solve(controller.Bc.cast<cd>());
  }
  const cd delay = std::pow(z, -delay_periods);
  return -delay * (K * P)(0, 0);
}

SampledLoop sampled_loop(const Scenario& s, const OperatingPoint& point, double sample_period_s) {
  SampledLoop l;
  l.plant = linearise_plant(s, point);
  l.discrete = discretise(l.plant, sample_period_s);
  l.controller = linearise_controller(s, point, sample_period_s);
  l.delay_periods = s.loop.delay_periods;
  return l;
}

SampledLoop sampled_loop(const Scenario& s, const OperatingPoint& point) {
  const double T = s.loop.sample_period > 0.0 ? s.loop.sample_period : s.sim.dt;
  return sampled_loop(s, point, T);
}

OperatingPoint start_point(const Scenario& s) {
  OperatingPoint p;
  p.theta0_rad = s.closed_loop() ? s.reference.sample(0.0).theta_d : s.initial[kTheta];
  p.t0_s = 0.0;
  p.theta1_rad = s.initial[kTheta1];
  p.omega0_rad_s = 0.0;
  return p;
}

}  // namespace vsa
