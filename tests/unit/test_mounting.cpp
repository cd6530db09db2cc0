// Line of sight, the rest of it (docs/model.md): a sensor that needs several landmarks in view for a fix
// (min_visible), landmarks on mounting surfaces, the marker codes' "seen together" graph behind walls, and
// what a plan made without occluders loses.
#include <gtest/gtest.h>

#include <cmath>

#include "core/estimation/analysis.hpp"
#include "core/estimation/sight_loss.hpp"
#include "core/installation/marker_codes.hpp"
#include "core/montecarlo/montecarlo.hpp"
#include "core/placement/evaluator.hpp"
#include "core/placement/placement.hpp"
#include "core/project/project_file.hpp"
#include "core/scene/build.hpp"

namespace waymark {
namespace {

using Eigen::Vector2d;

// A straight aisle 18 m long, landmarks every 1.5 m on both sides; optionally a full-height wall at y = 2
// and a 3 m rack beside the aisle (from y = -1.6 to -0.6), and the floor plan's layers as written.
project::Project aisle(bool wall, bool rack = false, int every = 1) {
  auto j = nlohmann::json::parse(R"({"format": "waymark-project", "version": 2, "name": "aisle",
    "bounds": [0, -2, 20, 4], "sensor": "range-bearing", "p_min": 0.99, "d_max": 0.3,
    "robot": {"fov": 2.5},
    "trajectories": [{"name": "aisle", "waypoints": [{"x": 1, "y": 0.5}, {"x": 19, "y": 0.5}]}],
    "landmarks": []})");
  nlohmann::json layers = nlohmann::json::array();
  if (wall)
    layers.push_back({{"name", "WALLS"}, {"occludes", true}, {"height", "full"}, {"outlines", {{{0, 2}, {20, 2}}}}});
  if (rack)
    layers.push_back({{"name", "RACKS"},
                      {"occludes", true},
                      {"height", 3.0},
                      {"outlines", {{{0.5, -1.6}, {19.5, -1.6}, {19.5, -0.6}, {0.5, -0.6}, {0.5, -1.6}}}}});
  if (!layers.empty()) j["floorplan"] = {{"path", "aisle.dxf"}, {"layers", layers}};
  auto p = project::from_json(j, "aisle.json").project;
  for (int k = 0; k * every < 13; ++k) {
    const double x = 1.0 + 1.5 * k * every;
    p.landmarks.push_back({"N" + std::to_string(k), x, 1.4, {}, {}, false, "", 0});
    p.landmarks.push_back({"S" + std::to_string(k), x + 0.75, -0.4, {}, {}, false, "", 0});
  }
  return p;
}

TEST(MinVisible, BothRecursionsAgreeAndObserveNothingFromTooFew) {
  auto p = aisle(false, false, 2);  // landmarks every 3 m a row: three in view at some steps, not at others
  p.robot.min_visible = 3;
  const auto lin = estimation::linearize_project(p).front();
  const auto pos = p.landmark_positions();
  const auto dec = estimation::apriori_covariances(lin, pos, true);
  const auto joint = estimation::apriori_covariances_joint(lin, pos, true);
  int starved = 0, fed = 0;
  for (int t = 0; t <= lin.T(); ++t) {
    const double scale = dec.S[t].cwiseAbs().maxCoeff();
    EXPECT_LE((dec.S[t] - joint.S[t]).cwiseAbs().maxCoeff(), 1e-9 * scale) << "t " << t;
    EXPECT_EQ(dec.seen[t], joint.seen[t]) << "t " << t;
    if (t == 0) continue;
    if (dec.seen[t] < 3) {
      EXPECT_TRUE(dec.visible[t].empty()) << "t " << t << ": " << dec.seen[t] << " in view gives no fix";
      ++starved;
    } else {
      EXPECT_EQ(static_cast<int>(dec.visible[t].size()), dec.seen[t]);
      ++fed;
    }
  }
  EXPECT_GT(starved, 0);
  EXPECT_GT(fed, 0);
  // The guarantee fails at the first step with fewer than three in view, whatever a_t is there.
  int first = 1;
  while (first <= lin.T() && dec.seen[first] >= 3 && dec.a[first] <= lin.d_max[first]) ++first;
  EXPECT_EQ(dec.t_max, first - 1);
}

TEST(MinVisible, TheIncrementalEvaluatorAgreesWithARunFromScratch) {
  auto p = aisle(false, false, 2);
  p.robot.min_visible = 2;
  auto lin = estimation::linearize_project(p).front();
  placement::TrajectoryEvaluator tr(lin);
  auto set = p.landmark_positions();
  set.resize(set.size() / 2);
  tr.reset(set);
  for (double x = 1.0; x < 19.0; x += 0.7) {
    const Vector2d l(x, (static_cast<int>(x * 10) % 2) ? 1.2 : -0.2);
    auto more = set;
    more.push_back(l);
    const auto inc = tr.with_candidate(l), fresh = tr.evaluate(more);
    EXPECT_EQ(inc.t_max, fresh.t_max) << "candidate at x " << x;
    EXPECT_EQ(inc.seen_fail, fresh.seen_fail) << "candidate at x " << x;
    EXPECT_NEAR(inc.a_fail, fresh.a_fail, 1e-9 * std::max(1.0, fresh.a_fail));
  }
}

TEST(MinVisible, PlacementKeepsThreeInViewAtEveryStep) {
  auto p = aisle(false);
  p.landmarks.clear();
  const auto plain = placement::place_landmarks(p, {});
  p.robot.min_visible = 3;
  const auto three = placement::place_landmarks(p, {});
  ASSERT_TRUE(plain.valid);
  ASSERT_TRUE(three.valid);
  EXPECT_GT(three.placed_count, plain.placed_count) << "three in view everywhere takes more";
  p.landmarks = three.landmarks;
  const auto a = estimation::analyze(p);
  ASSERT_TRUE(a.guarantee_holds());
  const auto& ta = a.trajectories[0];
  for (int t = 1; t <= ta.lin.T(); ++t) EXPECT_GE(ta.apriori.seen[t], 3) << "t " << t;
}

TEST(MinVisible, TheRealLoopWithTooFewInViewNeverUpdates) {
  // No step has four landmarks in view: the real loop's filter never updates, exactly as with no landmarks
  // (no detection is drawn when p_detect is 1, and no noise without an update).
  montecarlo::Settings s;
  s.episodes = 200;
  s.seed = 5;
  s.control_variate = false;
  auto p = aisle(false, false, 3);
  p.robot.min_visible = 6;
  const auto starved = montecarlo::validate(p, s);
  auto bare = p;
  bare.landmarks.clear();
  const auto none = montecarlo::validate(bare, s);
  EXPECT_EQ(starved.p_mc, none.p_mc);
  p.robot.min_visible = 0;
  const auto fed = montecarlo::validate(p, s);
  EXPECT_GT(fed.p_mc, starved.p_mc) << "with every landmark used the robot stays closer";
}

TEST(MountingSurfaces, CandidatesStandInFrontOfTheFaceTheRouteSees) {
  auto p = aisle(false, true);
  p.landmarks.clear();
  p.robot.surface_mounted = true;
  const auto placed = placement::place_landmarks(p, {});
  ASSERT_TRUE(placed.valid) << (placed.infeasible ? placed.infeasible->message : "");
  EXPECT_GT(placed.surface_candidates, 0);
  ASSERT_EQ(placed.surface_layers, std::vector<std::string>{"RACKS"});
  // Every landmark 2 cm in front of the rack's aisle face (y = -0.6), on the route's side, never inside.
  for (const auto& l : placed.landmarks) {
    EXPECT_NEAR(l.y, -0.58, 1e-9) << l.id;
    EXPECT_GE(l.x, 0.5);
    EXPECT_LE(l.x, 19.5);
  }
  // The same project with the flag off places anywhere in the hall.
  p.robot.surface_mounted = false;
  const auto anywhere = placement::place_landmarks(p, {});
  EXPECT_EQ(anywhere.surface_candidates, 0);
  bool off_face = false;
  for (const auto& l : anywhere.landmarks) off_face = off_face || std::abs(l.y + 0.58) > 1e-6;
  EXPECT_TRUE(off_face);
}

TEST(MountingSurfaces, AreReadWrittenAndCheckedAgainstTheLayers) {
  auto p = aisle(true, true);
  p.mounting.surfaces = std::vector<std::string>{"WALLS"};
  p.mounting.surface_spacing = 0.25;
  p.robot.surface_mounted = true;
  const auto text = project::serialize_project(p);
  const auto back = project::parse_project(text, "again.json");
  EXPECT_EQ(back.project.mounting, p.mounting);
  EXPECT_TRUE(back.project.robot.surface_mounted);
  ASSERT_EQ(back.project.mounting_surfaces().size(), 1u);
  EXPECT_EQ(back.project.mounting_surfaces()[0]->name, "WALLS");
  auto j = nlohmann::json::parse(text);
  j["mounting"]["surfaces"] = {"WALLS", "COLUMNS"};
  const auto warned = project::from_json(j, "columns.json");
  bool named = false;
  for (const auto& w : warned.warnings) named = named || w.find("/mounting/surfaces/1") != std::string::npos;
  EXPECT_TRUE(named) << "a surface the plan lacks is named with its place";
  j["mounting"]["surface_spacing"] = 0.0;
  EXPECT_THROW(project::from_json(j, "spacing.json"), Error);
}

TEST(MarkerCodes, MarkersOnTwoSidesOfAWallAreNotSeenTogether) {
  // Two aisles 3 m apart, a row of markers along each; a full-height wall between them in one version.
  // The view (6 m) spans both aisles, the ellipses stay well clear of the wall.
  auto make = [](bool wall) {
    auto j = nlohmann::json::parse(R"({"format": "waymark-project", "version": 2, "name": "two aisles",
      "bounds": [0, 0, 30, 6], "sensor": "range-bearing", "p_min": 0.99, "d_max": 0.3, "robot": {"fov": 6},
      "trajectories": [{"name": "north", "waypoints": [{"x": 2, "y": 4.5}, {"x": 28, "y": 4.5}]},
                       {"name": "south", "waypoints": [{"x": 2, "y": 1.5}, {"x": 28, "y": 1.5}]}],
      "landmarks": []})");
    if (wall)
      j["floorplan"] = {
          {"path", "walls.dxf"},
          {"layers", {{{"name", "WALLS"}, {"occludes", true}, {"height", "full"}, {"outlines", {{{0, 3}, {30, 3}}}}}}}};
    auto p = project::from_json(j, "two.json").project;
    for (int k = 0; k < 14; ++k) {
      p.landmarks.push_back({"n" + std::to_string(k), 2.0 + 2.0 * k, 5.4, {}, {}, false, "", 0});
      p.landmarks.push_back({"s" + std::to_string(k), 2.0 + 2.0 * k, 0.6, {}, {}, false, "", 0});
    }
    return p;
  };
  auto across = [](const project::Project& p, const std::vector<std::vector<int>>& graph) {
    int n = 0;
    for (size_t i = 0; i < graph.size(); ++i)
      for (int j : graph[i]) n += p.landmarks[i].id[0] != p.landmarks[j].id[0];
    return n;
  };
  const auto open = make(false), walled = make(true);
  ASSERT_TRUE(estimation::analyze(walled).guarantee_holds()) << "small ellipses: the rule is not vacuous";
  EXPECT_GT(across(open, installation::seen_together(open)), 0);
  EXPECT_EQ(across(walled, installation::seen_together(walled)), 0) << "the wall hides each row from the other aisle";
  EXPECT_GT(installation::seen_together(walled)[0].size(), 0u) << "markers of one aisle are still seen together";
}

TEST(SightLoss, APlanMadeAsIfTheWallWereGlassCountsThroughIt) {
  auto p = aisle(true);  // the north row (y 1.4) stands in front of the wall: move it behind
  for (auto& l : p.landmarks)
    if (l.id[0] == 'N') l.y = 2.6;
  const auto loss = estimation::sight_loss(p);
  EXPECT_GT(loss.steps_hidden, 0);
  EXPECT_GT(loss.counted_hidden, 0);
  EXPECT_LE(loss.counted_hidden, loss.counted);
  EXPECT_EQ(loss.landmarks_hidden, 13) << "every landmark behind the wall, none in front";
  // Without the landmarks behind the wall nothing is counted through it.
  std::erase_if(p.landmarks, [](const project::Landmark& l) { return l.id[0] == 'N'; });
  const auto front = estimation::sight_loss(p);
  EXPECT_EQ(front.counted_hidden, 0);
  EXPECT_GT(front.counted, 0);
}

}  // namespace
}  // namespace waymark

namespace waymark {
namespace {

// Whether q lies in one of the scene's filled sight polygons (point in polygon).
bool covered(const scene::Scene& s, const Vector2d& q) {
  const scene::Layer* l = s.find(scene::LayerId::landmarks);
  if (!l) return false;
  for (const auto& it : l->items) {
    const auto* poly = std::get_if<scene::Polygon>(&it);
    if (!poly || poly->points.size() < 3) continue;
    bool in = false;
    const auto& P = poly->points;
    for (size_t i = 0, j = P.size() - 1; i < P.size(); j = i++)
      if ((P[i].y() > q.y()) != (P[j].y() > q.y()) &&
          q.x() < (P[j].x() - P[i].x()) * (q.y() - P[i].y()) / (P[j].y() - P[i].y()) + P[i].x())
        in = !in;
    if (in) return true;
  }
  return false;
}

TEST(SightScene, ALandmarksRegionStopsAtTheWallAndAPointSeesOnlyItsSide) {
  auto p = aisle(true);
  p.landmarks = {{"front", 10.0, 1.0, {}, {}, false, "", 0}, {"back", 10.0, 2.4, {}, {}, false, "", 0}};
  scene::SceneInput in = scene::input_from_project(p, nullptr);
  in.sight_landmark = 0;
  const auto view = scene::View::fit(p.bounds, 800, 400);
  const auto s = scene::build_scene(in, view, scene::parse_layers("landmarks"));
  EXPECT_TRUE(covered(s, {10.0, 0.0})) << "in front of the wall, within 2.5 m";
  EXPECT_TRUE(covered(s, {11.5, 1.5}));
  EXPECT_FALSE(covered(s, {10.0, 2.5})) << "behind the wall: its shadow";
  EXPECT_FALSE(covered(s, {10.0, 3.4}));
  EXPECT_FALSE(covered(s, {13.0, 1.0})) << "beyond the view";
  // A clicked point: one landmark seen (a green line), one hidden (a red line), and the count.
  in.sight_landmark.reset();
  in.sight_point = Vector2d(10.0, 0.2);
  const auto t = scene::build_scene(in, view, scene::parse_layers("landmarks"));
  bool said = false;
  for (const auto& it : t.find(scene::LayerId::landmarks)->items)
    if (const auto* text = std::get_if<scene::Text>(&it)) said = said || text->text == "sees 1, 1 hidden";
  EXPECT_TRUE(said);
}

// Issue 47 point 5: a Sight point inside a rack was taken as it was, its lines through the rack. It warns, and
// shows what a robot sees from the nearest point a robot stands on: robot.radius clear of the rack's face 0.5 m
// away (at the face itself every sight line grazes the rack).
TEST(SightScene, APointInsideARackIsSeenFromTheNearestPointARobotStandsOn) {
  auto p = aisle(false, true);
  scene::SceneInput in = scene::input_from_project(p, nullptr);
  in.sight_point = Vector2d(10.0, -1.1);
  const auto view = scene::View::fit(p.bounds, 800, 400);
  const auto s = scene::build_scene(in, view, scene::parse_layers("landmarks"));
  bool warned = false;
  std::optional<Vector2d> from;
  for (const auto& it : s.find(scene::LayerId::landmarks)->items) {
    if (const auto* text = std::get_if<scene::Text>(&it))
      warned = warned || text->text == "inside a rack or wall: seen from where the robot fits";
    if (const auto* m = std::get_if<scene::Marker>(&it); m && m->shape == scene::MarkerShape::circle) from = m->position;
  }
  EXPECT_TRUE(warned);
  ASSERT_TRUE(from);
  EXPECT_NEAR(std::abs(from->y() - (-1.1)), 0.5 + p.robot.radius, 0.051) << from->transpose();
  const auto occ = estimation::project_occluders(p);
  EXPECT_FALSE(occ->in_material(*from));
  EXPECT_GE(std::min(std::abs(from->y() - (-0.6)), std::abs(from->y() - (-1.6))), p.robot.radius - 1e-9);
  // Every sight line starts at the free point, not inside the rack.
  for (const auto& it : s.find(scene::LayerId::landmarks)->items)
    if (const auto* line = std::get_if<scene::Polyline>(&it); line && line->points.size() == 2 &&
                                                              line->points[0] != Vector2d(10.0, -1.1))
      EXPECT_EQ(line->points[0], *from);
}

// The Sight tool's warning and count are what the user asked for: on a view too narrow for them among the
// markers' labels the label placer left the warning out, and the lines then started from nowhere the user
// clicked. They are placed first and never left out.
TEST(SightScene, TheWarningAndTheCountStayOnANarrowView) {
  auto p = aisle(false, true);
  scene::SceneInput in = scene::input_from_project(p, nullptr);
  in.sight_point = Vector2d(10.0, -1.1);
  const auto view = scene::View::fit(p.bounds, 260, 140);
  const auto s = scene::build_scene(in, view, scene::parse_layers("landmarks"));
  bool warned = false, counted = false;
  for (const auto& it : s.find(scene::LayerId::landmarks)->items)
    if (const auto* text = std::get_if<scene::Text>(&it)) {
      warned = warned || text->text == "inside a rack or wall: seen from where the robot fits";
      counted = counted || text->text.rfind("sees ", 0) == 0;
    }
  EXPECT_TRUE(warned);
  EXPECT_TRUE(counted);
  EXPECT_GT(s.labels_left_out, 0) << "the view is narrow enough that marker labels give way";
}

}  // namespace
}  // namespace waymark
