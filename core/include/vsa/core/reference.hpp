#pragma once
// Desired load trajectory θd(t) with analytic derivatives (needed by Eq. 22–24): the portable
// control core's (core/portable), which a rig runs too.
#include "vsa/control/reference.hpp"

namespace vsa {

using control::Reference;
using control::ReferenceSample;

}  // namespace vsa
