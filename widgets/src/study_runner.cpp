#include "vsa/widgets/study_runner.hpp"

namespace vsa::widgets {

std::vector<RunResult> to_display(const std::vector<workbench::RunResult>& runs) {
  std::vector<RunResult> out;
  out.reserve(runs.size());
  for (const workbench::RunResult& r : runs) {
    out.push_back(
        {QString::fromStdString(r.label), r.samples, QString::fromStdString(r.error), r.summary});
  }
  return out;
}

}  // namespace vsa::widgets
