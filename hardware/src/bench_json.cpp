#include "vsa/hardware/bench_json.hpp"

namespace vsa::hw {

nlohmann::json link_stats_json(const BenchStatus& st) {
  const LinkStats& l = st.link;
  auto pct = [](const Percentiles& p) {
    return nlohmann::json{{"p50_us", p.p50}, {"p99_us", p.p99}, {"max_us", p.max}, {"n", p.count}};
  };
  return {{"telemetry", l.telemetry},
          {"commands", l.commands},
          {"dropped", l.dropped},
          {"out_of_order", l.out_of_order},
          {"crc_errors", l.crc_errors},
          {"rejected", l.rejected},
          {"tx_dropped", l.tx_dropped},
          {"missed_cycles", l.missed_cycles},
          {"loop_rate_hz", l.loop_rate_hz},
          {"period", pct(l.period)},
          {"jitter", pct(l.jitter)},
          {"latency", pct(l.latency)},
          {"rtt", pct(l.rtt)},
          {"gain_updates", st.gain_updates},
          {"cycles", st.cycles},
          {"state", to_string(st.state)},
          {"reason", to_string(st.reason)},
          {"realtime", st.realtime}};
}

nlohmann::json rig_info_json(const proto::RigInfo& rig) {
  return {{"protocol_version", rig.version},
          {"telemetry_rate_hz", rig.telemetry_rate_hz},
          {"encoder_bits", rig.encoder_bits},
          {"watchdog_ms", rig.watchdog_ms}};
}

}  // namespace vsa::hw
