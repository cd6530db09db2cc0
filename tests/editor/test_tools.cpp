// Issue 33 point 6 and 9: tools that do what they say. The Landmark tool places a landmark even on top
// of one (a dense site: 2 clicks of 3 selected instead); Alt picks one. Opening a file disarms the tool.
// A grid left on for routes does not snap a formation's robots. Auto-place asks before it replaces a
// plan's markers, and a repair's undo step is called Repair.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/editor/ui_harness.hpp"

namespace waymark {
namespace {

using testing::UiHarness;

TEST(Tools, TheLandmarkToolPlacesOnAMarkerAndAltSelects) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(testing::t1);
  h.frame();
  auto& s = h.app->state();
  const size_t n = s.doc.project().landmarks.size();
  const auto on = s.doc.project().landmarks[0].position();
  s.canvas.tool = canvas::Tool::landmark;
  h.click(on);
  ASSERT_EQ(s.doc.project().landmarks.size(), n + 1) << "a click on a marker places one";
  EXPECT_EQ(s.doc.undo_name(), "Add landmark");
  h.with_io([](ImGuiIO& io) { io.KeyAlt = true; });
  h.click(on);
  h.with_io([](ImGuiIO& io) { io.KeyAlt = false; });
  EXPECT_EQ(s.doc.project().landmarks.size(), n + 1) << "alt+click selects";
  EXPECT_EQ(s.doc.selection.kind, document::Selection::Kind::landmark);
}

TEST(Tools, OpeningAFileDisarmsTheTool) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(testing::t1);
  h.frame();
  auto& s = h.app->state();
  s.canvas.tool = canvas::Tool::landmark;
  h.app->open(testing::t1);
  h.frame();
  EXPECT_EQ(s.canvas.tool, canvas::Tool::select);
  const size_t n = s.doc.project().landmarks.size();
  h.click({0.3, 0.3});
  EXPECT_EQ(s.doc.project().landmarks.size(), n) << "a click after opening selects, it places nothing";
}

TEST(Tools, AGridForRoutesDoesNotSnapRobots) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(std::string(WAYMARK_SOURCE_DIR) + "/projects/formation-n4.json");
  h.frame();
  h.frame();
  auto& s = h.app->state();
  s.canvas_settings.snap = true;
  s.canvas_settings.grid_step = 1.0;
  s.canvas.tool = canvas::Tool::robot;
  const auto& team = s.doc.project().formation->team;
  const Eigen::Vector2d from = team.robots[0].position;
  const Eigen::Vector2d to = from + Eigen::Vector2d(0.37, 0.21);
  h.drag(from, to);
  const Eigen::Vector2d now = s.doc.project().formation->team.robots[0].position;
  const double tol = 2.0 / s.canvas.view.px_per_m;
  EXPECT_NEAR(now.x(), to.x(), tol) << "not snapped to the 1 m grid";
  EXPECT_NEAR(now.y(), to.y(), tol);
}

// Issue 47 point 6: the Select tool grabs a formation's robots, and while one is dragged the canvas keeps
// its ellipse from before the drag (a faint outline in the scene) and says how trace(P_inf) changes.
TEST(Tools, SelectDragsARobotAndShowsTheChangeAsItHappens) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(std::string(WAYMARK_SOURCE_DIR) + "/projects/formation-n4.json");
  h.frame();
  auto& s = h.app->state();
  ASSERT_EQ(s.canvas.tool, canvas::Tool::select);
  // The steady state of the team as opened.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!(s.live.results() && s.live.results()->revision == s.doc.revision() && s.live.results()->formation) &&
         std::chrono::steady_clock::now() < until) {
    h.draw();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(s.live.results() && s.live.results()->formation);
  const double trace0 = s.live.results()->formation->trace;
  const Eigen::Vector2d from = s.doc.project().formation->team.robots[1].position;
  const Eigen::Vector2d to = from + Eigen::Vector2d(0.6, 0.4);
  h.mouse(h.screen(from), false);
  h.mouse(h.screen(from), true);
  for (int i = 1; i <= 6; ++i) h.mouse(h.screen(from + (to - from) * (i / 6.0)), true);
  // Still held: the worker catches up with the moved robot.
  for (int i = 0; i < 200 && !(s.live.results() && s.live.results()->revision == s.doc.revision()); ++i) {
    h.mouse(h.screen(to), true);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  h.mouse(h.screen(to), true);
  ASSERT_TRUE(s.canvas.robot_before.has_value()) << "the robot's ellipse from before the drag is kept";
  EXPECT_NEAR((s.canvas.robot_before->position - from).norm(), 0.0, 1e-9);
  EXPECT_EQ(s.canvas.drag_readout, canvas::drag_readout(trace0, s.live.results()->formation->trace));
  EXPECT_NE(s.live.results()->formation->trace, trace0) << "the moved robot changes the steady state";
  // The faint outline is in the scene: one ellipse more than the team's four.
  int ellipses = 0;
  for (const auto& layer : s.canvas.scene.current.layers)
    if (layer.id == scene::LayerId::formation)
      for (const auto& it : layer.items) ellipses += std::holds_alternative<scene::Ellipse>(it);
  EXPECT_EQ(ellipses, 5);
  h.mouse(h.screen(to), false);
  const double tol = 2.0 / s.canvas.view.px_per_m;
  EXPECT_NEAR((s.doc.project().formation->team.robots[1].position - to).norm(), 0.0, tol) << "Select moved the robot";
  EXPECT_FALSE(s.canvas.robot_before.has_value());
  EXPECT_TRUE(s.canvas.drag_readout.empty());
}

TEST(Tools, AutoPlaceAsksBeforeReplacingMarkers) {
  UiHarness h;
  START_OR_SKIP(h);
  auto p = project::load_project(testing::t1).project;
  p.landmarks.resize(2);  // the guarantee fails: a repair has something to add
  const auto file = std::filesystem::temp_directory_path() / ("tools_" + std::to_string(::getpid()) + ".json");
  project::save_project(p, file);
  h.app->open(file);
  h.frame();
  h.frame();
  auto& s = h.app->state();
  const auto before = s.doc.project().landmarks;
  ASSERT_FALSE(h.items["auto-place"].empty());
  h.press(h.items["auto-place"].front());
  h.frame();
  EXPECT_FALSE(s.live.worker().job_running()) << "nothing starts before the answer";
  ASSERT_FALSE(h.items["keep landmarks"].empty()) << "the question is asked";
  h.press(h.items["keep landmarks"].front());
  for (int i = 0; i < 2000 && (s.live.worker().job_running() || s.doc.undo_name() != "Extend"); ++i) {
    h.draw();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(s.doc.undo_name(), "Extend") << "an extension's undo step says what it was";
  EXPECT_GT(s.doc.project().landmarks.size(), before.size());
  for (size_t i = 0; i < before.size(); ++i) EXPECT_EQ(s.doc.project().landmarks[i].position(), before[i].position());
}

}  // namespace
}  // namespace waymark

namespace waymark {
namespace {

// Issue 43 point 5: an area drawn with its tool, selected by a click inside it, edited in the inspector's
// terms (its fields) and deleted; the analysis then lists its lanes and the verdict gives it one row.
TEST(Tools, TheAreaToolDrawsAFreeNavigationAreaThatIsSelectedAndDeleted) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(testing::t1);
  h.frame();
  auto& s = h.app->state();
  s.canvas.tool = canvas::Tool::area;
  for (const Eigen::Vector2d& q :
       {Eigen::Vector2d(1, 1), Eigen::Vector2d(14, 1), Eigen::Vector2d(14, 14), Eigen::Vector2d(1, 14)})
    h.click(q);
  h.key(GLFW_KEY_ENTER);
  ASSERT_EQ(s.doc.project().areas.size(), 1u);
  EXPECT_EQ(s.doc.project().areas[0].name, "area 1");
  EXPECT_EQ(s.doc.project().areas[0].outline.size(), 4u);
  EXPECT_EQ(s.doc.undo_name(), "Add free-navigation area");
  EXPECT_EQ(s.doc.selection.kind, document::Selection::Kind::area);
  s.canvas.tool = canvas::Tool::select;
  h.click({13.5, 13.5});  // inside the area, away from the route and the markers
  EXPECT_EQ(s.doc.selection.kind, document::Selection::Kind::area);
  h.key(GLFW_KEY_DELETE);
  EXPECT_TRUE(s.doc.project().areas.empty());
  h.key(GLFW_KEY_Z, true);
  ASSERT_EQ(s.doc.project().areas.size(), 1u) << "the deletion undoes";
}

}  // namespace
// Repair here (after an edit that breaks the guarantee) runs the repair of place --validate: every marker kept, and
// the plan validated in the real loop, in one undo step called Repair.
TEST(Tools, RepairHereKeepsEveryMarkerAndValidates) {
  UiHarness h;
  START_OR_SKIP(h);
  auto p = project::load_project(testing::t1).project;
  p.landmarks.resize(2);  // the guarantee fails
  const auto file = std::filesystem::temp_directory_path() / ("tools_repair_" + std::to_string(::getpid()) + ".json");
  project::save_project(p, file);
  h.app->open(file);
  auto& s = h.app->state();
  const auto before = s.doc.project().landmarks;
  for (int i = 0; i < 2000 && h.items["repair here"].empty(); ++i) {
    h.draw();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_FALSE(h.items["repair here"].empty()) << "offered once the analysis says the guarantee fails";
  h.press(h.items["repair here"].front());
  for (int i = 0; i < 12000 && (s.live.worker().job_running() || s.doc.undo_name() != "Repair"); ++i) {
    h.draw();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(s.doc.undo_name(), "Repair");
  EXPECT_GT(s.doc.project().landmarks.size(), before.size());
  for (size_t i = 0; i < before.size(); ++i) EXPECT_EQ(s.doc.project().landmarks[i].position(), before[i].position());
  EXPECT_NE(s.status.text.find("repair: "), std::string::npos) << s.status.text;
}

}  // namespace waymark
