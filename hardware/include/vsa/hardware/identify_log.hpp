#pragma once
// A bench log as a record to identify (issue 15): time from the rig's clock, θ and θ_pm from its
// encoders, and T_pm = T_meas, the torque the rig reports applying (held over each cycle). The
// logged θ̇ are the rig's filtered estimates, which lag: they are left out of the record.
#include <filesystem>
#include <string>

#include "vsa/core/identify.hpp"
#include "vsa/hardware/log.hpp"

namespace vsa::hw {

// One row per telemetry frame (the loop's repeat of its last frame at a disarm or stop is left
// out). Throws vsa::IdentifyError naming a missing column or the row of a bad value.
IdentRecord record_from_bench_log(const BenchLog& log, const std::string& origin);

// True when the header line of `csv` is a bench log's (it has T_meas and rig_time).
bool is_bench_log(const std::filesystem::path& csv);

// A bench log or a `vsa-sim run` CSV, told apart by the header. Throws vsa::IdentifyError.
IdentRecord read_identification_record(const std::filesystem::path& csv,
                                       const std::string& variant = {});

}  // namespace vsa::hw
