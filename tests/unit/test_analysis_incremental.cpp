// The editor's incremental analysis (an edit recomputes only what it changes) against a full analysis.
#include <gtest/gtest.h>

#include <functional>

#include "core/estimation/analysis.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;

namespace {

project::Project warehouse() {
  return project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/warehouse-60x40.json").project;
}

void expect_same(const estimation::ProjectAnalysis& got, const estimation::ProjectAnalysis& want, const char* what) {
  ASSERT_EQ(got.trajectories.size(), want.trajectories.size()) << what;
  for (size_t k = 0; k < want.trajectories.size(); ++k) {
    const auto& g = got.trajectories[k].apriori;
    const auto& w = want.trajectories[k].apriori;
    EXPECT_EQ(g.t_max, w.t_max) << what << ", trajectory " << k;
    ASSERT_EQ(g.a.size(), w.a.size()) << what;
    EXPECT_EQ(g.a, w.a) << what << ", trajectory " << k;  // the same recursion: the same bits
    EXPECT_EQ(g.visible, w.visible) << what << ", trajectory " << k;
    EXPECT_EQ(got.trajectories[k].worst_t, want.trajectories[k].worst_t) << what;
  }
}

using Edit = std::pair<const char*, std::function<void(project::Project&)>>;

// No edit, then landmark `moved` shifted by dx, landmark `removed` taken out, and one added at `at`.
std::vector<Edit> marker_edits(size_t moved, double dx, size_t removed, Eigen::Vector2d at) {
  return {
      {"nothing", [](project::Project&) {}},
      {"landmark moved", [=](project::Project& p) { p.landmarks[moved].x += dx; }},
      {"landmark removed",
       [=](project::Project& p) { p.landmarks.erase(p.landmarks.begin() + static_cast<long>(removed)); }},
      {"landmark added",
       [=](project::Project& p) {
         project::Landmark l;
         l.id = "NEW";
         l.x = at.x(), l.y = at.y();
         p.landmarks.insert(p.landmarks.begin(), l);
       }},
  };
}

}  // namespace

TEST(IncrementalAnalysis, EveryKindOfEditAgreesWithAFullAnalysis) {
  const auto before = warehouse();
  const auto previous = estimation::analyze(before);
  auto edits = marker_edits(7, 0.3, 2, {30.0, 20.0});
  edits.insert(edits.end(),
               {
                   {"waypoint moved", [](project::Project& p) { p.trajectories[1].waypoints[2].p.x() += 0.5; }},
                   {"trajectory removed", [](project::Project& p) { p.trajectories.erase(p.trajectories.begin()); }},
                   {"robot changed", [](project::Project& p) { p.robot.sigma_r *= 1.1; }},
               });
  for (const auto& [what, edit] : edits) {
    auto p = before;
    edit(p);
    expect_same(estimation::analyze(p, before, previous), estimation::analyze(p), what);
  }
}

// A free-navigation area's lanes and turns are kept from the analysis before, and analysed again only where a
// changed landmark is within reach; the areas' summary follows.
TEST(IncrementalAnalysis, AnAreasLanesAndTurnsAgreeWithAFullAnalysis) {
  auto before = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/warehouse-60x40-amr.json").project;
  before.areas[0].outline = model::rectangle(0, 0, 20, 12);  // a corner of the hall: quick, with racks and turns
  before.trajectories = warehouse().trajectories;
  before.trajectories.resize(1);
  const auto previous = estimation::analyze(before);
  ASSERT_GT(previous.areas.at(0).turns, 0);
  auto edits = marker_edits(3, 0.4, 0, {6.0, 5.0});
  edits.insert(edits.end(),
               {
                   {"waypoint moved", [](project::Project& p) { p.trajectories[0].waypoints[1].p.x() += 0.5; }},
                   {"area changed", [](project::Project& p) { p.areas[0].outline[2].x() -= 2.0; }},
                   {"robot radius changed", [](project::Project& p) { p.robot.radius += 0.1; }},
               });
  for (const auto& [what, edit] : edits) {
    auto p = before;
    edit(p);
    const auto got = estimation::analyze(p, before, previous), want = estimation::analyze(p);
    expect_same(got, want, what);
    ASSERT_EQ(got.areas.size(), want.areas.size()) << what;
    EXPECT_EQ(got.areas[0].holding_text(), want.areas[0].holding_text()) << what;
    EXPECT_EQ(got.areas[0].carry, want.areas[0].carry) << what;
    EXPECT_EQ(got.areas[0].length, want.areas[0].length) << what;
    EXPECT_EQ(got.trajectories.back().trajectory.name, want.trajectories.back().trajectory.name) << what;
  }
}
