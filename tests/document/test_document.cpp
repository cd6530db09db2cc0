// The document without a window: undo/redo as commands, drags merged, history depth, dirty flag,
// atomic saves, the edits the tools make, settings, autosave and the file list.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "core/project/project_file.hpp"
#include "ui/document/autosave.hpp"
#include "ui/document/document.hpp"
#include "ui/document/edits.hpp"
#include "ui/document/file_list.hpp"
#include "ui/document/settings.hpp"

namespace waymark::document {
namespace {

namespace fs = std::filesystem;
const std::string t1 = std::string(WAYMARK_SOURCE_DIR) + "/projects/t1-figure-eight-range-bearing.json";

fs::path temp_dir(const std::string& name) {
  auto d = fs::temp_directory_path() / ("waymark-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(Document, EditUndoRedo) {
  Document d;
  EXPECT_FALSE(d.dirty());
  const auto r0 = d.revision();
  d.edit("Add landmark", [](project::Project& p) { add_landmark(p, {1, 2}); });
  EXPECT_TRUE(d.dirty());
  EXPECT_GT(d.revision(), r0);
  ASSERT_EQ(d.project().landmarks.size(), 1u);
  EXPECT_EQ(d.undo_name(), "Add landmark");
  EXPECT_TRUE(d.undo());
  EXPECT_TRUE(d.project().landmarks.empty());
  EXPECT_FALSE(d.dirty()) << "back at the saved state";
  EXPECT_TRUE(d.redo());
  EXPECT_EQ(d.project().landmarks.size(), 1u);
  EXPECT_FALSE(d.redo());
}

TEST(Document, NoOpEditIsNotAStep) {
  Document d;
  d.edit("Nothing", [](project::Project&) {});
  EXPECT_FALSE(d.can_undo());
  EXPECT_FALSE(d.dirty());
}

TEST(Document, DragsMergeIntoOneStep) {
  Document d;
  d.edit("Add landmark", [](project::Project& p) { add_landmark(p, {0, 0}); });
  for (int i = 1; i <= 50; ++i)
    d.edit(
        "Move landmark",
        [&](project::Project& p) {
          move_landmark(p, 0, {0.1 * i, 0});
        },
        "drag:L1");
  d.end_merge();
  EXPECT_EQ(d.undo_depth(), 2u);
  EXPECT_DOUBLE_EQ(d.project().landmarks[0].x, 5.0);
  d.undo();
  EXPECT_DOUBLE_EQ(d.project().landmarks[0].x, 0.0) << "one undo takes back the whole drag";
  // After end_merge, a second drag with the same key is its own step.
  d.redo();
  d.edit(
      "Move landmark",
      [&](project::Project& p) {
        move_landmark(p, 0, {7, 0});
      },
      "drag:L1");
  EXPECT_EQ(d.undo_depth(), 3u);
}

TEST(Document, AtLeastTwoHundredSteps) {
  Document d;
  for (int i = 0; i < 300; ++i) d.edit("Add", [](project::Project& p) { add_landmark(p, {0.0, 0.0}); });
  EXPECT_GE(d.undo_depth(), 200u);
  int undone = 0;
  while (d.undo()) ++undone;
  EXPECT_GE(undone, 200);
  EXPECT_EQ(d.project().landmarks.size(), 300u - undone);
}

TEST(Document, OpenSaveAsAndDirty) {
  const auto dir = temp_dir("doc");
  Document d;
  d.open(t1);
  EXPECT_FALSE(d.dirty());
  const auto n = d.project().landmarks.size();
  d.edit("Add landmark", [](project::Project& p) { add_landmark(p, {3, 3}, true); });
  EXPECT_TRUE(d.dirty());
  EXPECT_NE(d.title().find('*'), std::string::npos);
  d.save_as(dir / "copy.json");
  EXPECT_FALSE(d.dirty());
  EXPECT_EQ(d.path(), dir / "copy.json");
  const auto back = project::load_project(dir / "copy.json").project;
  EXPECT_EQ(back.landmarks.size(), n + 1);
  EXPECT_TRUE(back.landmarks.back().fixed);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "copy.json") << "no temp file left";
  d.undo();
  EXPECT_TRUE(d.dirty()) << "undoing past the save makes it dirty again";
  EXPECT_THROW(d.open(dir / "missing.json"), Error);
  EXPECT_EQ(d.path(), dir / "copy.json") << "a failed open leaves the document alone";
  Document fresh;
  EXPECT_THROW(fresh.save(), Error);
  fs::remove_all(dir);
}

TEST(Edits, TrajectoryTool) {
  project::Project p = blank_project();
  const int t = add_trajectory(p, {1, 1});
  add_waypoint(p, t, {5, 1});
  add_waypoint(p, t, {5, 5});
  EXPECT_EQ(p.trajectories[t].waypoints.size(), 3u);
  EXPECT_EQ(nearest_segment(p.trajectories[t], {3, 1.05}, 0.2), 0);
  insert_waypoint(p, t, 0, {3, 1});
  ASSERT_EQ(p.trajectories[t].waypoints.size(), 4u);
  EXPECT_EQ(p.trajectories[t].waypoints[1].p, Point(3, 1));
  delete_waypoint(p, t, 1);
  delete_waypoint(p, t, 1);
  delete_waypoint(p, t, 1);
  EXPECT_TRUE(p.trajectories.empty()) << "a path with one point left goes";
}

TEST(Edits, LandmarkIdsStayUnique) {
  project::Project p = blank_project();
  add_landmark(p, {0, 0});
  add_landmark(p, {1, 0});
  p.landmarks.erase(p.landmarks.begin());
  add_landmark(p, {2, 0});
  EXPECT_NE(p.landmarks[0].id, p.landmarks[1].id);
}

TEST(Edits, RegionsAndDelete) {
  project::Project p = blank_project();
  const int r = add_rect_region(p, {4, 3}, {2, 1}, pick_and_place_d_max);
  EXPECT_DOUBLE_EQ(p.regions[r].d_max, 0.2);
  EXPECT_TRUE(p.regions[r].rect.has_value());
  EXPECT_EQ((*p.regions[r].rect)[0], 2.0);
  move_vertex(p, Selection::Kind::region_vertex, r, 0, {1.5, 0.5});
  EXPECT_FALSE(p.regions[r].rect.has_value()) << "a moved corner makes it a polygon";
  EXPECT_TRUE(delete_selected(p, Selection::of(Selection::Kind::region_vertex, r, 0)));
  EXPECT_EQ(p.regions[r].polygon.size(), 3u);
  EXPECT_FALSE(delete_selected(p, Selection::of(Selection::Kind::region_vertex, r, 0))) << "three corners at least";
  EXPECT_TRUE(delete_selected(p, Selection::of(Selection::Kind::region, r)));
  EXPECT_TRUE(p.regions.empty());
  // The project with edits still saves and loads.
  add_rect_region(p, {0, 0}, {1, 1}, 0.3);
  EXPECT_NO_THROW(project::parse_project(project::serialize_project(p), "edited"));
}

TEST(Edits, FormationDragKeepsDMin) {
  auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/formation-n3.json").project;
  ASSERT_TRUE(p.formation.has_value());
  const auto before = *p.formation;
  const Point other = before.team.robots[1].position;
  move_robot(p, 0, other);  // straight onto robot 1
  const auto after = *p.formation;
  for (int j = 1; j < after.team.size(); ++j)
    EXPECT_GE((after.team.robots[0].position - after.team.robots[j].position).norm(), after.team.d_min * (1 - 1e-9));
  toggle_edge(p, 0, 1);
  EXPECT_EQ(p.formation->team.rpmg.preset, formation::GraphPreset::free);
  const auto edges = p.formation->team.rpmg.edges;
  EXPECT_EQ(std::count(edges.begin(), edges.end(), formation::Edge{0, 1}), 0) << "complete graph minus 0->1";
  toggle_absolute_sensor(p, 2);
  EXPECT_TRUE(p.formation->team.robots[2].sigma_alpha.has_value());
}

TEST(Settings, RoundTripAndRecent) {
  const auto dir = temp_dir("settings");
  Settings s;
  s.window_width = 1234;
  for (int i = 0; i < 15; ++i) add_recent(s, dir / ("p" + std::to_string(i) + ".json"));
  add_recent(s, dir / "p3.json");
  EXPECT_EQ(s.recent.size(), max_recent);
  EXPECT_NE(s.recent.front().find("p3.json"), std::string::npos) << "reopened goes to the front";
  save_settings(s, dir / "sub" / "settings.json");
  const auto back = load_settings(dir / "sub" / "settings.json");
  EXPECT_EQ(back.window_width, 1234);
  EXPECT_EQ(back.recent, s.recent);
  std::ofstream(dir / "bad.json") << "{ not json";
  std::string warning;
  EXPECT_EQ(load_settings(dir / "bad.json", &warning).window_width, Settings{}.window_width);
  EXPECT_FALSE(warning.empty());
  fs::remove_all(dir);
}

TEST(Autosave, WritesWhenDueAndRecovers) {
  const auto dir = temp_dir("autosave");
  Document d;
  d.open(t1);
  Autosave a(dir / "recovery.json", 30.0);
  EXPECT_FALSE(a.tick(0.0, d));
  d.edit("Add landmark", [](project::Project& p) { add_landmark(p, {2, 2}); });
  EXPECT_FALSE(a.tick(10.0, d)) << "not due yet";
  EXPECT_TRUE(a.tick(31.0, d));
  EXPECT_FALSE(a.tick(70.0, d)) << "nothing new since";
  const auto r = Autosave::find(dir / "recovery.json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->project.landmarks.size(), d.project().landmarks.size());
  EXPECT_EQ(r->original_path, fs::path(t1));
  Document restored;
  restored.restore(r->project, r->original_path);
  EXPECT_TRUE(restored.dirty());
  a.clear();
  EXPECT_FALSE(Autosave::find(dir / "recovery.json"));
  fs::remove_all(dir);
}

TEST(FileList, DirectoriesFirstJsonOnly) {
  const auto dir = temp_dir("list");
  fs::create_directories(dir / "zdir");
  std::ofstream(dir / "b.json") << "{}";
  std::ofstream(dir / "a.txt") << "";
  std::ofstream(dir / ".hidden.json") << "{}";
  const auto e = list_directory(dir);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_TRUE(e[0].directory);
  EXPECT_EQ(e[1].name, "b.json");
  // A floor plan's browser lists what the import reads, in any case (issue 21); empty lists everything.
  std::ofstream(dir / "Hall.DXF") << "";
  std::ofstream(dir / "map.yaml") << "";
  const auto plans = list_directory(dir, {".dxf", ".yaml"});
  ASSERT_EQ(plans.size(), 3u);
  EXPECT_EQ(plans[1].name, "Hall.DXF");
  EXPECT_EQ(plans[2].name, "map.yaml");
  EXPECT_EQ(list_directory(dir, {}).size(), 5u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace waymark::document

// Auto-place ran on an older revision: the user's edits made meanwhile survive its result.
TEST(RebasePlacement, UserEditsWinAndThePlacementsAdditionsComeIn) {
  using waymark::project::Landmark;
  const std::vector<Landmark> base = {{"L1", 1, 1}, {"L2", 2, 2}, {"L3", 3, 3}};
  // The placement moved L2, pruned L3 and added L4 and L5.
  const std::vector<Landmark> placed = {{"L1", 1, 1}, {"L2", 2.5, 2}, {"L4", 4, 4}, {"L5", 5, 5}};
  // Meanwhile the user moved L1, deleted L2 and added a marker of their own called L4.
  std::vector<Landmark> current = {{"L1", 1.2, 1}, {"L3", 3, 3}, {"L4", 9, 9}};
  const int kept = waymark::document::rebase_placement(current, base, placed);
  EXPECT_EQ(kept, 3);
  ASSERT_EQ(current.size(), 4u);
  EXPECT_EQ(current[0].id, "L1");
  EXPECT_EQ(current[0].x, 1.2) << "the user's move stays";
  EXPECT_EQ(current[1].id, "L4");
  EXPECT_EQ(current[1].x, 9) << "the user's own L4 stays";
  EXPECT_EQ(current[2].id, "L4-2") << "the placement's L4 is renamed";
  EXPECT_EQ(current[2].x, 4);
  EXPECT_EQ(current[3].id, "L5");
  // L2 stays deleted (the user's), L3 is pruned (untouched by the user, removed by the placement).
  // Nothing edited meanwhile: the result is the placement's, exactly.
  std::vector<Landmark> same = base;
  EXPECT_EQ(waymark::document::rebase_placement(same, base, placed), 0);
  EXPECT_EQ(same, placed);
}
