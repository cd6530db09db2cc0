// The formation search: 003 V's result for its Fig. 1 teams, determinism, progress and cancellation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/base/progress.hpp"
#include "core/formation/formation_json.hpp"
#include "core/formation/optimizer.hpp"
#include "core/formation/steady_state.hpp"
#include "core/project/project_file.hpp"
#include "support/examples.hpp"

using namespace waymark;
using namespace waymark::formation;

namespace {

double dist(const Team& t, int a, int b) { return (t.robots[a].position - t.robots[b].position).norm(); }

}  // namespace

// 003 V: neighbours at d_min on the vertices of adjacent equilateral triangles; the absolute-sensing robot
// at the vertex with the least sum of distances to the others.
class Fig1 : public ::testing::TestWithParam<int> {};

TEST_P(Fig1, OptimumIsTheTriangularLatticeWithTheAbsoluteRobotMostCentral) {
  const int n = GetParam();
  const Team given = test_support::fig1_team(n);
  const OptimizationResult opt = optimize_formation(given, {});
  const Team& t = opt.team;
  const double d_min = t.d_min;
  ASSERT_TRUE(opt.initial_trace);
  EXPECT_LT(opt.trace, *opt.initial_trace);
  EXPECT_NEAR(opt.trace, steady_state(t).trace, 1e-12 * opt.trace);
  EXPECT_GE(opt.min_distance, d_min * (1.0 - 1e-9));
  // Every robot has a neighbour at d_min, and the pairs at d_min make a rigid strip of triangles (2N - 3).
  int at_d_min = 0;
  for (int a = 0; a < n; ++a) {
    double nearest = 1e9;
    for (int b = 0; b < n; ++b)
      if (b != a) nearest = std::min(nearest, dist(t, a, b));
    EXPECT_LT(nearest, 1.01 * d_min) << "robot " << t.robots[a].id;
    for (int b = a + 1; b < n; ++b) at_d_min += dist(t, a, b) < 1.01 * d_min;
  }
  EXPECT_GE(at_d_min, 2 * n - 3);
  // All robots on one triangular lattice of side d_min: integer coordinates in the basis of one edge.
  int p = 0, q = 1;
  for (int b = 1; b < n; ++b)
    if (dist(t, 0, b) < 1.01 * d_min) q = b;
  const Eigen::Vector2d e1 = (t.robots[q].position - t.robots[p].position) / dist(t, p, q) * d_min;
  const Eigen::Vector2d e2 = Eigen::Rotation2Dd(std::numbers::pi / 3.0) * e1;
  Eigen::Matrix2d basis;
  basis << e1, e2;
  for (int a = 0; a < n; ++a) {
    const Eigen::Vector2d c = basis.inverse() * (t.robots[a].position - t.robots[p].position);
    EXPECT_NEAR(c.x(), std::round(c.x()), 0.02) << "robot " << t.robots[a].id;
    EXPECT_NEAR(c.y(), std::round(c.y()), 0.02) << "robot " << t.robots[a].id;
  }
  // The absolute-sensing robot (r1) on the vertex with the least sum of distances.
  std::vector<double> sums(n, 0.0);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) sums[a] += dist(t, a, b);
  ASSERT_TRUE(t.robots[0].sigma_alpha);
  EXPECT_LE(sums[0], *std::min_element(sums.begin(), sums.end()) * (1.0 + 1e-3));
}

INSTANTIATE_TEST_SUITE_P(N3to6, Fig1, ::testing::Values(3, 4, 5, 6));

TEST(FormationOptimizer, DeterministicForASeed) {
  const Team t = test_support::fig1_team(4);
  OptimizerOptions o;
  o.seed = 42;
  o.starts = 12;
  const auto a = optimize_formation(t, o), b = optimize_formation(t, o);
  EXPECT_EQ(a.team.stacked_positions(), b.team.stacked_positions());
  EXPECT_EQ(a.trace, b.trace);
  // The anchor (the absolute-sensing robot) stays where it was: translation is removed.
  EXPECT_EQ(a.team.robots[0].position, t.robots[0].position);
}

TEST(FormationOptimizer, ReportsProgressAndCancels) {
  const Team t = test_support::fig1_team(5);
  base::CancelToken token;
  int calls = 0;
  double last = -1.0;
  auto progress = [&](const base::Progress& p) {
    ++calls;
    EXPECT_GE(p.fraction, last);
    last = p.fraction;
    if (calls == 3) token.cancel();
  };
  EXPECT_THROW(optimize_formation(t, {}, progress, &token), base::Cancelled);
  EXPECT_EQ(calls, 3);
  calls = 0;
  last = -1.0;
  OptimizerOptions o;
  o.starts = 4;
  optimize_formation(t, o, [&](const base::Progress& p) { ++calls, last = p.fraction; });
  EXPECT_GE(calls, 5);
  EXPECT_EQ(last, 1.0);
}
