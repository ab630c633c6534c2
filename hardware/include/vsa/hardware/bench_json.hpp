#pragma once
// The bench loop's statistics and the rig's handshake as JSON, for the log sidecar and reports
// (one definition for vsa-sim rig and the GUI's bench mode).
#include <nlohmann/json.hpp>

#include "vsa/hardware/bench.hpp"

namespace vsa::hw {

// Counters, rates and p50/p99/max (µs) of the link, with the loop's state and last disarm reason.
nlohmann::json link_stats_json(const BenchStatus& st);
// Protocol version, telemetry rate, encoder resolution and watchdog from the handshake.
nlohmann::json rig_info_json(const proto::RigInfo& rig);

}  // namespace vsa::hw
