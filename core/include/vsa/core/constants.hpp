#pragma once
// Mathematical constants the core shares (one definition: the files used to declare their own).
#include <numbers>

namespace vsa {

inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace vsa
