// The free signal layout's edits (issue 16, item 4): what a drop or a menu entry does to the
// panels.
#include "vsa/workbench/plot_layout.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../scratch.hpp"
#include "support.hpp"
#include "vsa/workbench/session.hpp"
#include "vsa/workbench/workbench.hpp"

namespace vsa::workbench {
namespace {

using Kind = LayoutEdit::Kind;

PanelLayout two_panels() {
  return {{"Angles", {"theta", "theta_pm"}, "t", {}}, {"Torques", {"T_pm"}, "t", {}}};
}

TEST(PlotLayout, OpenLoopStudyWithoutPlotsGetsTheLivePanels) {
  Study st;
  Scenario s;
  st.variants.push_back({"open loop", s});
  EXPECT_EQ(study_panels(st), live_panels(s));
  s.controller.type = ControllerType::kDobSmc;
  EXPECT_GT(live_panels(s).size(), study_panels(st).size());  // closed loop adds e1 and s1
}

TEST(PlotLayout, ASignalOfThePanelsUnitGoesOnTheLeftAxisEachOtherUnitOnARightAxisOfItsOwn) {
  PanelLayout l = two_panels();
  EXPECT_EQ(apply_layout_edit(l, {Kind::kAddSignal, 0, 0, "theta_d"}), "");
  EXPECT_EQ(l[0].y, (std::vector<std::string>{"theta", "theta_pm", "theta_d"}));
  EXPECT_EQ(apply_layout_edit(l, {Kind::kAddSignal, 0, 0, "omega"}), "");  // rad/s
  EXPECT_EQ(l[0].y2, std::vector<std::string>{"omega"});
  EXPECT_EQ(apply_layout_edit(l, {Kind::kAddSignal, 0, 0, "T_pm"}), "");      // N·m: a third unit
  EXPECT_EQ(apply_layout_edit(l, {Kind::kAddSignal, 0, 0, "omega_pm"}), "");  // rad/s again
  EXPECT_EQ(apply_layout_edit(l, {Kind::kAddSignal, 0, 0, "K"}), "");         // N·m/rad
  EXPECT_EQ(l[0].y2, (std::vector<std::string>{"omega", "T_pm", "omega_pm", "K"}));
  // One axis per unit, in the order the units came: every column of Sample fits one panel.
  EXPECT_EQ(right_axis_units(l[0]), (std::vector<std::string>{"rad/s", "N·m", "N·m/rad"}));
  EXPECT_EQ(value_axis_of(l[0], "theta_d"), 0);
  EXPECT_EQ(value_axis_of(l[0], "omega"), 1);
  EXPECT_EQ(value_axis_of(l[0], "omega_pm"), 1);
  EXPECT_EQ(value_axis_of(l[0], "T_pm"), 2);
  EXPECT_EQ(value_axis_of(l[0], "K"), 3);
  EXPECT_EQ(value_axis_of(l[0], "T_f"), -1);  // not in the panel
  EXPECT_TRUE(right_axis_units(l[1]).empty());
}

TEST(PlotLayout, RefusesWhatAPanelCannotDraw) {
  PanelLayout l = two_panels();
  const PanelLayout before = l;
  EXPECT_NE(apply_layout_edit(l, {Kind::kAddSignal, 0, 0, "theta"}).find("already in panel 1"),
            std::string::npos);
  EXPECT_NE(apply_layout_edit(l, {Kind::kAddSignal, 0, 0, "bogus"}).find("unknown column"),
            std::string::npos);
  EXPECT_NE(apply_layout_edit(l, {Kind::kAddSignal, 0, 0, "t"}).find("time axis"),
            std::string::npos);
  EXPECT_NE(apply_layout_edit(l, {Kind::kAddSignal, 7, 0, "K"}).find("no panel 8"),
            std::string::npos);
  EXPECT_NE(apply_layout_edit(l, {Kind::kSetX, 0, 0, "theta"}).find("take it out first"),
            std::string::npos);
  EXPECT_EQ(l, before);
}

TEST(PlotLayout, RemovingALeftSignalLeavesTheRightUnitOnTheLeftAndAnEmptyPanelGoes) {
  PanelLayout l = two_panels();
  ASSERT_EQ(apply_layout_edit(l, {Kind::kAddSignal, 1, 0, "K"}), "");  // N·m/rad: the right axis
  ASSERT_EQ(apply_layout_edit(l, {Kind::kRemoveSignal, 1, 0, "T_pm"}), "");
  EXPECT_EQ(l[1].y, std::vector<std::string>{"K"});
  EXPECT_TRUE(l[1].y2.empty());
  ASSERT_EQ(apply_layout_edit(l, {Kind::kRemoveSignal, 1, 0, "K"}), "");
  EXPECT_EQ(l.size(), 1u);
  EXPECT_NE(apply_layout_edit(l, {Kind::kRemoveSignal, 0, 0, "omega"}).find("not in panel 1"),
            std::string::npos);
  ASSERT_EQ(apply_layout_edit(l, {Kind::kRemoveSignal, 0, 0, "theta"}), "");
  EXPECT_EQ(apply_layout_edit(l, {Kind::kRemoveSignal, 0, 0, "theta_pm"}),
            "the last panel keeps its last signal");
  EXPECT_EQ(apply_layout_edit(l, {Kind::kRemovePanel, 0, 0, ""}),
            "the plot keeps at least one panel");
}

TEST(PlotLayout, AnEmptiedLeftAxisTakesTheFirstRightUnitAndTheOthersKeepTheirAxes) {
  PanelLayout l = two_panels();
  for (const char* column : {"T_pm", "omega", "T_f", "K", "omega_pm"}) {
    ASSERT_EQ(apply_layout_edit(l, {Kind::kAddSignal, 0, 0, column}), "") << column;
  }
  ASSERT_EQ(apply_layout_edit(l, {Kind::kRemoveSignal, 0, 0, "theta"}), "");
  ASSERT_EQ(apply_layout_edit(l, {Kind::kRemoveSignal, 0, 0, "theta_pm"}), "");
  EXPECT_EQ(l[0].y, (std::vector<std::string>{"T_pm", "T_f"}));  // N·m came first
  EXPECT_EQ(l[0].y2, (std::vector<std::string>{"omega", "K", "omega_pm"}));
  EXPECT_EQ(right_axis_units(l[0]), (std::vector<std::string>{"rad/s", "N·m/rad"}));
  EXPECT_EQ(check_layout(l), "");
}

TEST(PlotLayout, PanelsAreAddedMovedAndDrawnAgainstAColumn) {
  PanelLayout l = two_panels();
  ASSERT_EQ(apply_layout_edit(l, {Kind::kNewPanel, 0, 1, "e1"}), "");  // between the two
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], (PlotSpec{"e1", {"e1"}, "t", {}}));
  ASSERT_EQ(apply_layout_edit(l, {Kind::kNewPanel, 0, 99, "s1"}), "");  // past the end: last
  EXPECT_EQ(l.back().y, std::vector<std::string>{"s1"});
  ASSERT_EQ(apply_layout_edit(l, {Kind::kMovePanel, 0, 3, ""}), "");  // Angles to the bottom
  EXPECT_EQ(l.back().title, "Angles");
  EXPECT_EQ(l.front().title, "e1");
  EXPECT_NE(apply_layout_edit(l, {Kind::kMovePanel, 0, 4, ""}), "");
  ASSERT_EQ(apply_layout_edit(l, {Kind::kSetX, 3, 0, "omega"}), "");  // θ, θ_pm against ω
  EXPECT_EQ(l[3].x, "omega");
  ASSERT_EQ(apply_layout_edit(l, {Kind::kSetX, 3, 0, "t"}), "");
  EXPECT_EQ(l[3].x, "t");
  ASSERT_EQ(apply_layout_edit(l, {Kind::kRemovePanel, 0, 0, ""}), "");
  EXPECT_EQ(l.front().title, "Torques");
}

TEST(PlotLayout, APlotHasAtMostTwelvePanels) {
  PanelLayout l = two_panels();
  while (l.size() < kMaxPanels) ASSERT_EQ(apply_layout_edit(l, {Kind::kNewPanel, 0, 99, "K"}), "");
  EXPECT_NE(apply_layout_edit(l, {Kind::kNewPanel, 0, 0, "K"}).find("12 panels"),
            std::string::npos);
  EXPECT_EQ(check_layout(l), "");
  l.push_back(l.back());
  EXPECT_NE(check_layout(l).find("at most 12"), std::string::npos);
}

TEST(PlotLayout, ALayoutFromAFileIsChecked) {
  EXPECT_NE(check_layout({}), "");
  EXPECT_NE(check_layout({{"", {}, "t", {"K"}}}).find("no signal on its left axis"),
            std::string::npos);
  EXPECT_NE(check_layout({{"A", {"theta"}, "t", {"theta"}}}).find("theta twice"),
            std::string::npos);
  EXPECT_EQ(check_layout(two_panels()), "");
}

TEST(PlotLayout, TheModelKeepsTheUsersLayoutRefusesABadEditAndResets) {
  test::Inbox inbox;
  test::Recorder seen;
  Workbench wb(&seen, inbox.post());
  ASSERT_TRUE(wb.open_study(test::study_file("fig7_tracking_constant_k.json")));
  const PanelLayout study = wb.document().study().plots;
  EXPECT_EQ(wb.layout(PlotArea::kStudy), study);
  EXPECT_EQ(wb.layout(PlotArea::kLive), live_panels(wb.scenario()));
  ASSERT_TRUE(wb.edit_layout(PlotArea::kLive, {Kind::kNewPanel, 0, 0, "T_f"}).applied);
  EXPECT_EQ(seen.layouts, std::vector<PlotArea>{PlotArea::kLive});
  EXPECT_EQ(wb.layout(PlotArea::kLive).front().y, std::vector<std::string>{"T_f"});
  EXPECT_TRUE(wb.layout_edited(PlotArea::kLive));
  EXPECT_FALSE(wb.layout_edited(PlotArea::kStudy));
  // Refused: nothing changes, no notification, and the message says why.
  const EditResult refused = wb.edit_layout(PlotArea::kStudy, {Kind::kAddSignal, 99, 0, "K"});
  EXPECT_FALSE(refused.applied);
  EXPECT_EQ(seen.layouts.size(), 1u);
  EXPECT_EQ(seen.last(), "Layout not changed: " + refused.why);
  EXPECT_EQ(wb.layout(PlotArea::kStudy), study);
  // Another study brings its own panels; the live layout stays the user's.
  ASSERT_TRUE(wb.edit_layout(PlotArea::kStudy, {Kind::kRemovePanel, 0, 0, ""}).applied);
  ASSERT_TRUE(wb.open_study(test::study_file("fig2_friction_constant_k.json")));
  EXPECT_EQ(wb.layout(PlotArea::kStudy), wb.document().study().plots);
  EXPECT_EQ(wb.layout(PlotArea::kLive).front().y, std::vector<std::string>{"T_f"});
  wb.reset_layout(PlotArea::kLive);
  EXPECT_EQ(wb.layout(PlotArea::kLive), live_panels(wb.scenario()));
  EXPECT_FALSE(wb.layout_edited(PlotArea::kLive));
}

TEST(PlotLayout, ASessionKeepsBothLayoutsAndTheLogsAtTheirOffsets) {
  const auto session = vsa::test::unique_temp("vsa_layout_session", ".vsa.json");
  const auto log = vsa::test::unique_temp("vsa_layout_log", ".csv");
  std::ofstream(log) << "rig_time,t,theta,T_meas,armed\n7.5,0,0.1,0,0\n7.501,0,0.2,1,1\n";
  test::Inbox inbox;
  PanelLayout live, study;
  {
    test::Recorder seen;
    Workbench wb(&seen, inbox.post());
    ASSERT_TRUE(wb.open_study(test::study_file("fig7_tracking_constant_k.json")));
    ASSERT_TRUE(wb.edit_layout(PlotArea::kLive, {Kind::kAddSignal, 0, 0, "omega"}).applied);
    ASSERT_TRUE(wb.edit_layout(PlotArea::kLive, {Kind::kSetX, 1, 0, "theta"}).applied);
    ASSERT_TRUE(wb.edit_layout(PlotArea::kStudy, {Kind::kMovePanel, 0, 1, ""}).applied);
    ASSERT_TRUE(wb.import_log(log)) << seen.last();
    ASSERT_TRUE(wb.set_log_offset(0, -7.25));
    ASSERT_TRUE(wb.save_session(session)) << seen.last();
    live = wb.layout(PlotArea::kLive);
    study = wb.layout(PlotArea::kStudy);
  }
  ASSERT_EQ(live[0].y2, std::vector<std::string>{"omega"});  // rad/s beside the angles
  test::Recorder seen;
  Workbench wb(&seen, inbox.post());
  wb.open_default();
  ASSERT_TRUE(wb.open_session(session)) << seen.last();
  EXPECT_EQ(wb.layout(PlotArea::kLive), live);
  EXPECT_EQ(wb.layout(PlotArea::kStudy), study);
  ASSERT_EQ(wb.logs().size(), 1u);
  EXPECT_EQ(wb.logs()[0].offset_s, -7.25);
  EXPECT_EQ(wb.logs()[0].log.samples.size(), 2u);
  EXPECT_EQ(seen.logs, 1);
  // A log gone from its place: the session opens without it, and says which and why.
  std::filesystem::remove(log);
  ASSERT_TRUE(wb.open_session(session)) << seen.last();
  EXPECT_TRUE(wb.logs().empty());
  EXPECT_NE(seen.last().find("log left out"), std::string::npos) << seen.last();
  EXPECT_NE(seen.last().find(log.string()), std::string::npos) << seen.last();
  EXPECT_EQ(wb.layout(PlotArea::kLive), live);
  std::filesystem::remove(session);
}

TEST(PlotLayout, ASessionsBadLayoutOrLogEntryIsRefusedNamingTheKey) {
  Session s;
  const auto refused = [&](const std::function<void(nlohmann::json&)>& spoil) {
    nlohmann::json j = to_json(s);
    spoil(j);
    try {
      parse_session(j, "s.json");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refused([](nlohmann::json& j) {
              j["view"]["live_layout"] = nlohmann::json::array();
            }).find("view.live_layout\": a layout has at least one panel"),
            std::string::npos);
  EXPECT_NE(refused([](nlohmann::json& j) {
              j["view"]["study_layout"] = {{{"title", "A"}, {"y", {"nope"}}}};
            }).find("unknown column 'nope'"),
            std::string::npos);
  EXPECT_NE(refused([](nlohmann::json& j) {
              j["logs"] = {{{"file", "a.csv"}, {"offset_s", "soon"}}};
            }).find("\"logs\"[0]: \"offset_s\" must be a finite number"),
            std::string::npos);
  EXPECT_NE(refused([](nlohmann::json& j) {
              j["logs"] = {{{"part", 0}}};
            }).find("\"file\""),
            std::string::npos);
  EXPECT_NE(refused([](nlohmann::json& j) {
              j["logs"] = {{{"file", "a.csv"}, {"colour", 1}}};
            }).find("unknown key \"colour\""),
            std::string::npos);
}

TEST(PlotLayout, ASessionThatCannotBeWrittenLeavesTheOldFileWhole) {
  const auto dir = vsa::test::unique_temp("vsa_layout_ro", "");
  std::filesystem::create_directories(dir);
  const auto file = dir / "s.vsa.json";
  Session s;
  save_session(file, s);
  const std::string before = nlohmann::json(to_json(s)).dump();
  // A folder where the temporary file would go: the write fails, the old file stays.
  std::filesystem::create_directories(dir / "s.vsa.json.part");
  s.speed = 0.5;
  EXPECT_THROW(save_session(file, s), ScenarioError);
  EXPECT_EQ(to_json(load_session(file)).dump(), before);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vsa::workbench
