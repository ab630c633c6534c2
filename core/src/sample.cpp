#include "vsa/core/sample.hpp"

#include <stdexcept>
#include <string>

namespace vsa {

const SampleColumn* find_sample_column(std::string_view name) {
  for (const SampleColumn& c : kSampleColumns) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

double column(const Sample& s, std::string_view name) {
  if (const SampleColumn* c = find_sample_column(name)) return s.*(c->member);
  throw std::invalid_argument("unknown column '" + std::string(name) + "'");
}

std::string columns_markdown() {
  static constexpr const char* kUse[] = {"always", "closed loop", "plots only"};
  std::string md = "| column | symbol | unit | in the CSV | meaning |\n|---|---|---|---|---|\n";
  for (const SampleColumn& c : kSampleColumns) {
    md += "| `" + std::string(c.name) + "` | " + std::string(c.symbol) + " | " +
          std::string(c.unit) + " | " + kUse[static_cast<int>(c.use)] + " | " + std::string(c.doc) +
          " |\n";
  }
  return md;
}

}  // namespace vsa
