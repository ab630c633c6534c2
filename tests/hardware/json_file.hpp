#pragma once
// A JSON file of the hardware tests (a log's sidecar, a report), read whole.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace vsa::test {

inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace vsa::test
