#pragma once
#include <array>
#include <cstddef>

namespace vsa {

// Continuous state of the plant. Indices of State::x (all SI: rad, rad/s, rad for z).
enum StateIndex : std::size_t {
  kTheta = 0,  // θ, load angle
  kOmega,      // θ̇
  kThetaPm,    // θ_pm, position-motor angle
  kOmegaPm,    // θ̇_pm
  kZ,          // z11, LuGre bristle state (rad)
  kThetaSm,    // θ_sm, stiffness-motor angle
  kOmegaSm,    // θ̇_sm
  kTheta1,     // θ_1, ball-screw angle
  kOmega1,     // θ̇_1
  kStateSize
};

using StateVector = std::array<double, kStateSize>;

// The load and position-motor chain with the LuGre state: all that moves when the stiffness-motor
// chain is off.
inline constexpr std::size_t kLoadChainSize = kZ + 1;

}  // namespace vsa
