// Headless UI tests: the editor's frame rendered over EGL, mouse and keys fed through ImGui's io,
// the document checked afterwards.
#include <GLFW/glfw3.h>  // key codes
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <thread>
#include <tuple>

#include "ui/panels/panels.hpp"
#include "ui/panels/wrap_text.hpp"

#include <set>

#include "core/session/editor_jobs.hpp"
#include "core/project/project_file.hpp"
#include "core/scene/geometry.hpp"
#include "tests/editor/ui_harness.hpp"
#include "tests/support/new_aisle.hpp"
#include "ui/document/edits.hpp"

namespace waymark::testing {
namespace {

TEST(EditorUi, ClicksAddWaypointsAndUndoRemovesThem) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  h.frame();
  h.frame();
  auto& s = h.app->state();
  const size_t before = s.doc.project().trajectories.size();
  s.canvas.tool = canvas::Tool::trajectory;
  h.click({1.0, 1.0});
  h.click({4.0, 1.0});
  h.click({4.0, 3.0});
  ASSERT_EQ(s.doc.project().trajectories.size(), before + 1);
  const auto& w = s.doc.project().trajectories.back().waypoints;
  ASSERT_EQ(w.size(), 3u);
  const double tol = 2.0 / s.canvas.view.px_per_m;
  EXPECT_NEAR(w[1].p.x(), 4.0, tol);
  EXPECT_NEAR(w[1].p.y(), 1.0, tol);
  h.key(GLFW_KEY_Z, true);  // Ctrl+Z
  EXPECT_EQ(s.doc.project().trajectories.back().waypoints.size(), 2u);
  h.key(GLFW_KEY_Y, true);  // Ctrl+Y
  EXPECT_EQ(s.doc.project().trajectories.back().waypoints.size(), 3u);
}

// Issue 21: Escape during a drag kept the move.
TEST(EditorUi, EscapeDuringADragPutsItBack) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  h.frame();
  h.frame();
  auto& s = h.app->state();
  const auto start = s.doc.project().landmarks[0].position();
  const bool could_undo = s.doc.can_undo();
  h.mouse(h.screen(start), false);
  h.mouse(h.screen(start), true);
  for (int i = 1; i <= 4; ++i) h.mouse(h.screen(start + Eigen::Vector2d(0.5 * i, 0.0)), true);
  ASSERT_GT((s.doc.project().landmarks[0].position() - start).norm(), 1.0) << "the drag moves it";
  h.key(GLFW_KEY_ESCAPE);
  h.mouse(h.screen(start + Eigen::Vector2d(3.0, 0.0)), true);  // the mouse moves on, still down
  h.mouse(h.screen(start + Eigen::Vector2d(3.0, 0.0)), false);
  EXPECT_NEAR((s.doc.project().landmarks[0].position() - start).norm(), 0.0, 1e-12);
  EXPECT_EQ(s.doc.can_undo(), could_undo) << "no step is left behind";
  EXPECT_FALSE(s.canvas.dragging);
}

TEST(EditorUi, LandmarkDragIsOneUndoStep) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  h.frame();
  h.frame();
  auto& s = h.app->state();
  ASSERT_FALSE(s.doc.project().landmarks.empty());
  const auto start = s.doc.project().landmarks[0].position();
  const Eigen::Vector2d to = start + Eigen::Vector2d(1.0, 0.5);
  h.drag(start, to);
  const auto moved = s.doc.project().landmarks[0].position();
  const double tol = 2.0 / s.canvas.view.px_per_m;
  EXPECT_NEAR(moved.x(), to.x(), tol);
  EXPECT_NEAR(moved.y(), to.y(), tol);
  EXPECT_EQ(s.doc.undo_depth(), 1u) << "the drag merged into one step";
  EXPECT_TRUE(s.doc.dirty());
  h.key(GLFW_KEY_Z, true);
  EXPECT_EQ(s.doc.project().landmarks[0].position(), start) << "undo restores it";
  EXPECT_FALSE(s.doc.dirty());
}

TEST(EditorUi, LandmarkToolPlacesAndDeleteKeyRemoves) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  h.frame();
  auto& s = h.app->state();
  const size_t n = s.doc.project().landmarks.size();
  s.canvas.tool = canvas::Tool::landmark;
  h.click({0.3, 0.3});
  ASSERT_EQ(s.doc.project().landmarks.size(), n + 1);
  EXPECT_EQ(s.doc.selection.kind, document::Selection::Kind::landmark);
  h.key(GLFW_KEY_DELETE);
  EXPECT_EQ(s.doc.project().landmarks.size(), n);
}

TEST(EditorUi, ResultsArriveWithoutBlockingAndPanelsArePainted) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  auto& s = h.app->state();
  h.frame();
  ASSERT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::done, 60.0));
  h.frame();
  ASSERT_TRUE(s.live.results());
  EXPECT_EQ(s.live.results()->revision, s.doc.revision());
  ASSERT_FALSE(s.live.mc_history().empty());
  // The canvas shows more than its background, and each panel paints its rectangle.
  const auto& l = h.app->layout();
  const auto& img = h.last;
  auto distinct = [&](int x0, int y0, int x1, int y1) {
    std::set<std::uint32_t> colours;
    for (int y = y0; y < y1; y += 3)
      for (int x = x0; x < x1; x += 3) {
        const auto c = img.at(x, y);
        colours.insert(c.r << 16 | c.g << 8 | c.b);
      }
    return colours.size();
  };
  EXPECT_GT(distinct(int(l.canvas_pos.x()), int(l.canvas_pos.y()), int(l.canvas_pos.x() + l.canvas_size.x()),
                     int(l.canvas_pos.y() + l.canvas_size.y())),
            20u);
  EXPECT_GT(distinct(0, int(l.menu_h) + 2, int(l.tools_w), h.height / 2), 3u);
  EXPECT_GT(distinct(h.width - int(l.panel_w), int(l.menu_h) + 2, h.width, h.height / 2), 3u);
}

// Opens a project with the user's default Monte Carlo (the project's choice, else automatic) and draws
// until its run is done.
::testing::AssertionResult open_automatic(UiHarness& h, const std::string& project) {
  h.app->state().settings.montecarlo_episodes = -1;
  h.app->open(project);
  auto& s = h.app->state();
  h.frame();
  if (!s.live.worker().wait_for(s.doc.revision(), session::Stage::done, 60.0))
    return ::testing::AssertionFailure() << project << ": not done in 60 s";
  h.frame();
  if (!(s.live.results() && s.live.results()->montecarlo)) return ::testing::AssertionFailure() << project << ": no Monte Carlo";
  return ::testing::AssertionSuccess();
}

// Unless the project names a count, the live Monte Carlo runs until its verdict is decided; the run
// guarantee, chosen in the project, decides with p_run, and the choice is one undoable edit.
TEST(EditorUi, TheLiveMonteCarloRunsUntilDecidedOnTheChosenGuarantee) {
  UiHarness h;
  START_OR_SKIP(h);
  ASSERT_TRUE(open_automatic(h, std::string(WAYMARK_SOURCE_DIR) + "/projects/t1-figure-eight-bearing.json"));
  auto& s = h.app->state();
  const auto& steps = *s.live.results()->montecarlo;
  EXPECT_TRUE(steps.stopped_early) << steps.episodes_done;
  EXPECT_EQ(steps.episodes_done % montecarlo::auto_batch, 0);
  EXPECT_EQ(steps.guarantee, montecarlo::Guarantee::steps);
  EXPECT_NE(steps.decisive(), montecarlo::Verdict::undecided) << "an automatic run stops decided";
  s.doc.edit("guarantee", [](project::Project& p) {
    project::MonteCarloSection m = p.montecarlo.value_or(project::MonteCarloSection{});
    m.settings.guarantee = montecarlo::Guarantee::run;
    p.montecarlo = m;
  });
  h.frame();
  ASSERT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::done, 60.0));
  h.frame();
  ASSERT_TRUE(s.live.results() && s.live.results()->montecarlo);
  EXPECT_EQ(s.live.results()->montecarlo->guarantee, montecarlo::Guarantee::run);
  EXPECT_EQ(s.live.results()->montecarlo->decisive(), s.live.results()->montecarlo->run_verdict);
  h.key(GLFW_KEY_Z, true);
  EXPECT_FALSE(s.doc.project().montecarlo &&
               s.doc.project().montecarlo->settings.guarantee == montecarlo::Guarantee::run);
}

// "Run more" in the p_MC tab runs the same revision on to twice its episodes, keeping the batches run:
// the curve goes on from where it was, and the result is that of a run of that length.
TEST(EditorUi, RunMoreContinuesTheLiveMonteCarlo) {
  UiHarness h;
  START_OR_SKIP(h);
  ASSERT_TRUE(open_automatic(h, std::string(WAYMARK_SOURCE_DIR) + "/projects/t1-figure-eight-bearing.json"));
  auto& s = h.app->state();
  const std::int64_t first = s.live.results()->montecarlo->episodes_done;
  const size_t points = s.live.mc_history().size();
  ASSERT_FALSE(h.items["tab p_MC"].empty());
  h.press(h.items["tab p_MC"].front());
  h.frame();
  ASSERT_FALSE(h.items["run more"].empty()) << "a finished run offers more";
  h.press(h.items["run more"].front());
  h.frame();
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!(s.live.results() && s.live.results()->montecarlo && s.live.results()->montecarlo->episodes_done > first &&
           s.live.results()->montecarlo->complete()) &&
         std::chrono::steady_clock::now() < until) {
    h.frame();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(s.live.results() && s.live.results()->montecarlo);
  const auto& m = *s.live.results()->montecarlo;
  EXPECT_EQ(s.live.results()->revision, s.doc.revision());
  EXPECT_GE(m.episodes_done, 2 * first);
  EXPECT_EQ(m.reused_trajectories, static_cast<int>(m.trajectories.size())) << "the batches already run are kept";
  EXPECT_GT(s.live.mc_history().size(), points) << "the curve goes on";
  // The same numbers as a fresh run of that length with the same batches.
  montecarlo::Settings fixed = s.doc.project().montecarlo_settings();
  fixed.episodes = m.episodes_done, fixed.until_decided = false, fixed.batch = montecarlo::auto_batch;
  const auto fresh = montecarlo::validate(s.doc.project(), fixed);
  EXPECT_EQ(fresh.p_mc, m.p_mc);
}

TEST(EditorUi, AWarehouseCanvasIsDrawnWhole) {
  // 139 landmarks, 476 m of routes and their ellipses: far more than the 65,536 vertices that 16-bit
  // indices reach without a vertex offset (the canvas was garbled with smeared triangles before).
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(std::string(WAYMARK_SOURCE_DIR) + "/projects/warehouse-60x40.json");
  auto& s = h.app->state();
  h.frame();
  ASSERT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::done, 120.0));
  h.frame();
  h.frame();
  const auto& l = h.app->layout();
  const int x0 = int(l.canvas_pos.x()), y0 = int(l.canvas_pos.y());
  const int x1 = int(l.canvas_pos.x() + l.canvas_size.x()), y1 = int(l.canvas_pos.y() + l.canvas_size.y());
  // Each landmark's dark triangle is where the landmark is (some lie under the legend or a label).
  int seen = 0, dark_there = 0;
  for (const auto& lm : s.doc.project().landmarks) {
    const ImVec2 q = h.screen(lm.position());
    if (q.x < x0 + 4 || q.x > x1 - 4 || q.y < y0 + 4 || q.y > y1 - 4) continue;
    const auto c = h.last.at(static_cast<int>(q.x), static_cast<int>(q.y) + 1);
    dark_there += std::max({c.r, c.g, c.b}) < 120;
    ++seen;
  }
  EXPECT_GT(seen, 120);
  EXPECT_GE(dark_there, seen * 3 / 4);  // 4 of 119 when the indices wrapped
  // Smeared triangles darken large parts of the plan; the real drawing is thin lines and small marks.
  long dark = 0, all = 0;
  for (int y = y0; y < y1; y += 2)
    for (int x = x0; x < x1; x += 2) {
      const auto c = h.last.at(x, y);
      dark += std::max({c.r, c.g, c.b}) < 100;
      ++all;
    }
  EXPECT_LT(static_cast<double>(dark) / all, 0.08) << "share of dark canvas pixels";
}

TEST(EditorUi, AutoPlaceShowsLandmarksAsTheyAreAddedThenAppliesThem) {
  UiHarness h;
  START_OR_SKIP(h);
  // The warehouse: 139 landmarks over some 0.3 s, so frames see the set grow (T4 now places in 20 ms).
  h.app->open(std::string(WAYMARK_SOURCE_DIR) + "/projects/warehouse-60x40.json");
  auto& s = h.app->state();
  h.frame();
  s.placement.prune = false;
  auto snap = std::make_shared<session::Snapshot>();
  snap->project = s.doc.project();
  ASSERT_TRUE(s.live.worker().start(std::make_shared<session::PlacementJob>(snap, s.placement), s.doc.revision()));
  size_t most = 0;
  int growing = 0;
  for (int i = 0; i < 20000 && (s.live.worker().job_running() || most == 0); ++i) {
    const size_t before = s.canvas.provisional.size();
    h.draw();
    if (s.canvas.provisional.size() > before) ++growing;
    most = std::max(most, s.canvas.provisional.size());
  }
  h.frame();
  EXPECT_GT(growing, 1) << "the canvas saw the set grow while the job ran";
  EXPECT_TRUE(s.canvas.provisional.empty()) << "cleared once the job ended";
  // The final report may land after the last frame that saw the job running: the applied set is no smaller.
  EXPECT_GE(s.doc.project().landmarks.size(), most);
}

TEST(EditorUi, RepairHereKeepsEveryMarkerAndAddsWhereTheEditBrokeTheGuarantee) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(std::string(WAYMARK_SOURCE_DIR) + "/projects/warehouse-60x40.json");
  auto& s = h.app->state();
  const auto before = s.doc.project().landmarks;
  s.doc.edit("New aisle", [](project::Project& p) { p.trajectories.push_back(test_support::new_aisle()); });
  h.frame();
  ASSERT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::done, 120.0));
  h.frame();
  ASSERT_TRUE(s.live.results() && s.live.results()->analysis);
  ASSERT_FALSE(s.live.results()->analysis->guarantee_holds());
  // What "Keep them and add" starts: the placement with every landmark kept (an extension).
  placement::Options o = s.placement;
  o.extend = true;
  auto snap = std::make_shared<session::Snapshot>();
  snap->project = s.doc.project();
  ASSERT_TRUE(s.live.worker().start(std::make_shared<session::PlacementJob>(snap, o), s.doc.revision()));
  for (int i = 0; i < 20000 && s.live.worker().job_running(); ++i) h.draw();
  h.frame();
  const auto& after = s.doc.project().landmarks;
  ASSERT_GT(after.size(), before.size());
  for (size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(after[i].id, before[i].id);
    EXPECT_EQ(after[i].position(), before[i].position());
  }
  h.frame();  // submits the applied revision
  ASSERT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::done, 120.0));
  h.frame();
  EXPECT_TRUE(s.live.results()->analysis->guarantee_holds());
}

// JobResult::revision: a landmark moved while auto-place runs keeps the user's position; the placement's
// additions still arrive.
TEST(EditorUi, AnEditDuringAutoPlaceSurvives) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(std::string(WAYMARK_SOURCE_DIR) + "/projects/warehouse-60x40.json");
  auto& s = h.app->state();
  h.frame();
  s.doc.edit("Keep half", [](project::Project& p) { p.landmarks.resize(p.landmarks.size() / 2); });
  h.frame();
  const auto before = s.doc.project().landmarks;
  placement::Options o = s.placement;
  o.extend = true;
  auto snap = std::make_shared<session::Snapshot>();
  snap->project = s.doc.project();
  ASSERT_TRUE(s.live.worker().start(std::make_shared<session::PlacementJob>(snap, o), s.doc.revision()));
  // The user drags L1 by 2 m while the job runs.
  s.doc.edit("Move landmark", [](project::Project& p) { p.landmarks[0].x += 2.0; });
  const double moved_x = s.doc.project().landmarks[0].x;
  for (int i = 0; i < 20000 && s.live.worker().job_running(); ++i) h.draw();
  h.frame();
  const auto& after = s.doc.project().landmarks;
  ASSERT_GT(after.size(), before.size()) << "the placement's additions arrived";
  EXPECT_EQ(after[0].id, before[0].id);
  EXPECT_EQ(after[0].x, moved_x) << "the edit made during auto-place survived";
  EXPECT_NE(s.status.text.find("merged with 1 edit"), std::string::npos) << s.status.text;
}

// An autosave that cannot write says so in the status bar (it used to keep the error to itself).
TEST(EditorUi, AFailingAutosaveIsShown) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  auto& s = h.app->state();
  s.autosave.emplace("/proc/waymark-cannot-write-here/recovery.json", 0.5);
  s.doc.edit("Move landmark", [](project::Project& p) { p.landmarks[0].x += 0.1; });
  for (int i = 0; i < 90; ++i) h.frame();
  EXPECT_TRUE(s.status.error);
  EXPECT_NE(s.status.text.find("autosave failed"), std::string::npos) << s.status.text;
}

// Issue 47 point 4: the menus were translucent (the light style's 0.98), so the canvas's text showed through.
TEST(EditorUi, MenusAndPopupsAreOpaque) {
  UiHarness h;
  START_OR_SKIP(h);
  h.with_io([](ImGuiIO&) {
    const ImGuiStyle& style = ImGui::GetStyle();
    EXPECT_EQ(style.Colors[ImGuiCol_PopupBg].w, 1.0f);
    EXPECT_EQ(style.Colors[ImGuiCol_MenuBarBg].w, 1.0f);
    EXPECT_EQ(style.Colors[ImGuiCol_WindowBg].w, 1.0f);
  });
}

// Issue 47 point 3: the verdict panel wrapped inside numbers ("a 0.502 > 0." / "500 m", "[0." / "9849]"). Its
// lines break at spaces only and keep each number with its unit.
TEST(EditorUi, VerdictLinesBreakAtSpacesAndKeepNumbersWithUnits) {
  const auto chars = [](std::string_view s) { return static_cast<float>(s.size()); };
  const std::string text = "a priori: fails at t 812 (31.20, 4.05): a 0.502 > 0.500 m; p_MC 0.9875 [0.9849, 0.9901]";
  for (float width = 8; width <= 60; width += 1) {
    const auto lines = panels::wrap_at_spaces(text, width, chars);
    std::string joined;
    for (const auto& l : lines) {
      joined += (joined.empty() ? "" : " ") + l;
      EXPECT_TRUE(l.size() <= width || l.find(' ') == std::string::npos || l == "0.500 m;") << "'" << l << "' at " << width;
      EXPECT_NE(l.front(), 'm') << "a unit never starts a line: '" << l << "'";
      EXPECT_NE(l.back(), '.') << "no number is cut at its point: '" << l << "'";
    }
    EXPECT_EQ(joined, text) << "nothing lost or reordered at width " << width;
  }
  const auto lines = panels::wrap_at_spaces(text, 30, chars);
  ASSERT_GE(lines.size(), 3u);
  EXPECT_NE(std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return l.find("0.500 m;") != std::string::npos; }),
            lines.end());
}

// Issue 47 point 2: "4 landmarks placed; the guarantee holds" stayed after every marker was deleted, and
// "opened ...json" for 13 minutes. A message goes with the revision it describes; a notice after a few seconds.
TEST(EditorUi, TheStatusGoesWithTheRevisionItDescribes) {
  UiHarness h;
  START_OR_SKIP(h);
  const std::string t5 = std::string(WAYMARK_SOURCE_DIR) + "/projects/t5-pick-place-range.json";
  h.app->open(t5);
  auto& s = h.app->state();
  h.frame();
  EXPECT_EQ(s.status.text, "opened " + t5);
  for (int i = 0; i < static_cast<int>(60 * (panels::notice_seconds + 1)); ++i) h.frame();
  EXPECT_TRUE(s.status.text.empty()) << "a notice goes after a few seconds: " << s.status.text;
  panels::notify(s, "4 landmarks placed; the guarantee holds");
  h.frame();
  EXPECT_FALSE(s.status.text.empty());
  s.doc.edit("Delete", [](project::Project& p) { p.landmarks.clear(); });
  h.frame();
  EXPECT_TRUE(s.status.text.empty()) << "it described the revision before the delete: " << s.status.text;
  panels::notify(s, "autosave failed: disk full", true);
  for (int i = 0; i < static_cast<int>(60 * (panels::notice_seconds + 1)); ++i) h.frame();
  EXPECT_EQ(s.status.text, "autosave failed: disk full") << "an error stays until the document changes";
}

// Issue 21: messages stayed across projects, and "autosaved" covered the optimizer's result.
TEST(EditorUi, MessagesBelongToTheirProjectAndAutosaveCoversNone) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  auto& s = h.app->state();
  h.frame();
  s.profile_error = "d_max must be positive";
  s.layout.error = "no layout";
  const auto dir = std::filesystem::temp_directory_path() / ("waymark_msg_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  s.autosave.emplace(dir / "recovery.json", 0.2);
  s.doc.edit("Optimize formation", [](project::Project& p) { p.landmarks[0].x += 0.1; });
  panels::notify(s, "optimized: trace 0.0123");  // as a job does: its edit, then its message
  for (int i = 0; i < 60; ++i) h.frame();
  ASSERT_TRUE(std::filesystem::exists(dir / "recovery.json")) << "the autosave ran";
  EXPECT_EQ(s.status.text, "optimized: trace 0.0123") << "an autosave does not cover it";
  h.app->open(t1);
  panels::notify(s, "opened again");
  h.frame();
  EXPECT_EQ(s.status.text, "opened again") << "a notice about the new project stays";
  EXPECT_TRUE(s.profile_error.empty());
  EXPECT_TRUE(s.layout.error.empty());
  h.app->open(t1);
  h.frame();
  // Opening names the file just opened (issue 21: it named the previous one after Open recent).
  EXPECT_EQ(s.status.text, "opened " + t1) << s.status.text;
  s.layout.error = "no layout";
  panels::notify(s, "optimized again");
  const std::string other = std::string(WAYMARK_SOURCE_DIR) + "/projects/t2-square-range.json";
  h.app->open(other);
  h.frame();
  EXPECT_EQ(s.status.text, "opened " + other);
  EXPECT_TRUE(s.layout.error.empty());
}

// A window manager may resize the window after the first frames: the fit follows until the user moves the view.
TEST(EditorUi, FitFollowsAResizeUntilTheViewIsMoved) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  auto& s = h.app->state();
  h.width = 800;
  h.height = 600;
  h.frame();
  h.frame();
  const double small = s.canvas.view.px_per_m;
  h.width = 1600;
  h.height = 1200;
  h.frame();
  EXPECT_GT(s.canvas.view.px_per_m, 1.5 * small) << "refitted to the larger canvas";
  const auto& l = h.app->layout();
  const ImVec2 mid(l.canvas_pos.x() + 0.5f * l.canvas_size.x(), l.canvas_pos.y() + 0.5f * l.canvas_size.y());
  h.with_io([&](ImGuiIO& io) {
    io.MouseDown[1] = false;
    io.MousePos = mid;
  });
  h.frame();
  h.with_io([&](ImGuiIO& io) { io.MouseDown[1] = true; });
  h.frame();
  h.with_io([&](ImGuiIO& io) { io.MousePos = ImVec2(mid.x + 40, mid.y + 20); });
  h.frame();
  h.with_io([&](ImGuiIO& io) { io.MouseDown[1] = false; });
  h.frame();
  const double panned = s.canvas.view.px_per_m;
  h.width = 1000;
  h.height = 800;
  h.frame();
  EXPECT_EQ(s.canvas.view.px_per_m, panned) << "a view the user moved stays where it is";
}

// While a pan drags the view, the canvas shows its last picture moved with the mouse and redraws once
// the button is let go: the landmark's pixels follow it in every frame.
TEST(EditorUi, PanMovesThePictureAndRedrawsWhenItSettles) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  auto& s = h.app->state();
  h.frame();
  ASSERT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::done, 60.0));
  h.frame();
  const auto& l = h.app->layout();
  const ImVec2 start(l.canvas_pos.x() + 0.5f * l.canvas_size.x(), l.canvas_pos.y() + 0.5f * l.canvas_size.y());
  h.with_io([&](ImGuiIO& io) { io.MousePos = start; });
  h.frame();
  h.with_io([&](ImGuiIO& io) { io.MouseDown[1] = true; });
  h.frame();
  const auto renders = s.canvas.cache->renders();
  const Eigen::Vector2d lm = s.doc.project().landmarks[0].position();
  for (int step = 1; step <= 5; ++step) {
    h.with_io([&](ImGuiIO& io) { io.MousePos = ImVec2(start.x + 12.0f * step, start.y + 7.0f * step); });
    h.frame();
    const ImVec2 q = h.screen(lm);  // where the landmark is in the moved view
    const auto c = h.last.at(static_cast<int>(q.x), static_cast<int>(q.y) + 2);
    EXPECT_LT(std::max({c.r, c.g, c.b}), 90) << "step " << step << ": the landmark's dark triangle moved with the view";
  }
  EXPECT_EQ(s.canvas.cache->renders(), renders) << "no redraw while the view moves";
  h.with_io([&](ImGuiIO& io) { io.MouseDown[1] = false; });
  h.frame();
  h.frame();
  EXPECT_EQ(s.canvas.cache->renders(), renders + 1) << "one redraw once it settled";
}

TEST(EditorUi, FormationRobotDragKeepsDMinAndUpdatesPinf) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(std::string(WAYMARK_SOURCE_DIR) + "/projects/formation-n3.json");
  auto& s = h.app->state();
  h.frame();
  ASSERT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::formation, 30.0));
  h.frame();
  const double trace0 = s.live.results()->formation->trace;
  s.canvas.tool = canvas::Tool::robot;
  const auto f = *s.doc.project().formation;
  h.drag(f.team.robots[1].position, f.team.robots[2].position);  // onto robot 3
  const auto g = *s.doc.project().formation;
  EXPECT_GE((g.team.robots[1].position - g.team.robots[2].position).norm(), g.team.d_min * 0.999);
  ASSERT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::formation, 30.0));
  h.frame();
  EXPECT_EQ(s.live.results()->revision, s.doc.revision());
  EXPECT_NE(s.live.results()->formation->trace, trace0);
}

// Issue 21: the verdict panel is on screen whatever is selected, and its "show" button, pressed through
// the event path, brings the canvas to where the guarantee first fails and selects that route.
TEST(EditorUi, TheVerdictPanelShowsWhereTheGuaranteeFails) {
  UiHarness h;
  START_OR_SKIP(h);
  auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t2-square-range.json").project;
  p.landmarks.resize(2);
  const auto file = std::filesystem::temp_directory_path() / ("verdict_" + std::to_string(::getpid()) + ".json");
  project::save_project(p, file);
  h.app->open(file);
  h.frame();
  auto& s = h.app->state();
  ASSERT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::done, 60.0));
  h.frame();
  h.frame();
  ASSERT_TRUE(s.live.results() && s.live.results()->analysis);
  const auto& ta = s.live.results()->analysis->trajectories[0];
  ASSERT_FALSE(ta.guarantee_holds());
  ASSERT_FALSE(h.items["verdict"].empty()) << "a failing route has its show button";
  h.press(h.items["verdict"].front());  // the overall row's: the first failing route
  const Eigen::Vector2d fail = ta.trajectory.x[ta.first_failure()].head<2>();
  EXPECT_LT((s.canvas.view.centre - fail).norm(), 1e-9);
  EXPECT_EQ(s.doc.selection.kind, document::Selection::Kind::trajectory);
  std::filesystem::remove(file);
}

// T1 analysed, then a stray click with the Trajectory tool, and the Select tool again: returns how many
// routes there were before the click.
size_t leave_a_one_point_route(UiHarness& h) {
  h.app->open(t1);
  h.frame();
  auto& s = h.app->state();
  EXPECT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::done, 60.0));
  const size_t before = s.doc.project().trajectories.size();
  s.canvas.tool = canvas::Tool::trajectory;
  h.click({1.0, 1.0});
  EXPECT_EQ(s.doc.project().trajectories.size(), before + 1);
  s.canvas.tool = canvas::Tool::select;
  s.canvas.active_trajectory = -1;
  h.frame();
  return before;
}

// Issue 21: a stray click with the Trajectory tool leaves a one-point route; the other route keeps its
// analysis, the broken one is flagged in the verdict panel, and its "delete" button removes it.
TEST(EditorUi, AStrayClickNeverStopsTheAnalysisAndIsDeletedInOneClick) {
  UiHarness h;
  START_OR_SKIP(h);
  auto& s = h.app->state();
  const size_t before = leave_a_one_point_route(h);
  ASSERT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::analysing, 60.0) ||
              s.live.worker().wait_for(s.doc.revision(), session::Stage::done, 60.0));
  for (int i = 0; i < 200 && !(s.live.results() && s.live.results()->revision == s.doc.revision()); ++i) h.draw();
  ASSERT_TRUE(s.live.results() && s.live.results()->analysis) << (s.live.results() ? s.live.results()->analysis_error : "no results");
  EXPECT_TRUE(s.live.results()->analysis_error.empty()) << s.live.results()->analysis_error;
  ASSERT_EQ(s.live.results()->analysis->trajectories.size(), before + 1);
  EXPECT_TRUE(s.live.results()->analysis->trajectories.front().broken.empty()) << "the good route is analysed";
  EXPECT_FALSE(s.live.results()->analysis->trajectories.back().broken.empty());
  h.frame();
  // The broken route's buttons: "show", then "delete" (the last one the panel drew).
  ASSERT_GE(h.items["verdict"].size(), 2u);
  h.press(h.items["verdict"].back());
  EXPECT_EQ(s.doc.project().trajectories.size(), before);
  EXPECT_EQ(s.doc.undo_name(), "Delete broken route");
}

// Issue 21: the other one-click fix: "finish" goes on drawing the half-drawn route, and the next click
// makes it a route that is analysed.
TEST(EditorUi, AHalfDrawnRouteIsFinishedInOneClick) {
  UiHarness h;
  START_OR_SKIP(h);
  auto& s = h.app->state();
  const size_t before = leave_a_one_point_route(h);
  h.wait_for_analysis();
  ASSERT_TRUE(s.live.results() && s.live.results()->analysis);
  ASSERT_FALSE(s.live.results()->analysis->trajectories.back().broken.empty());
  h.frame();
  ASSERT_GE(h.items["verdict"].size(), 3u);     // show, finish, delete
  s.canvas.polygon = {{5, 5}, {6, 5}, {6, 6}};  // a forbidden zone half drawn with another tool
  const size_t zones = s.doc.project().mounting.forbidden.size();
  h.press(h.items["verdict"][h.items["verdict"].size() - 2]);
  EXPECT_EQ(s.canvas.tool, canvas::Tool::trajectory);
  EXPECT_TRUE(s.canvas.polygon.empty()) << "the other tool's half-drawn shape goes, as on a tool change";
  h.click({4.0, 1.0});
  EXPECT_EQ(s.doc.project().mounting.forbidden.size(), zones);
  ASSERT_EQ(s.doc.project().trajectories.size(), before + 1) << "the click went to the half-drawn route";
  EXPECT_EQ(s.doc.project().trajectories.back().waypoints.size(), 2u);
  h.wait_for_analysis();
  ASSERT_TRUE(s.live.results() && s.live.results()->analysis && s.live.results()->revision == s.doc.revision());
  EXPECT_TRUE(s.live.results()->analysis->trajectories.back().broken.empty())
      << s.live.results()->analysis->trajectories.back().broken;
}

// Issue 21: a route drawn with the tool is driven along what was drawn: a rectangle's corners rounded
// inside at the turn-rate limit (0.211 m from each corner, within the 0.25 m tolerance), a dwell waypoint stood on
// exactly, and a hairpin between aisles 0.6 m apart kept between them.
TEST(EditorUi, ADrawnRouteIsDrivenAlongTheDrawing) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  h.frame();
  auto& s = h.app->state();
  const size_t before = s.doc.project().trajectories.size();
  s.canvas.tool = canvas::Tool::trajectory;
  for (const Eigen::Vector2d& w : {Eigen::Vector2d(1.0, 1.0), {6.0, 1.0}, {6.0, 4.0}, {6.6, 4.0}, {6.6, 1.5}})
    h.click(w);
  s.canvas.tool = canvas::Tool::select;
  h.frame();
  ASSERT_EQ(s.doc.project().trajectories.size(), before + 1);
  const auto drawn = s.doc.project().trajectories.back();
  ASSERT_EQ(drawn.waypoints.size(), 5u);
  h.wait_for_analysis();
  ASSERT_TRUE(s.live.results() && s.live.results()->analysis && s.live.results()->revision == s.doc.revision());
  const auto& tr = s.live.results()->analysis->trajectories.back().trajectory;
  EXPECT_EQ(tr.tolerance, 0.25);
  // 16 cruise steps round a right angle: r = 0.05 / (2 sin(pi / 64)), r (sqrt 2 - 1) = 0.211 m from the corner
  // (the clicked corners are right angles to a pixel).
  EXPECT_NEAR(tr.max_deviation, 0.05 / (2.0 * std::sin(M_PI / 64.0)) * (std::sqrt(2.0) - 1.0), 2e-3)
      << "the rectangle's corners set it";
  double worst = 0.0;
  for (const auto& x : tr.x) {
    double d = INFINITY;
    for (size_t i = 0; i + 1 < drawn.waypoints.size(); ++i)
      d = std::min(d, model::distance_to_segment(x.head<2>(), drawn.waypoints[i].p, drawn.waypoints[i + 1].p));
    worst = std::max(worst, d);
    EXPECT_LT(x[0], 6.6 + 1e-9) << "never past the second aisle";
  }
  EXPECT_LE(worst, 0.25);
  EXPECT_LE((tr.x.back().head<2>() - drawn.waypoints.back().p).norm(), 1e-9);
  // A dwell on the second corner: the robot stands on the waypoint itself.
  const int ti = static_cast<int>(before);
  s.doc.edit("Dwell", [&](project::Project& p) { p.trajectories[ti].waypoints[1].dwell = 2.0; });
  h.frame();
  h.wait_for_analysis();
  ASSERT_TRUE(s.live.results() && s.live.results()->analysis && s.live.results()->revision == s.doc.revision());
  const auto& dwelt = s.live.results()->analysis->trajectories.back().trajectory;
  int still = 0;
  for (int t = 1; t <= dwelt.T(); ++t)
    if (dwelt.u[t][0] == 0.0 && dwelt.u[t][1] == 0.0) {
      ++still;
      EXPECT_LE((dwelt.x[t].head<2>() - drawn.waypoints[1].p).norm(), 1e-9);
    }
  EXPECT_EQ(still, 20);
}

// Issue 21: a formation opens large enough to arrange, fitted to its robots; leaving formation mode leaves
// no tool active that the tool list no longer shows.
TEST(EditorUi, AFormationOpensOnItsRobotsAndItsToolGoesWithIt) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(std::string(WAYMARK_SOURCE_DIR) + "/projects/formation-n5.json");
  for (int i = 0; i < 5; ++i) h.frame();
  auto& s = h.app->state();
  ASSERT_TRUE(s.doc.project().formation);
  // Every robot on the canvas, and the team spans a good part of it (it used to open as a speck).
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& r : s.doc.project().formation->team.robots) {
    const auto q = s.canvas.view.to_pixel(r.position);
    EXPECT_TRUE(q.x() >= 0 && q.y() >= 0 && q.x() <= s.canvas.view.width && q.y() <= s.canvas.view.height);
    x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
  }
  EXPECT_GT(std::max((x1 - x0) / s.canvas.view.width, (y1 - y0) / s.canvas.view.height), 0.3);
  s.canvas.tool = canvas::Tool::robot;
  h.app->open(t1);
  h.frame();
  EXPECT_EQ(s.canvas.tool, canvas::Tool::select);
}

// A message longer than the status bar stops short of the cursor's readout (issue 33 point 7): no pixel
// of the message's red is inside the readout's box.
TEST(EditorUi, ALongMessageNeverCoversTheCursorReadout) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  auto& s = h.app->state();
  std::string message = "import failed:";
  while (message.size() < 600) message += " the floor plan's layer could not be read";
  s.status.text = message;
  s.status.error = true;
  h.frame();
  h.mouse(h.screen({5.0, 5.0}), false);  // the cursor over the canvas
  h.frame();
  ASSERT_FALSE(h.items["cursor readout"].empty());
  const auto r = h.items["cursor readout"].back();
  int red = 0, dark = 0;
  for (int y = static_cast<int>(r[1]); y < static_cast<int>(r[3]); ++y)
    for (int x = static_cast<int>(r[0]) - 8; x < static_cast<int>(r[2]); ++x) {
      const auto c = h.last.at(x, y);
      red += c.r > 150 && c.g < 110 && c.b < 110;
      dark += c.r < 90 && c.g < 90 && c.b < 90;
    }
  EXPECT_EQ(red, 0) << "the message runs into the readout";
  EXPECT_GT(dark, 20) << "the readout is drawn";
}

// Issue 47 point 4: in the trace(P_k) plot "0.00756" ran into the frame, over its unit "m^2": the frame
// starts after the widest y tick.
TEST(Plots, AYTickNeverRunsIntoTheFrame) {
  UiHarness h;
  START_OR_SKIP(h);
  h.frame();
  h.with_io([](ImGuiIO&) {
    for (const auto& [y0, y1, text] : {std::tuple{0.0, 0.00756, "0.00756"}, std::tuple{0.0, 1.0, "1"},
                                       std::tuple{-0.00123, 0.5, "-0.00123"}})
      EXPECT_GE(panels::y_axis_margin(y0, y1), ImGui::CalcTextSize(text).x + 6) << text;
  });
}

// The 60 m x 40 m warehouse zoomed in so that its markers fill the canvas, its corner included.
panels::EditorState& open_warehouse_zoomed(UiHarness& h) {
  h.app->open(std::string(WAYMARK_SOURCE_DIR) + "/projects/warehouse-60x40.json");
  h.frame();
  h.frame();
  auto& s = h.app->state();
  s.canvas.view.px_per_m *= 4.0;
  s.canvas.view.centre = {30.0, 8.0};
  s.canvas.fitted = false;
  h.frame();
  h.frame();
  return s;
}

// Issue 47 point 4: the canvas's readouts (the cursor's position, "N labels left out") were drawn over marker
// labels and axis numbers; their corner is kept clear by the label placer.
TEST(CanvasLabels, NoLabelUnderTheReadouts) {
  UiHarness h;
  START_OR_SKIP(h);
  auto& s = open_warehouse_zoomed(h);
  std::vector<Eigen::Vector4d> corner;
  h.with_io([&](ImGuiIO&) { corner = canvas::readout_corner(s.canvas.view, s.canvas_settings.ui_scale); });
  int texts = 0;
  for (const auto& layer : s.canvas.scene.current.layers)
    for (const auto& it : layer.items)
      if (const auto* t = std::get_if<scene::Text>(&it); t && !t->text.empty()) {
        if (layer.id == scene::LayerId::legend || layer.id == scene::LayerId::title ||
            layer.id == scene::LayerId::scale_bar)
          continue;
        ++texts;
        const auto b = scene::estimated_text_box(*t, s.canvas.view);
        for (const auto& r : corner)
          EXPECT_FALSE(b[2] > r[0] && b[0] < r[2] && b[3] > r[1] && b[1] < r[3])
              << "\"" << t->text << "\" lies under the readouts";
      }
  EXPECT_GT(texts, 20);
}

// Issue 47 point 4: the selection's ring was drawn over the selected marker's own label (392 on the distribution
// centre). No pixel of the ring's orange lies inside the label's box, and the label's ink is there.
TEST(CanvasLabels, TheSelectionRingLeavesTheMarkersLabelReadable) {
  UiHarness h;
  START_OR_SKIP(h);
  auto& s = open_warehouse_zoomed(h);
  const auto& marks = s.doc.project().landmarks;
  int chosen = -1;
  Eigen::Vector4d box;
  for (const auto& layer : s.canvas.scene.current.layers)
    if (layer.id == scene::LayerId::landmarks)
      for (const auto& it : layer.items)
        if (const auto* t = std::get_if<scene::Text>(&it); t && chosen < 0 && t->space == scene::Space::world)
          for (int i = 0; i < static_cast<int>(marks.size()); ++i)
            if (marks[i].position() == t->position) {
              const auto b = scene::estimated_text_box(*t, s.canvas.view);
              if (b[0] < 40 || b[1] < 40 || b[2] > s.canvas.view.width - 40 || b[3] > s.canvas.view.height - 40) break;
              // One whose box meets the ring's band, 10 to 12 px from the marker at this scale.
              const Eigen::Vector2d m = s.canvas.view.to_pixel(t->position);
              const double ui = s.canvas_settings.ui_scale;
              const double nx = std::clamp(m.x(), b[0], b[2]), ny = std::clamp(m.y(), b[1], b[3]);
              const double fx = std::max(std::abs(m.x() - b[0]), std::abs(m.x() - b[2]));
              const double fy = std::max(std::abs(m.y() - b[1]), std::abs(m.y() - b[3]));
              if (std::hypot(nx - m.x(), ny - m.y()) < 12.0 * ui && std::hypot(fx, fy) > 10.0 * ui) chosen = i, box = b;
              break;
            }
  ASSERT_GE(chosen, 0) << "a labelled marker inside the canvas whose label the ring would cross";
  s.doc.selection = document::Selection::of(document::Selection::Kind::landmark, chosen);
  h.frame();
  const Eigen::Vector2d at = marks[chosen].position();
  const ImVec2 q = h.screen(at);
  const Eigen::Vector2d p = s.canvas.view.to_pixel(at);
  const double ox = q.x - p.x(), oy = q.y - p.y();
  int orange = 0, ink = 0;
  for (int y = static_cast<int>(std::ceil(box[1] + oy)); y < static_cast<int>(box[3] + oy); ++y)
    for (int x = static_cast<int>(std::ceil(box[0] + ox)); x < static_cast<int>(box[2] + ox); ++x) {
      const auto c = h.last.at(x, y);
      orange += c.r > 200 && c.g > 90 && c.g < 190 && c.b < 80;
      ink += c.r < 110 && c.g < 110 && c.b < 110;
    }
  EXPECT_EQ(orange, 0) << "the ring crosses marker " << marks[chosen].id << "'s label";
  EXPECT_GT(ink, 5) << "the label is drawn";
}

}  // namespace
}  // namespace waymark::testing
