// Line of sight (docs/model.md): the exact hull rule against dense sampling of the ellipse and the plain
// rule's sight lines; the rule in the analysis, in placement and in the real loop.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>
#include <random>

#include "core/estimation/analysis.hpp"
#include "core/estimation/sight.hpp"
#include "core/montecarlo/montecarlo.hpp"
#include "core/placement/placement.hpp"
#include "core/project/project_file.hpp"
#include "support/examples.hpp"

namespace waymark {
namespace {

using Eigen::Matrix2d;
using Eigen::Vector2d;

// Points of the filled c-ellipse of S about m: its boundary densely, and rings inside.
std::vector<Vector2d> ellipse_points(const Matrix2d& S, const Vector2d& m, double c, int n) {
  const Eigen::LLT<Matrix2d> llt(S);
  const Matrix2d L = llt.matrixL();
  std::vector<Vector2d> out{m};
  for (int ring = 1; ring <= 8; ++ring)
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * std::numbers::pi * k / n, r = ring / 8.0;
      out.push_back(m + c * r * (L * Vector2d(std::cos(a), std::sin(a))));
    }
  return out;
}

bool sampled_blocked(const model::Occluders& occ, const std::vector<Vector2d>& points, double h_s, const Vector2d& l,
                     double l_z) {
  for (const auto& q : points)
    if (occ.blocks(q, h_s, l, l_z)) return true;
  return false;
}

TEST(Sight, BelowRangeFollowsTheSightLinesHeight) {
  // Sensor at 0.5 m, landmark at 3.5 m, a 2 m rack: the line is below 2 m for s < 0.5.
  auto r = estimation::below_range(0.5, 3.5, 2.0);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->first, 0.0);
  EXPECT_DOUBLE_EQ(r->second, 0.5);
  EXPECT_FALSE(estimation::below_range(2.5, 3.5, 2.0)) << "a sensor above the rack sees over it";
  r = estimation::below_range(3.0, 1.0, 2.0);  // a sensor above its landmark: below 2 m from s 0.5 on
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->first, 0.5);
  EXPECT_DOUBLE_EQ(r->second, 1.0);
  EXPECT_FALSE(estimation::below_range(3.0, 2.5, 2.0));
  r = estimation::below_range(1.0, 1.0, model::full_height);
  EXPECT_TRUE(r && r->first == 0.0 && r->second == 1.0) << "a full-height wall blocks every line";
}

TEST(Sight, TheHullRuleAgreesWithDenseSamplingOfTheEllipse) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int blocked = 0, clear = 0, disagree = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // An ellipse at the origin, of random size, shape and turn.
    const double a = 0.05 + 0.6 * U(gen), b = a * (0.1 + 0.9 * U(gen)), th = std::numbers::pi * U(gen);
    Matrix2d R;
    R << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
    const Matrix2d S = R * Eigen::Vector2d(a * a, b * b).asDiagonal() * R.transpose();
    const double c = 3.0349;  // c(0.99)
    const Vector2d centre(0, 0);
    // A landmark 3-8 m away; between them a wall (open) or a rack (closed) of some height, near the line.
    const double dist = 3.0 + 5.0 * U(gen), phi = 2.0 * std::numbers::pi * U(gen);
    const Vector2d l = dist * Vector2d(std::cos(phi), std::sin(phi));
    const Vector2d mid = (0.35 + 0.5 * U(gen)) * l + (U(gen) - 0.5) * 2.5 * Vector2d(-l.y(), l.x()).normalized();
    const double len = 0.3 + 2.0 * U(gen), turn = std::numbers::pi * U(gen);
    const Vector2d dir(std::cos(turn), std::sin(turn));
    model::Occluder o;
    const int kind = trial % 3;
    if (kind == 0) {  // a full-height wall
      o.points = {mid - 0.5 * len * dir, mid + 0.5 * len * dir};
    } else {  // a rack footprint, 1-9 m high
      const Vector2d n(-dir.y(), dir.x());
      o.points = {mid - 0.5 * len * dir - 0.4 * n, mid + 0.5 * len * dir - 0.4 * n, mid + 0.5 * len * dir + 0.4 * n,
                  mid - 0.5 * len * dir + 0.4 * n};
      o.closed = o.solid = true;
      o.height = 1.0 + 8.0 * U(gen);
    }
    // The footprint may not reach the ellipse: the plain rule would then drop it for some points only.
    bool touches = false;
    for (const auto& q : o.points) touches = touches || q.norm() < c * a + 0.4;
    if (touches) continue;
    const model::Occluders occ({o});
    // Sensor below the landmark (UWB), above it, or level with it (a scanner).
    const double h_s = kind == 2 ? 3.0 : 0.5, l_z = kind == 2 ? 0.8 : (kind == 1 ? 3.5 : 0.5);
    const estimation::SightTest test(occ, S, centre, c, h_s);
    const bool hull = test.blocked(l, l_z);
    const bool sampled = sampled_blocked(occ, ellipse_points(S, centre, c, 720), h_s, l, l_z);
    EXPECT_TRUE(hull || !sampled) << "trial " << trial << ": a sampled sight line is blocked, the hull says clear";
    disagree += hull != sampled;
    (hull ? blocked : clear)++;
  }
  EXPECT_GT(blocked, 60);
  EXPECT_GT(clear, 60);
  // The exact rule sees what a finite sample can miss (a grazing line), and nothing else.
  EXPECT_LE(disagree, 4) << "of " << blocked + clear;
}

TEST(Sight, ALandmarkOnAFaceIsSeenFromTheFrontOnly) {
  // A 2 m rack footprint from x 4 to 6, y -1 to 1; a reflector on its front face at x = 4.
  model::Occluder rack{{{4, -1}, {6, -1}, {6, 1}, {4, 1}}, true, true, 2.0};
  const model::Occluders occ({rack});
  const Matrix2d S = Matrix2d::Identity() * 0.01;
  const Vector2d on_face(4.0, 0.0);
  EXPECT_FALSE(estimation::SightTest(occ, S, {0, 0}, 3.0, 1.0).blocked(on_face, 1.0)) << "from the front";
  EXPECT_TRUE(estimation::SightTest(occ, S, {10, 0}, 3.0, 1.0).blocked(on_face, 1.0)) << "through the rack";
  EXPECT_FALSE(occ.blocks({0, 0}, 1.0, on_face, 1.0));
  EXPECT_TRUE(occ.blocks({10, 0}, 1.0, on_face, 1.0));
  EXPECT_FALSE(occ.blocks({10, 0}, 2.5, on_face, 2.5)) << "a scanner above the rack sees over it";
  // A robot inside the footprint (a route through a rack) is not blocked by that rack.
  EXPECT_FALSE(occ.blocks({5, 0}, 1.0, {0, 0}, 1.0));
}

// A corridor 20 m long with a full-height wall along y = 2 and landmarks on both sides of it.
project::Project walled_corridor(bool wall) {
  auto j = nlohmann::json::parse(R"({"format": "waymark-project", "version": 2, "name": "corridor",
    "bounds": [0, 0, 20, 4], "sensor": "range-bearing", "p_min": 0.99, "d_max": 0.25,
    "robot": {"fov": 2.5},
    "trajectories": [{"name": "aisle", "waypoints": [{"x": 1, "y": 1}, {"x": 19, "y": 1}]}],
    "landmarks": []})");
  if (wall)
    j["floorplan"] = {
        {"path", "corridor.dxf"},
        {"layers", {{{"name", "WALLS"}, {"occludes", true}, {"height", "full"}, {"outlines", {{{0, 2}, {20, 2}}}}}}}};
  auto p = project::from_json(j, "corridor.json").project;
  for (int k = 0; k < 10; ++k)  // behind the wall, every 2 m
    p.landmarks.push_back({"B" + std::to_string(k), 1.0 + 2.0 * k, 2.6, {}, {}, false, "", 0});
  for (int k = 0; k < 3; ++k)  // in front, every 7 m: gaps the robot drifts through
    p.landmarks.push_back({"F" + std::to_string(k), 3.0 + 7.0 * k, 0.4, {}, {}, false, "", 0});
  return p;
}

TEST(Sight, TheAnalysisNeverCountsALandmarkBehindAFullHeightWall) {
  const auto open = estimation::analyze(walled_corridor(false));
  const auto walled = estimation::analyze(walled_corridor(true));
  const auto p = walled_corridor(true);
  const auto& ta = walled.trajectories[0];
  int behind_open = 0;
  for (const auto& vis : open.trajectories[0].apriori.visible)
    for (int i : vis) behind_open += p.landmarks[i].id[0] == 'B';
  ASSERT_GT(behind_open, 0) << "without the wall the landmarks behind it are seen";
  const model::Occluders occ(p.floorplan->occluders());
  for (int t = 0; t <= ta.lin.T(); ++t)
    for (int i : ta.apriori.visible[t]) {
      EXPECT_NE(p.landmarks[i].id[0], 'B') << "t " << t << ": " << p.landmarks[i].id << " through the wall";
      // And independently: sampled points of the ellipse all see it.
      const auto pts = ellipse_points(ta.apriori.S[t].topLeftCorner<2, 2>(), ta.lin.x[t].head<2>(), ta.lin.c, 90);
      EXPECT_FALSE(sampled_blocked(occ, pts, 0.0, p.landmarks[i].position(), 0.0));
    }
  EXPECT_GT(ta.worst_ratio, open.trajectories[0].worst_ratio) << "fewer landmarks: larger ellipses";
}

TEST(Sight, PlacementCountsNoLandmarkThroughAWall) {
  auto p = walled_corridor(true);
  p.landmarks.clear();
  p.mounting.allowed = {{{0, 0}, {20, 0}, {20, 4}, {0, 4}}};
  const auto placed = placement::place_landmarks(p, {});
  ASSERT_TRUE(placed.valid);
  p.landmarks = placed.landmarks;
  const auto a = estimation::analyze(p);
  EXPECT_TRUE(a.guarantee_holds()) << "the plan holds with the wall counted";
  // Whatever was put behind the wall is never what the plan counts on: every step's visible set, checked
  // by sampled sight lines from the ellipse.
  const model::Occluders occ(p.floorplan->occluders());
  const auto& ta = a.trajectories[0];
  for (int t = 0; t <= ta.lin.T(); t += 3)
    for (int i : ta.apriori.visible[t]) {
      EXPECT_LT(p.landmarks[i].y, 2.0) << "t " << t << ": a landmark behind the wall is counted";
      const auto pts = ellipse_points(ta.apriori.S[t].topLeftCorner<2, 2>(), ta.lin.x[t].head<2>(), ta.lin.c, 60);
      EXPECT_FALSE(sampled_blocked(occ, pts, 0.0, p.landmarks[i].position(), 0.0));
    }
}

TEST(Sight, TheRealLoopSeesOnlyWhatTheWallLetsThrough) {
  // The robot never crosses the wall, so in the real loop the wall hides exactly the landmarks behind it:
  // the walled corridor runs the very episodes of the corridor without those landmarks (a blocked landmark
  // draws no noise), and fewer of them stay inside d_max than with the landmarks seen through the wall.
  montecarlo::Settings s;
  s.episodes = 300;
  s.seed = 3;
  s.control_variate = false;
  const auto open = montecarlo::validate(walled_corridor(false), s);
  const auto walled = montecarlo::validate(walled_corridor(true), s);
  auto without = walled_corridor(false);
  std::erase_if(without.landmarks, [](const project::Landmark& l) { return l.id[0] == 'B'; });
  const auto bare = montecarlo::validate(without, s);
  // Identical but for the few episodes that drift past the wall, where the landmarks behind it are truly seen.
  const double half_width = 0.5 * (bare.interval.hi - bare.interval.lo);
  EXPECT_NEAR(walled.p_mc, bare.p_mc, half_width) << walled.p_mc << " vs " << bare.p_mc;
  EXPECT_LT(walled.p_mc, open.interval.lo) << "the landmarks behind the wall no longer help";
  // Missed detections: half of them lost, fewer steps inside.
  auto missing = walled_corridor(true);
  missing.robot.p_detect = 0.5;
  const auto half = montecarlo::validate(missing, s);
  EXPECT_LT(half.p_mc, walled.p_mc) << "half the detections missed";
}

}  // namespace
}  // namespace waymark
