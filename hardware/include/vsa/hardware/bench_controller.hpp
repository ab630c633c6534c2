#pragma once
// The controller a BenchConnection hands to the bench loop: the portable core's switching
// controller (vsa::SwitchingController), which changes the law (PD / SMC / DOB-SMC) when the gains
// that arrive through the loop's gain mailbox name another type, so the GUI's law selector works
// live. Its set_gains() runs on the loop's thread and throws std::invalid_argument for bad gains
// or ControllerType::kNone (the loop reports it and keeps the old law).
#include "vsa/core/controller.hpp"

namespace vsa::hw {

using BenchController = SwitchingController;

}  // namespace vsa::hw
