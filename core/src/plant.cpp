#include "vsa/core/plant.hpp"

#include <stdexcept>

namespace vsa {

PlantModel PlantModel::make(const PlantParams& plant, const FrictionParams& friction, bool gravity,
                            const StiffnessProfile& stiffness, const StiffnessChainParams& chain) {
  if (stiffness.needs_chain() && !chain.enabled) {
    throw std::invalid_argument(
        "stiffness driven by the chain angle needs stiffness_chain.enabled = true");
  }
  PlantModel m;
  m.plant = plant;
  m.friction = friction;
  m.gravity = gravity;
  m.stiffness = stiffness;
  m.chain = chain;
  m.inv_J = 1.0 / plant.J;
  m.inv_J_pm = 1.0 / plant.J_pm;
  m.inv_J_sm = 1.0 / plant.J_sm;
  m.inv_J_1 = 1.0 / plant.J_1;
  m.mgL = plant.m * plant.g * plant.L1;
  m.lugre = LuGre::make(friction);
  return m;
}

PlantTorques plant_torques(double t, const StateVector& x, const PlantInput& u,
                           const PlantModel& m) {
  PlantTorques out;
  (void)plant_derivative<true>(t, x, u, m, &out);
  return out;
}

double mechanical_energy(const StateVector& x, const PlantModel& m) {
  const PlantParams& p = m.plant;
  const double d = x[kThetaPm] - x[kTheta];
  double e = 0.5 * p.J * x[kOmega] * x[kOmega] + 0.5 * p.J_pm * x[kOmegaPm] * x[kOmegaPm] +
             0.5 * p.K_a * d * d;
  // Elastic energy of T_vs for a K that does not change with time: ∫₀^θ T_vs dθ'.
  if (m.stiffness.mode() == StiffnessMode::kConstant) {
    e += 0.5 * m.stiffness.K0() * x[kTheta] * x[kTheta];
  } else {
    throw std::logic_error("mechanical_energy is defined for constant stiffness only");
  }
  if (m.gravity) e += m.mgL * (1.0 - std::cos(x[kTheta]));
  if (m.chain.enabled) {
    const double d1 = x[kThetaSm] - x[kTheta1];
    e += 0.5 * p.J_sm * x[kOmegaSm] * x[kOmegaSm] + 0.5 * p.J_1 * x[kOmega1] * x[kOmega1] +
         0.5 * p.K_a1 * d1 * d1;
  }
  return e;
}

}  // namespace vsa
