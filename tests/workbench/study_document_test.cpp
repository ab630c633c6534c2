// The study document's bookkeeping for the window: the shipped studies in a reader's order and
// the edits that opening another file would throw away.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "../scratch.hpp"
#include "support.hpp"
#include "vsa/workbench/study_document.hpp"

namespace vsa::workbench {
namespace {

TEST(StudyList, NumbersInNamesCountAsNumbersNotText) {
  const std::filesystem::path dir = vsa::test::unique_temp("vsa_study_list");
  std::filesystem::create_directories(dir);
  for (const char* name : {"fig10_a.json", "fig2_b.json", "fig12_c.json", "table2_d.json",
                           "fig9_e.json", "stiffness_f.json", "notes.txt"}) {
    std::ofstream(dir / name) << "{}";
  }
  std::vector<std::string> names;
  for (const auto& p : list_studies(dir)) names.push_back(p.filename().string());
  std::filesystem::remove_all(dir);
  EXPECT_EQ(names, (std::vector<std::string>{"fig2_b.json", "fig9_e.json", "fig10_a.json",
                                             "fig12_c.json", "stiffness_f.json", "table2_d.json"}));
  EXPECT_TRUE(list_studies(dir).empty());  // gone: no studies, no throw
}

TEST(StudyList, NaturalOrderIsAStrictOrder) {
  EXPECT_TRUE(natural_less("fig2", "fig10"));
  EXPECT_FALSE(natural_less("fig10", "fig2"));
  EXPECT_FALSE(natural_less("fig2", "fig2"));
  EXPECT_TRUE(natural_less("fig2", "fig2a"));
  EXPECT_TRUE(natural_less("fig1", "fig01a"));  // equal numbers: the rest decides
  EXPECT_TRUE(natural_less("a9", "b1"));
}

TEST(StudyDocument, CountsTheAcceptedEditsSinceTheStudyWasLoaded) {
  StudyDocument doc;
  EXPECT_EQ(doc.edits(), 0u);
  doc.apply_edit({"kp2 = 60", [](Scenario& s) { s.controller.kp2 = 60.0; }});
  doc.apply_edit({"kp2 = 70", [](Scenario& s) { s.controller.kp2 = 70.0; }});
  EXPECT_EQ(doc.edits(), 2u);
  EXPECT_THROW(doc.apply_edit({"J = -1", [](Scenario& s) { s.plant.J = -1.0; }}), ScenarioError);
  EXPECT_EQ(doc.edits(), 2u);  // refused: nothing to lose
  doc.replace_live(doc.scenario());
  EXPECT_EQ(doc.edits(), 2u);  // a session's edited scenario is loaded, not edited
  doc.load(default_study(), std::string(), 0);
  EXPECT_EQ(doc.edits(), 0u);
}

// A result whose store holds `n` samples, spilled past `memory_samples`.
RunResult stored_run(const std::string& label, std::size_t n, std::size_t memory_samples) {
  TraceStore::Options options;
  options.memory_samples = memory_samples;
  TraceStore store(options);
  Sample s;
  for (std::size_t i = 0; i < n; ++i) {
    s.t = 1e-6 * static_cast<double>(i);
    store.append(s);
  }
  return RunResult{label, store, std::string(), nullptr};
}

TEST(StudyDocument, ASpilledGhostKeepsItsEnvelopeAndGivesItsFileBack) {
  StudyDocument doc;
  doc.set_results({stored_run("every step", 1000, 100), stored_run("coarse", 50, 100)});
  const std::vector<RunResult> first = doc.results();
  doc.set_results({stored_run("every step", 1000, 100), stored_run("coarse", 50, 100)});
  ASSERT_EQ(doc.ghost().size(), 2u);
  // The spilled one: the envelope, no raw samples, and a reason.
  EXPECT_FALSE(first[0].samples.raw_available());
  EXPECT_EQ(doc.ghost()[0].samples.size(), 1000u);
  EXPECT_NE(doc.ghost()[0].samples.error().find("ghost"), std::string::npos);
  // One held in memory costs no file: it keeps its samples.
  EXPECT_TRUE(doc.ghost()[1].samples.raw_available());
  EXPECT_EQ(doc.ghost()[1].samples.read(0, 50).size(), 50u);
  // The new results are whole.
  EXPECT_TRUE(doc.results()[0].samples.raw_available());
  EXPECT_EQ(doc.results()[0].samples.read(0, 1000).size(), 1000u);
}

}  // namespace
}  // namespace vsa::workbench
