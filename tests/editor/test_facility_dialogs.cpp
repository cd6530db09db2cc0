// The editor's facility dialogs (issue 8): a floor plan imported in the background and applied as one undo
// step, a failed import that leaves the project as it was, and every export written from the editor.
#include <GLFW/glfw3.h>  // key codes
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <stb_image_write.h>

#include "core/exports/export_plan.hpp"
#include "core/imports/floorplan_files.hpp"
#include "tests/editor/ui_harness.hpp"
#include "ui/panels/panels.hpp"

namespace waymark::testing {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("waymark_facility_ui_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// One DXF LINE on `layer`.
std::string dxf_line(const char* layer, int x0, int y0, int x1, int y1) {
  std::ostringstream o;
  o << "0\nLINE\n8\n"
    << layer << "\n10\n"
    << x0 << "\n20\n"
    << y0 << "\n30\n0\n11\n"
    << x1 << "\n21\n"
    << y1 << "\n31\n0\n";
  return o.str();
}

// A 12 m x 6 m hall in millimetres, as four DXF LINEs.
fs::path hall_dxf() {
  const fs::path p = scratch("hall.dxf");
  std::ofstream(p) << "0\nSECTION\n2\nENTITIES\n"
                   << dxf_line("WALLS", 0, 0, 12000, 0) << dxf_line("WALLS", 12000, 0, 12000, 6000)
                   << dxf_line("WALLS", 12000, 6000, 0, 6000) << dxf_line("WALLS", 0, 6000, 0, 0)
                   << "0\nENDSEC\n0\nEOF\n";
  return p;
}

template <class Done>
void frames_until(UiHarness& h, Done done) {
  for (int i = 0; i < 3000 && !done(); ++i) h.draw();
}

// The hall imported through the dialog's own start, in millimetres; frames run until it is done.
void import_hall(UiHarness& h) {
  auto& s = h.app->state();
  s.floorplan.open = true;
  std::snprintf(s.floorplan.path, sizeof s.floorplan.path, "%s", hall_dxf().c_str());
  s.floorplan.units = 1;  // mm
  panels::start_floorplan_import(s);
  frames_until(h, [&] { return !s.floorplan.running; });
}

// T1 opened and drawn once, with the hall imported as its floor plan.
panels::EditorState& t1_with_hall(UiHarness& h) {
  h.app->open(t1);
  h.frame();
  import_hall(h);
  return h.app->state();
}

TEST(FacilityDialogs, FloorPlanImportRunsInTheBackgroundAndIsOneUndoStep) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  h.frame();
  auto& s = h.app->state();
  const auto before = s.doc.project().floorplan;
  import_hall(h);
  ASSERT_TRUE(s.floorplan.error.empty()) << s.floorplan.error;
  ASSERT_TRUE(s.doc.project().floorplan);
  const auto layer = *s.doc.project().floorplan;
  ASSERT_GT(layer.outline_count(), 0u);
  double xmax = 0, ymax = 0;
  for (const auto& o : layer.all_outlines())
    for (const auto& p : o) xmax = std::max(xmax, p.x()), ymax = std::max(ymax, p.y());
  EXPECT_NEAR(xmax, 12.0, 1e-6) << "millimetres became metres";
  EXPECT_NEAR(ymax, 6.0, 1e-6);
  EXPECT_FALSE(s.floorplan.open) << "the dialog closes on success";
  s.doc.undo();
  EXPECT_EQ(s.doc.project().floorplan, before) << "one undo step takes it out again";
}

// Issue 33 point 8: a second floor plan asks whether to add its layers or replace the first; nothing
// changes before the answer.
TEST(FacilityDialogs, ASecondFloorPlanAsksToAddOrReplace) {
  UiHarness h;
  START_OR_SKIP(h);
  auto& s = t1_with_hall(h);
  ASSERT_TRUE(s.doc.project().floorplan);
  const auto first = *s.doc.project().floorplan;
  const size_t depth = s.doc.undo_depth();
  import_hall(h);  // the same drawing again, as a second plan
  h.frame();
  ASSERT_TRUE(s.floorplan.pending) << "held for the question";
  EXPECT_EQ(*s.doc.project().floorplan, first) << "nothing changed before the answer";
  ASSERT_FALSE(h.items["floorplan add"].empty());
  h.press(h.items["floorplan add"].front());
  EXPECT_FALSE(s.floorplan.pending);
  const auto& both = *s.doc.project().floorplan;
  EXPECT_EQ(both.path, first.path) << "the first plan's file stays";
  ASSERT_EQ(both.layers.size(), 2 * first.layers.size());
  EXPECT_EQ(both.layers.back().name, "hall.dxf: " + first.layers.back().name);
  EXPECT_EQ(both.layers.back().outlines, first.layers.back().outlines);
  EXPECT_EQ(s.doc.undo_name(), "Add floor plan layers");
  EXPECT_EQ(s.doc.undo_depth(), depth + 1);
  // Replace: the second plan alone.
  import_hall(h);
  h.frame();
  ASSERT_FALSE(h.items["floorplan replace"].empty());
  h.press(h.items["floorplan replace"].front());
  EXPECT_EQ(s.doc.project().floorplan->layers.size(), first.layers.size());
}

// Issue 21: the imported plan is moved, turned and scaled on the canvas with the Floor plan tool, each drag
// one undo step, Escape during a drag putting it back.
TEST(FacilityDialogs, TheFloorPlanIsMovedTurnedAndScaledOnTheCanvas) {
  UiHarness h;
  START_OR_SKIP(h);
  auto& s = t1_with_hall(h);
  ASSERT_TRUE(s.floorplan.error.empty()) << s.floorplan.error;
  auto box = [&] {
    const auto layer = *s.doc.project().floorplan;
    Eigen::AlignedBox2d b;
    for (const auto& o : layer.all_outlines())
      for (const auto& q : o) b.extend(q);
    return std::pair{b, layer.transform};
  };
  h.frame();
  const double px = 2.0 / s.canvas.view.px_per_m;  // two pixels
  s.canvas.tool = canvas::Tool::floorplan;
  h.frame();
  h.drag({6.0, 3.0}, {8.0, 4.0});
  auto [moved, tm] = box();
  EXPECT_NEAR(moved.min().x(), 2.0, px);
  EXPECT_NEAR(moved.min().y(), 1.0, px);
  EXPECT_NEAR(moved.max().x(), 14.0, px);
  EXPECT_NEAR(tm.rotation_deg, 0.0, 1e-12);
  EXPECT_EQ(s.doc.undo_name(), "Place floor plan");
  // Shift: a quarter turn about the plan's centre (8, 4).
  h.with_io([](ImGuiIO& io) { io.KeyShift = true; });
  h.drag({11.0, 4.0}, {8.0, 7.0}, 12);
  h.with_io([](ImGuiIO& io) { io.KeyShift = false; });
  auto [turned, tt] = box();
  EXPECT_NEAR(tt.rotation_deg, 90.0, 1.0);
  EXPECT_NEAR(turned.min().x(), 5.0, 0.15);
  EXPECT_NEAR(turned.max().y(), 10.0, 0.15);
  EXPECT_NEAR((turned.center() - moved.center()).norm(), 0.0, 1e-3) << "turned about its centre";
  // Ctrl: twice the size about the centre.
  h.with_io([](ImGuiIO& io) { io.KeyCtrl = true; });
  h.drag({9.0, 4.0}, {10.0, 4.0});
  h.with_io([](ImGuiIO& io) { io.KeyCtrl = false; });
  auto [scaled, ts] = box();
  const Eigen::Vector2d c = turned.center();
  const double factor = (Eigen::Vector2d(10.0, 4.0) - c).norm() / (Eigen::Vector2d(9.0, 4.0) - c).norm();
  EXPECT_NEAR(ts.scale / tt.scale, factor, 0.03);                                   // about 2, as far as pixels allow
  EXPECT_NEAR(scaled.sizes().y(), turned.sizes().y() * ts.scale / tt.scale, 1e-3);  // outlines keep 0.1 mm
  EXPECT_NEAR((scaled.center() - c).norm(), 0.0, 1e-3);
  // Escape during a drag puts the plan back where the drag found it; one undo step per drag before it.
  h.mouse(h.screen({8.0, 4.0}), false);
  h.mouse(h.screen({8.0, 4.0}), true);
  h.mouse(h.screen({12.0, 9.0}), true);
  h.with_io([](ImGuiIO& io) { io.KeysDown[GLFW_KEY_ESCAPE] = true; });
  h.frame();
  h.with_io([](ImGuiIO& io) { io.KeysDown[GLFW_KEY_ESCAPE] = false; });
  h.mouse(h.screen({12.0, 9.0}), false);
  EXPECT_NEAR(box().second.origin.x(), ts.origin.x(), 1e-9);
  ASSERT_TRUE(s.doc.undo());
  EXPECT_NEAR(box().second.scale, tt.scale, 1e-12);
  ASSERT_TRUE(s.doc.undo());
  EXPECT_NEAR(box().second.rotation_deg, 0.0, 1e-12);
  ASSERT_TRUE(s.doc.undo());
  EXPECT_NEAR(box().first.min().x(), 0.0, 1e-9);
  // A scale drag through the centre and back maps the outlines found at the press on every frame: nothing
  // is lost on the way (0.1 mm rounding never adds up, a tiny plan on the way grows back whole).
  const auto [plan, tp] = box();
  const Eigen::Vector2d c0 = plan.center();
  h.with_io([](ImGuiIO& io) { io.KeyCtrl = true; });
  h.mouse(h.screen(c0 + Eigen::Vector2d(2.0, 0.0)), false);
  h.mouse(h.screen(c0 + Eigen::Vector2d(2.0, 0.0)), true);
  for (double d : {1.0, 0.1, 0.02, 0.5, 2.0}) h.mouse(h.screen(c0 + Eigen::Vector2d(d, 0.0)), true);
  h.mouse(h.screen(c0 + Eigen::Vector2d(2.0, 0.0)), false);
  h.with_io([](ImGuiIO& io) { io.KeyCtrl = false; });
  const auto [back, tb] = box();
  EXPECT_NEAR(tb.scale, tp.scale, 1e-12);
  EXPECT_NEAR((back.min() - plan.min()).norm(), 0.0, 1e-3);
  EXPECT_NEAR((back.max() - plan.max()).norm(), 0.0, 1e-3);
}

// Issue 17: the import dialog lists a DXF's layers with their entity counts; the import reads those ticked.
TEST(FacilityDialogs, TheDxfLayersAreListedWithCountsAndChosen) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  h.frame();
  auto& s = h.app->state();
  const fs::path f = scratch("two-layers.dxf");
  std::ofstream(f) << "0\nSECTION\n2\nHEADER\n9\n$INSUNITS\n70\n4\n0\nENDSEC\n0\nSECTION\n2\nENTITIES\n"
                   << dxf_line("WALLS", 0, 0, 12000, 0) << dxf_line("WALLS", 12000, 0, 12000, 6000)
                   << dxf_line("FURNITURE", 3000, 3000, 4000, 3000) << "0\nENDSEC\n0\nEOF\n";
  s.floorplan.open = true;
  std::snprintf(s.floorplan.path, sizeof s.floorplan.path, "%s", f.c_str());
  frames_until(h, [&] { return !s.floorplan.layer_counts.empty(); });
  EXPECT_EQ(s.floorplan.layer_counts, (std::map<std::string, int>{{"FURNITURE", 1}, {"WALLS", 2}}));
  EXPECT_TRUE(s.floorplan.layer_on["FURNITURE"] && s.floorplan.layer_on["WALLS"]) << "all ticked at first";
  s.floorplan.layer_on["FURNITURE"] = false;
  panels::start_floorplan_import(s);
  frames_until(h, [&] { return !s.floorplan.running; });
  ASSERT_TRUE(s.floorplan.error.empty()) << s.floorplan.error;
  const auto layer = *s.doc.project().floorplan;
  EXPECT_EQ(layer.layer_names(), std::vector<std::string>{"WALLS"});
  EXPECT_EQ(layer.units, "mm") << "auto units follow $INSUNITS";
  for (const auto& o : layer.all_outlines())
    for (const auto& q : o) EXPECT_FALSE(std::abs(q.y() - 3.0) < 1e-9) << "the FURNITURE line at y 3 m is out";
}

// Issue 21: a PNG plan is placed by clicking its two points on a preview, through the event path.
TEST(FacilityDialogs, APngPlanIsPlacedByClickingTwoPointsOnItsPreview) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  h.frame();
  auto& s = h.app->state();
  const fs::path png = scratch("plan.png");
  const int w = 400, hgt = 200;
  std::vector<unsigned char> px(static_cast<size_t>(w) * hgt * 4, 255);
  ASSERT_TRUE(stbi_write_png(png.c_str(), w, hgt, 4, px.data(), w * 4));
  s.floorplan.open = true;
  std::snprintf(s.floorplan.path, sizeof s.floorplan.path, "%s", png.c_str());
  // The image decodes in the background: wait for it by the clock, not by a frame count (a loaded machine).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (h.items["floorplan preview"].empty() && std::chrono::steady_clock::now() < deadline) {
    h.draw();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  h.draw();  // one more frame at the final layout before clicking
  ASSERT_FALSE(h.items["floorplan preview"].empty()) << "the preview is drawn";
  const auto r = h.items["floorplan preview"].front();
  ASSERT_GT(r[2], r[0]) << "the preview is drawn";
  const float k = (r[2] - r[0]) / w;
  auto click = [&](float x, float y) {
    const ImVec2 at{r[0] + x * k, r[1] + y * k};
    h.mouse(at, false);
    h.mouse(at, true);
    h.mouse(at, false);
  };
  click(50, 100);   // pixel 1
  click(350, 100);  // pixel 2: 300 px apart
  EXPECT_NEAR(s.floorplan.pixels[0], 50, 1.0 / k + 1e-6);
  EXPECT_NEAR(s.floorplan.pixels[1], 100, 1.0 / k + 1e-6);
  EXPECT_NEAR(s.floorplan.pixels[2], 350, 1.0 / k + 1e-6);
  EXPECT_NEAR(s.floorplan.pixels[3], 100, 1.0 / k + 1e-6);
  s.floorplan.distance_m = 15.0;
  panels::start_floorplan_import(s);
  frames_until(h, [&] { return !s.floorplan.running; });
  ASSERT_TRUE(s.floorplan.error.empty()) << s.floorplan.error;
  const auto layer = *s.doc.project().floorplan;
  ASSERT_TRUE(layer.raster);
  // 15 m over the 300 px clicked: 0.05 m a pixel, whatever the preview's own scale.
  const double mpp = 15.0 / (layer.raster->p2 - layer.raster->p1).norm();
  EXPECT_NEAR(mpp, 0.05, 0.05 * 2.0 / (300 * k));
}

TEST(FacilityDialogs, FailedImportLeavesTheProjectAsItWas) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  h.frame();
  auto& s = h.app->state();
  const auto revision = s.doc.revision();
  s.floorplan.open = true;
  const fs::path missing = scratch("no-such-plan.dxf");
  std::snprintf(s.floorplan.path, sizeof s.floorplan.path, "%s", missing.c_str());
  panels::start_floorplan_import(s);
  frames_until(h, [&] { return !s.floorplan.running; });
  EXPECT_NE(s.floorplan.error.find("no-such-plan.dxf"), std::string::npos) << s.floorplan.error;
  EXPECT_EQ(s.doc.revision(), revision) << "nothing changed";
  EXPECT_TRUE(s.floorplan.open) << "the dialog stays with the message";
}

TEST(FacilityDialogs, EveryFormatExportsFromTheEditor) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  h.frame();
  auto& s = h.app->state();
  // Every format of io's table, then the configuration; the localizers' maps with the family chosen
  // automatically (AprilTag for apriltag_ros) and the tag size given by the project.
  std::vector<std::string> names;
  for (const auto& f : exports::export_formats) names.push_back(f.name);
  names.push_back("config");
  s.doc.edit("tag size", [](project::Project& p) { p.robot.marker_size = 0.16; });
  for (int f = 0; f < static_cast<int>(names.size()); ++f) {
    const fs::path out = scratch(std::string("plan.") + names[f]);
    s.exporter.open = true;
    s.exporter.format = f;
    std::snprintf(s.exporter.path, sizeof s.exporter.path, "%s", out.c_str());
    panels::start_export(s);
    frames_until(h, [&] { return !s.exporter.running; });
    EXPECT_TRUE(s.exporter.error.empty()) << names[f] << ": " << s.exporter.error;
    ASSERT_TRUE(fs::exists(out)) << names[f];
    EXPECT_GT(fs::file_size(out), 100u) << names[f];
  }
  // The CSV lists every landmark of the project, one row each after the header.
  std::ifstream csv(scratch("plan.csv"));
  std::string line;
  int rows = -1;
  while (std::getline(csv, line))
    if (!line.empty() && line[0] != '#') ++rows;
  EXPECT_EQ(rows, static_cast<int>(s.doc.project().landmarks.size()));
}

// Issue 21: the plan exported from the editor said "p_MC: not computed" right after the editor showed it.
TEST(FacilityDialogs, TheMonteCarloResultOnScreenGoesIntoTheExport) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  auto& s = h.app->state();
  h.frame();  // submits the document to the worker
  ASSERT_TRUE(s.live.worker().wait_for(s.doc.revision(), session::Stage::done, 120.0));
  for (int i = 0; i < 3; ++i) h.frame();
  ASSERT_TRUE(s.live.results() && s.live.results()->montecarlo);
  const fs::path out = scratch("with-mc.config.json");
  s.exporter.open = true;
  s.exporter.format = static_cast<int>(std::size(exports::export_formats));  // the configuration, after io's formats
  std::snprintf(s.exporter.path, sizeof s.exporter.path, "%s", out.c_str());
  panels::start_export(s);
  frames_until(h, [&] { return !s.exporter.running; });
  ASSERT_TRUE(s.exporter.error.empty()) << s.exporter.error;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  ASSERT_TRUE(j["montecarlo"].is_object()) << j["montecarlo"].dump();
  EXPECT_DOUBLE_EQ(j["montecarlo"]["p_mc"].get<double>(), s.live.results()->montecarlo->p_mc);
  EXPECT_EQ(j["montecarlo"]["episodes"].get<long long>(), s.live.results()->montecarlo->episodes_done);
}

// Issue 18: File > Import layout reads a LIF file in the background and applies its routes and stations as
// one undo step; a layout that fails leaves the project as it was, with the message in the dialog.
TEST(FacilityDialogs, LayoutImportReplacesTheRoutesAsOneUndoStep) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(t1);
  h.frame();
  auto& s = h.app->state();
  const auto before = s.doc.project();
  s.layout.open = true;
  std::snprintf(s.layout.path, sizeof s.layout.path, "%s/projects/layouts/example-hall.lif.json", WAYMARK_SOURCE_DIR);
  panels::start_layout_import(s);
  frames_until(h, [&] { return !s.layout.running; });
  EXPECT_TRUE(s.layout.error.empty()) << s.layout.error;
  ASSERT_EQ(s.doc.project().trajectories.size(), 2u);
  EXPECT_EQ(s.doc.project().trajectories[0].name, "hall-1: loop at E");
  EXPECT_EQ(s.doc.project().regions.back().name, "deposit");
  EXPECT_FALSE(s.layout.open);
  s.doc.undo();
  EXPECT_EQ(s.doc.project().trajectories, before.trajectories);
  // A layout id the file does not hold: an error in the dialog, nothing changed.
  s.layout.open = true;
  std::snprintf(s.layout.layout_id, sizeof s.layout.layout_id, "hall-9");
  panels::start_layout_import(s);
  frames_until(h, [&] { return !s.layout.running; });
  EXPECT_NE(s.layout.error.find("no layout \"hall-9\"; the file holds hall-1"), std::string::npos) << s.layout.error;
  EXPECT_EQ(s.doc.project().trajectories, before.trajectories);
  EXPECT_TRUE(s.layout.open);
}

}  // namespace
}  // namespace waymark::testing
