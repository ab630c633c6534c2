#pragma once
// The control core's parameters on the wire (protocol version 2): gains, reference and
// stiffness profile to and from their fixed-point messages. The host encodes with these and the
// rig decodes with them, so both sides round the same way. Freestanding like the core.
#include <cstdint>

#include "vsa/control/gains.hpp"
#include "vsa/control/reference.hpp"
#include "vsa/control/stiffness.hpp"
#include "vsa/hardware/protocol.hpp"

namespace vsa::rig {

proto::Gains gains_to_wire(const ControllerGains& g, std::uint16_t seq);
// A wire type that decoded (1…3) always maps to a law; values as sent (the rig validates them).
ControllerGains gains_from_wire(const proto::Gains& w);

// False for a reference the wire cannot carry (kNone).
bool reference_to_wire(const control::Reference& r, std::uint16_t seq, proto::Reference& out);
control::Reference reference_from_wire(const proto::Reference& w);

// False for a profile the wire cannot carry (only constant and sine K travel).
bool stiffness_to_wire(const control::StiffnessParams& p, std::uint16_t seq, proto::Stiffness& out);
control::StiffnessProfile stiffness_from_wire(const proto::Stiffness& w);

}  // namespace vsa::rig
