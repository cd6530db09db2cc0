// Trajectories from waypoints: the model identity, the turn-rate bound, routes that follow the drawing
// (corners rounded inside within path_tolerance, slowing or turning on the spot where sharper), closed
// loops, dwells, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "core/base/error.hpp"
#include "core/model/route_plan.hpp"
#include "core/model/trajectory.hpp"
#include "core/project/project_file.hpp"
#include "support/random_tasks.hpp"

using namespace waymark;
using namespace waymark::model;

namespace {

TrajectorySpec polyline(std::string name, std::vector<Point> pts, bool closed = false) {
  TrajectorySpec s;
  s.name = std::move(name);
  s.closed = closed;
  for (const auto& p : pts) s.waypoints.push_back({p, 0.0});
  return s;
}

TrajectorySpec square(bool closed) {
  return polyline("square", {{2.5, 2.5}, {12.5, 2.5}, {12.5, 12.5}, {2.5, 12.5}}, closed);
}

void expect_model_identity(const Trajectory& tr, double dt) {
  for (int t = 1; t <= tr.T(); ++t) {
    const State f = motion(tr.x[t - 1], tr.u[t], dt);
    ASSERT_LE((f - tr.x[t]).cwiseAbs().maxCoeff(), 1e-12) << "t " << t;
  }
}

// Segments of a polyline bucketed in 1 m cells: the distance of a point to the polyline, when under 1 m.
class Segments {
 public:
  explicit Segments(std::vector<Point> p) : p_(std::move(p)) {
    for (size_t i = 0; i + 1 < p_.size(); ++i) {
      const Point lo = p_[i].cwiseMin(p_[i + 1]), hi = p_[i].cwiseMax(p_[i + 1]);
      for (long x = cell(lo.x()); x <= cell(hi.x()); ++x)
        for (long y = cell(lo.y()); y <= cell(hi.y()); ++y) cells_[{x, y}].push_back(i);
    }
  }
  double distance(const Point& q) const {
    double d = INFINITY;
    for (long x = cell(q.x()) - 1; x <= cell(q.x()) + 1; ++x)
      for (long y = cell(q.y()) - 1; y <= cell(q.y()) + 1; ++y) {
        const auto it = cells_.find({x, y});
        if (it == cells_.end()) continue;
        for (size_t i : it->second) d = std::min(d, distance_to_segment(q, p_[i], p_[i + 1]));
      }
    return d;
  }

 private:
  static long cell(double v) { return static_cast<long>(std::floor(v)); }
  std::vector<Point> p_;
  std::map<std::pair<long, long>, std::vector<size_t>> cells_;
};

// The distance between the drawn polyline (its closing segment included) and the driven path (the states
// joined): the larger of the farthest state from the drawing and the farthest drawn point (every waypoint,
// and every 2 cm between) from the driven path. At a rounded corner the second is the waypoint itself.
double drawn_vs_driven(const TrajectorySpec& spec, const Trajectory& tr) {
  std::vector<Point> line, driven;
  for (const auto& w : spec.waypoints) line.push_back(w.p);
  if (spec.closed) line.push_back(line.front());
  for (const auto& x : tr.x) driven.push_back(x.head<2>());
  const Segments drawn_segments(line), driven_segments(driven);
  double worst = 0.0;
  for (const auto& q : driven) worst = std::max(worst, drawn_segments.distance(q));
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const int n = static_cast<int>(std::ceil((line[i + 1] - line[i]).norm() / 0.02));
    for (int k = 0; k <= n; ++k)
      worst = std::max(worst, driven_segments.distance(line[i] + (line[i + 1] - line[i]) * (double(k) / n)));
  }
  return worst;
}

// Every property a generated trajectory keeps: the model identity, |omega| within the turn rate, a speed
// between 0 and cruise, the driven path within the tolerance of the drawing (and of the plan's own
// figure), from the first waypoint to the last, in no more steps than step_bound says.
void expect_follows(const TrajectorySpec& spec, const RobotProfile& p, const std::string& what) {
  SCOPED_TRACE(what);
  const Trajectory tr = generate_trajectory(spec, p);
  expect_model_identity(tr, p.dt);
  const double v = spec.cruise_speed.value_or(p.cruise_speed);
  for (int t = 1; t <= tr.T(); ++t) {
    ASSERT_LE(std::abs(tr.u[t][1]), p.max_turn_rate * (1.0 + 1e-12)) << "t " << t;
    ASSERT_GE(tr.u[t][0], 0.0) << "t " << t;
    ASSERT_LE(tr.u[t][0], v * (1.0 + 1e-12)) << "t " << t;
  }
  const double measured = drawn_vs_driven(spec, tr);
  EXPECT_LE(measured, p.path_tolerance + 1e-9);
  EXPECT_LE(measured, tr.max_deviation + 1e-9);
  EXPECT_EQ(tr.tolerance, p.path_tolerance);
  EXPECT_LE((tr.x.front().head<2>() - spec.waypoints.front().p).norm(), 1e-12);
  const Point end = spec.closed ? spec.waypoints.front().p : spec.waypoints.back().p;
  EXPECT_LE((tr.x.back().head<2>() - end).norm(), 1e-9);
  EXPECT_LE(tr.T(), step_bound(spec, p).total());
}

// A route back and forth through aisles `pitch` apart: hairpins of two corners and a short cross segment.
TrajectorySpec serpentine(double pitch, int aisles, double length) {
  std::vector<Point> pts;
  for (int a = 0; a < aisles; ++a) {
    const double x = 2.0 + pitch * a;
    const bool up = a % 2 == 0;
    pts.emplace_back(x, up ? 2.0 : 2.0 + length);
    pts.emplace_back(x, up ? 2.0 + length : 2.0);
  }
  return polyline("serpentine", pts);
}

TEST(Trajectory, ModelIdentityTurnRateAndTheDrawingOnRandomRoutes) {
  const auto p = reference_profile();
  std::mt19937_64 rng(9);
  for (int k = 0; k < 20; ++k) expect_follows(test_support::random_spec(rng, 60.0), p, "random " + std::to_string(k));
}

// Random polygons, closed and open, at tolerances from 0 (every corner a turn on the spot) upwards and at
// another cruise speed and turn rate.
TEST(Trajectory, RandomPolygonsStayWithinTheTolerance) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.0, 30.0), n(3.0, 12.0);
  for (double tol : {0.0, 0.05, 0.25, 0.8}) {
    auto p = reference_profile();
    p.path_tolerance = tol;
    for (int k = 0; k < 12; ++k) {
      if (k % 3 == 2) p.cruise_speed = 1.2, p.max_turn_rate = 0.6;
      std::vector<Point> pts;
      for (int i = 0, m = static_cast<int>(n(rng)); i < m; ++i) {
        Point q(u(rng), u(rng));
        if (!pts.empty() && (q - pts.back()).norm() < 0.05) continue;
        pts.push_back(q);
      }
      expect_follows(polyline("polygon", pts, k % 2 == 0), p,
                     "tolerance " + std::to_string(tol) + " #" + std::to_string(k));
    }
  }
}

// A turn a hair over a multiple of the turn-rate step (0.2 (1 + 5e-10) rad) takes one step more, never a turn
// rate a hair over the limit.
TEST(Trajectory, ATurnJustOverAStepMultipleStaysWithinTheTurnRate) {
  const auto p = reference_profile();
  const double a = 0.2 * (1.0 + 5e-10);
  const auto spec = polyline("hair", {{0, 0}, {1, 0}, {1 + std::cos(a), std::sin(a)}});
  EXPECT_EQ(plan_route(spec, p).corner[1].steps, 3);
  expect_follows(spec, p, "0.2 rad and a hair");
}

// The issue's cases: hairpins between aisles 0.6 m apart, a zigzag, T5-like turnarounds.
TEST(Trajectory, HairpinsAndZigzagsStayWithinTheTolerance) {
  const auto p = reference_profile();
  for (double pitch : {0.3, 0.6, 1.0, 2.5})
    expect_follows(serpentine(pitch, 6, 8.0), p, "pitch " + std::to_string(pitch));
  std::vector<Point> zig;
  for (int i = 0; i < 12; ++i) zig.emplace_back(1.0 + 0.8 * i, i % 2 == 0 ? 1.0 : 5.0);
  expect_follows(polyline("zigzag", zig), p, "zigzag");
  expect_follows(polyline("turnaround", {{1, 1}, {8, 1}, {1, 1.01}}), p, "turnaround");
  expect_follows(polyline("reverse", {{1, 1}, {8, 1}, {1, 1}}), p, "straight back");
}

TEST(Trajectory, EveryExampleFollowsItsDrawing) {
  int routes = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(WAYMARK_SOURCE_DIR) / "projects")) {
    if (entry.path().extension() != ".json") continue;
    const auto project = project::load_project(entry.path()).project;
    for (const auto& spec : project.trajectories) {
      expect_follows(spec, project.robot, entry.path().filename().string() + " " + spec.name);
      ++routes;
    }
  }
  EXPECT_GT(routes, 30);
}

// A 90-degree corner at the reference turn rate: ceil((pi/2) / 0.1) = 16 steps of full cruise length, on an
// arc of 0.05 / (2 sin(pi/64)) = 0.5095 m (v / omega_max = 0.5 m, to the chord), r (sqrt 2 - 1) = 0.211 m
// from the corner: within the 0.25 m default.
TEST(Trajectory, ARightAngleIsAnArcAtTheTurnRateLimit) {
  const auto p = reference_profile();
  const double r = 0.05 / (2.0 * std::sin(M_PI / 64.0));
  const auto plan = plan_route(square(false), p);
  EXPECT_FALSE(plan.corner[1].stop);
  EXPECT_EQ(plan.corner[1].steps, 16);
  EXPECT_NEAR(plan.corner[1].radius, r, 1e-12);
  EXPECT_NEAR(plan.corner[1].tangent, r, 1e-12);
  EXPECT_NEAR(plan.max_deviation(), r * (std::sqrt(2.0) - 1.0), 1e-12);
  const auto tr = generate_trajectory(square(false), p);
  EXPECT_NEAR(drawn_vs_driven(square(false), tr), r * (std::sqrt(2.0) - 1.0), 1e-9);
  // Each arc state lies on the circle of radius r about (12.5 - r, 2.5 + r), each step a cruise step.
  int on_arc = 0;
  const Point centre(12.5 - r, 2.5 + r);
  for (const auto& x : tr.x)
    if (x[0] > centre.x() + 1e-9 && x[1] > 2.5 + 1e-9 && x[1] < centre.y() - 1e-9) {
      EXPECT_NEAR((x.head<2>() - centre).norm(), r, 1e-9);
      ++on_arc;
    }
  EXPECT_EQ(on_arc, 15);
  double slowest = INFINITY;
  for (int t = 1; t <= tr.T(); ++t) slowest = std::min(slowest, tr.u[t][0]);
  EXPECT_GT(slowest, 0.49);  // no stop, no crawl
  EXPECT_NEAR(tr.length, 30.0 - 2 * (2 * r - 16 * 0.05), 1e-9);
}

// A bend of a curve drawn as many points turns in one step and keeps cruise speed.
TEST(Trajectory, ASlightBendKeepsCruiseSpeed) {
  const auto p = reference_profile();
  const double bend = 5.0 * M_PI / 180.0;
  const auto spec = polyline("bend", {{0, 0}, {0.3, 0}, {0.3 + 0.3 * std::cos(bend), 0.3 * std::sin(bend)}});
  const auto plan = plan_route(spec, p);
  EXPECT_EQ(plan.corner[1].steps, 1);
  EXPECT_NEAR(plan.corner[1].radius, 0.05 / (2.0 * std::sin(0.5 * bend)), 1e-12);
  const auto tr = generate_trajectory(spec, p);
  for (int t = 1; t <= tr.T(); ++t) EXPECT_GT(tr.u[t][0], 0.45) << "t " << t;
  expect_follows(spec, p, "5 degrees");
}

// Sharper than the tolerance allows at cruise: a smaller arc at a lower speed (omega_max r), and where even
// that would crawl, a stop on the waypoint and a turn on the spot.
TEST(Trajectory, SharpCornersSlowDownOrTurnOnTheSpot) {
  const auto p = reference_profile();
  // 150 degrees of deflection in 27 steps (odd): r = 0.25 / (1 / cos 75 - cos(75 / 27)) = 0.0873 m, driven at
  // about 0.0873 m/s.
  const auto zig = polyline("zig", {{0, 0}, {5, 0}, {5 - 5 * std::cos(M_PI / 6), 5 * std::sin(M_PI / 6)}});
  const auto plan = plan_route(zig, p);
  const double half = 75.0 * M_PI / 180.0;
  EXPECT_EQ(plan.corner[1].steps, 27);
  const double r = 0.25 / (1.0 / std::cos(half) - std::cos(half / 27.0));
  EXPECT_NEAR(plan.corner[1].radius, r, 1e-12);
  EXPECT_NEAR(plan.corner[1].deviation, 0.25, 1e-12);
  const auto tr = generate_trajectory(zig, p);
  double slowest = INFINITY;
  for (int t = 1; t <= tr.T(); ++t) slowest = std::min(slowest, tr.u[t][0]);
  EXPECT_NEAR(slowest, p.max_turn_rate * r, 0.01);
  EXPECT_GT(slowest, 0.0);
  // Straight back: the robot drives onto the waypoint and turns pi on the spot in ceil(pi / 0.1) = 32 steps.
  const auto back = polyline("back", {{0, 0}, {5, 0}, {0, 0}});
  EXPECT_TRUE(plan_route(back, p).corner[1].stop);
  const auto tb = generate_trajectory(back, p);
  int spot = 0;
  for (int t = 1; t <= tb.T(); ++t)
    if (tb.u[t][0] == 0.0) {
      ++spot;
      EXPECT_LE((tb.x[t].head<2>() - Point(5, 0)).norm(), 1e-12);
      EXPECT_NEAR(std::abs(tb.u[t][1]), M_PI / 32 / p.dt, 1e-12);
    }
  EXPECT_EQ(spot, 31);
  EXPECT_LE(drawn_vs_driven(back, tb), 1e-12);
}

TEST(Trajectory, ClosedLoopCloses) {
  const auto p = reference_profile();
  const auto tr = generate_trajectory(square(true), p);
  expect_model_identity(tr, p.dt);
  EXPECT_LE((tr.x.back().head<2>() - tr.x.front().head<2>()).norm(), 1e-9);
  const double r = 0.05 / (2.0 * std::sin(M_PI / 64.0));
  EXPECT_NEAR(tr.length, 40.0 - 3 * (2 * r - 16 * 0.05), 1e-9);  // the start is not rounded
  const auto open = generate_trajectory(square(false), p);
  EXPECT_LE((open.x.back().head<2>() - Point(2.5, 12.5)).norm(), 1e-9);
}

TEST(Trajectory, DwellStopsOnTheWaypoint) {
  auto p = reference_profile();
  auto spec = square(false);
  spec.waypoints[1].dwell = 2.0;
  EXPECT_TRUE(plan_route(spec, p).corner[1].stop);
  const auto tr = generate_trajectory(spec, p);
  expect_model_identity(tr, p.dt);
  int still = 0;
  for (int t = 1; t <= tr.T(); ++t)
    if (tr.u[t][0] == 0.0 && tr.u[t][1] == 0.0) {
      ++still;
      EXPECT_LE((tr.x[t].head<2>() - Point(12.5, 2.5)).norm(), 1e-12);
    }
  EXPECT_EQ(still, 20);
}

TEST(Trajectory, CruiseSpeedPerTrajectory) {
  auto spec = square(false);
  spec.cruise_speed = 1.0;
  const auto tr = generate_trajectory(spec, reference_profile());
  EXPECT_LE(tr.u[1][0], 1.0);
  EXPECT_NEAR(tr.u[1][0], 1.0, 0.01);
  expect_follows(spec, reference_profile(), "1 m/s");
}

TEST(Trajectory, BadInputGivesClearMessages) {
  const auto p = reference_profile();
  TrajectorySpec one;
  one.name = "single";
  one.waypoints.push_back({{1, 1}, 0});
  try {
    generate_trajectory(one, p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "trajectory \"single\": needs at least two waypoints, has 1");
  }
  auto rep = square(false);
  rep.waypoints.insert(rep.waypoints.begin() + 2, rep.waypoints[1]);
  try {
    generate_trajectory(rep, p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "trajectory \"square\": waypoint 2 repeats waypoint 1 (zero-length segment)");
  }
  auto nan = square(false);
  nan.waypoints[3].p.x() = std::nan("");
  EXPECT_THROW(generate_trajectory(nan, p), Error);
}

}  // namespace
