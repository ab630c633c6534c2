// The lessons quote what the workbench computes: every number of every shipped lesson is a value
// taken from its study or its run (run here as `vsa-sim run` runs a study), none is typed in.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <future>
#include <regex>
#include <string>
#include <vector>

#include "../scratch.hpp"
#include "vsa/core/report.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/workbench/lesson.hpp"

namespace vsa::workbench {
namespace {

// Every variant of the study, each summarised as `vsa-sim run --summary` does (RunSummary fed by
// run_streamed), labelled as the workbench's metrics label the study's runs.
std::vector<MetricsColumn> run_study(const Study& study) {
  std::vector<std::future<MetricsColumn>> runs;
  for (const Variant& v : study.variants) {
    runs.push_back(std::async(std::launch::async, [&v] {
      RunSummary acc(v.scenario);
      run_streamed(v.scenario, [&](const Sample& s) { acc.add(s); });
      return MetricsColumn{v.label, acc.result()};
    }));
  }
  std::vector<MetricsColumn> columns;
  for (auto& r : runs) columns.push_back(r.get());
  return columns;
}

// What is left of a text once its {values} and its notation are taken out: equation, figure,
// section and table numbers, digits that are part of a symbol (T_s1, η1, K0, θd0, tracking.rms_e1)
// the 2π and π/2 of a sine's argument and a zero crossing ("θ̇ = 0"). Any digit left is a number
// typed into the lesson.
std::string typed_numbers(std::string text) {
  static const std::regex kNotation(
      "\\{[^}]*\\}"
      "|(Eqs?|Figure|Section|Table)\\.? [0-9]+(–[0-9]+)?"
      "|[A-Za-z_][0-9]+"
      "|(θ|η|δ|ω|φ|ξ|Ω)[0-9]+"
      "|2π|π/2|= 0(?![.,0-9])");
  text = std::regex_replace(text, kNotation, " ");
  std::string left;
  static const std::regex kNumber("[0-9][0-9.,]*");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), kNumber);
       it != std::sregex_iterator(); ++it) {
    const auto at = static_cast<std::size_t>(it->position());
    left += "\"…" + text.substr(at < 20 ? 0 : at - 20, 40) + "…\" ";
  }
  return left;
}

TEST(Lesson, EveryNumberOfEveryLessonIsTheRunsOrTheStudys) {
  const std::vector<Lesson> lessons = load_lessons(resource_dir() / "lessons");
  ASSERT_GE(lessons.size(), 4u);
  for (const Lesson& l : lessons) {
    SCOPED_TRACE(l.file);
    for (const std::string* text : {&l.title, &l.intro, &l.predict, &l.explain}) {
      EXPECT_EQ(typed_numbers(*text), "") << "numbers typed into the text, not {values}";
    }
    const Study study = lesson_study(l);
    const std::vector<MetricsColumn> runs = run_study(study);
    for (const LessonValue& v : l.values) {
      const auto x = lesson_value(l, v.name, study, runs);
      ASSERT_TRUE(x.has_value()) << v.name << " is not in the run's metrics";
      EXPECT_TRUE(std::isfinite(*x)) << v.name;
    }
    for (const std::string* text : {&l.intro, &l.predict, &l.explain}) {
      EXPECT_EQ(fill_lesson_text(l, *text, study, runs).find("…"), std::string::npos);
    }
    // Before the run (no metrics) the intro and the question are complete already.
    for (const std::string* text : {&l.intro, &l.predict}) {
      EXPECT_EQ(fill_lesson_text(l, *text, study, {}).find("…"), std::string::npos);
    }
  }
}

// The two numbers issue 11 found wrong, against what the model computes independently of the
// lesson's values: the Figure 2 velocity peaks and Figure 3's m·g·L1.
TEST(Lesson, FrictionAndGravityLessonsQuoteTheRunAndThePlant) {
  const std::vector<Lesson> lessons = load_lessons(resource_dir() / "lessons");
  for (const Lesson& l : lessons) {
    if (l.study != "fig2_friction_constant_k.json" && l.study != "fig3_gravity_constant_k.json") {
      continue;
    }
    SCOPED_TRACE(l.file);
    const Study study = lesson_study(l);
    const std::vector<MetricsColumn> runs = run_study(study);
    const std::string shown = fill_lesson_text(l, l.explain, study, runs);
    if (l.study == "fig2_friction_constant_k.json") {
      for (const MetricsColumn& run : runs) {
        const double peak = run.summary["omega"]["max"].get<double>();
        EXPECT_NE(shown.find(format_lesson_number(peak, 4) + " "), std::string::npos)
            << run.label << ": ω peak " << peak << " not in: " << shown;
      }
      EXPECT_EQ(shown.find("2.86"), std::string::npos);
    } else {
      const PlantParams& p = study.variants.front().scenario.plant;
      EXPECT_NE(shown.find("≈ " + format_lesson_number(p.m * p.g * p.L1, 2) + "·θ"),
                std::string::npos)
          << shown;
      EXPECT_EQ(shown.find("0.33"), std::string::npos);
    }
  }
}

TEST(Lesson, FormatsNumbersAsTheMetricsPanelDoes) {
  EXPECT_EQ(format_lesson_number(2.93104, 4), "2.931");
  EXPECT_EQ(format_lesson_number(100.0, 3), "100");
  EXPECT_EQ(format_lesson_number(1.0, 3), "1");
  EXPECT_EQ(format_lesson_number(0.54252, 2), "0.54");
  EXPECT_EQ(format_lesson_number(9.996, 3), "10");
  EXPECT_EQ(format_lesson_number(1.5e-6, 2), "1.5·10⁻⁶");
  EXPECT_EQ(format_lesson_number(2.84e-6, 2), "2.8·10⁻⁶");
  EXPECT_EQ(format_lesson_number(-0.125, 3), "-0.125");
}

// A lesson that quotes a value no one declares, or the run's metric before the run, is refused
// with the file and the value named.
TEST(Lesson, RefusesValuesItCannotFill) {
  const auto dir = vsa::test::unique_temp("vsa_lesson_test");
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& values,
                         const std::string& intro, const std::string& explain) {
    const auto file = dir / name;
    std::ofstream(file) << R"({"title": "t", "study": "fig2_friction_constant_k.json", "intro": ")"
                        << intro << R"(", "predict": "p", "explain": ")" << explain
                        << R"(", "values": {)" << values << "}}";
    return file;
  };
  const auto refusal = [](const std::filesystem::path& file) {
    try {
      load_lesson(file);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string peak = R"("w": {"metric": "omega.max", "run": "with friction"})";
  EXPECT_NE(refusal(write("a.json", peak, "x", "{v}")).find("no value \"v\""), std::string::npos);
  EXPECT_NE(refusal(write("b.json", peak, "{w}", "x")).find("cannot quote the run's metric {w}"),
            std::string::npos);
  EXPECT_NE(refusal(write("c.json", R"("k": {"key": "plant.nope"})", "{k}", "x")).find("\"key\""),
            std::string::npos);
  EXPECT_NE(refusal(write("d.json", R"("r": {"ratio": ["r", "r"]})", "x", "{r}"))
                .find("refers back to itself"),
            std::string::npos);
  EXPECT_NE(refusal(write("e.json", peak, "x", "{w}")).find("accepted"), std::string::npos);
  const Lesson unknown_run =
      load_lesson(write("f.json", R"("w": {"metric": "omega.max", "run": "nope"})", "x", "{w}"));
  EXPECT_THROW(lesson_value(unknown_run, "w", lesson_study(unknown_run), {}), ScenarioError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vsa::workbench
