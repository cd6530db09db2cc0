// The cached sight tests (docs/model.md, Line of sight, "Clearances"): a sight line's clearance decides the
// exact hull test wherever it says it does, and is the largest radius it can be; occluders drawn in many
// collinear pieces become one edge; the corridor walk of the edge index finds every edge a line crosses;
// the incremental evaluator with cached clearances gives what the recursion from scratch gives.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "core/estimation/analysis.hpp"
#include "core/estimation/sight.hpp"
#include "core/model/occluders.hpp"
#include "core/placement/evaluator.hpp"
#include "support/examples.hpp"

namespace waymark {
namespace {

using Eigen::Matrix2d;
using Eigen::Vector2d;

// 40 racks (closed footprints of random heights) and 40 free-standing wall pieces in a 40 m square.
std::vector<model::Occluder> random_site(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 40.0), side(0.3, 4.0), h(0.5, 4.0);
  std::vector<model::Occluder> out;
  for (int k = 0; k < 40; ++k) {
    const Vector2d a(u(rng), u(rng));
    const Vector2d b = a + Vector2d(side(rng), side(rng));
    out.push_back({{a, {b.x(), a.y()}, b, {a.x(), b.y()}}, true, true, h(rng)});
    const Vector2d c(u(rng), u(rng));
    out.push_back(
        {{c, c + Vector2d(side(rng), side(rng) - 2.0)}, false, false, k % 4 == 0 ? model::full_height : h(rng)});
  }
  return out;
}

Matrix2d random_covariance(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix2d A;
  A << u(rng), u(rng), u(rng), u(rng);
  return scale * scale * (A * A.transpose() + 0.05 * Matrix2d::Identity());
}

}  // namespace

TEST(SightClearance, DecidesTheHullTestWhereItSaysItDoes) {
  std::mt19937_64 rng(11);
  const model::Occluders occ(random_site(rng));
  std::uniform_real_distribution<double> u(0.0, 40.0), z(0.0, 5.0), size(0.01, 0.6);
  const double c = 2.45, cap = 2.0;
  int by_crossing = 0, by_clearance = 0, exact = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Vector2d centre(u(rng), u(rng)), l(u(rng), u(rng));
    const double h_s = z(rng), l_z = z(rng);
    const double clearance = estimation::sight_clearance(occ, centre, h_s, l, l_z, cap);
    const Matrix2d S = random_covariance(rng, size(rng));
    const estimation::SightTest hull(occ, S, centre, c, h_s);
    const double major = c * std::sqrt(S.selfadjointView<Eigen::Lower>().eigenvalues().maxCoeff());
    if (clearance < 0.0) {
      ++by_crossing;
      EXPECT_TRUE(hull.blocked(l, l_z)) << "trial " << trial << ": the centre's own line is blocked";
    } else if (major < clearance) {
      ++by_clearance;
      EXPECT_FALSE(hull.blocked(l, l_z)) << "trial " << trial << ": major " << major << " < clearance " << clearance;
    } else {
      ++exact;
    }
  }
  // Most tests are decided without an edge: that is the point of the cache.
  EXPECT_GT(by_crossing, 400);
  EXPECT_GT(by_clearance, 800);
  EXPECT_LT(exact, 2000) << by_crossing << " crossed, " << by_clearance << " clear";
}

TEST(SightClearance, IsTheLargestClearRadius) {
  // For a disc-shaped ellipse the clearance is the largest clear radius to within 1% below: a disc 1.1% larger
  // than it meets an edge's hull.
  std::mt19937_64 rng(5);
  const model::Occluders occ(random_site(rng));
  std::uniform_real_distribution<double> u(0.0, 40.0), z(0.0, 5.0);
  const double c = 2.0, cap = 3.0;
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vector2d centre(u(rng), u(rng)), l(u(rng), u(rng));
    const double h_s = z(rng), l_z = z(rng);
    const double clearance = estimation::sight_clearance(occ, centre, h_s, l, l_z, cap);
    if (!(clearance > 1e-3 && clearance < cap)) continue;
    ++checked;
    auto disc = [&](double rho) { return Matrix2d::Identity() * (rho / c) * (rho / c); };
    EXPECT_FALSE(estimation::SightTest(occ, disc(0.999 * clearance), centre, c, h_s).blocked(l, l_z)) << trial;
    EXPECT_TRUE(estimation::SightTest(occ, disc(1.011 * clearance), centre, c, h_s).blocked(l, l_z)) << trial;
  }
  EXPECT_GT(checked, 200);
}

TEST(OccluderIndex, CollinearPiecesBecomeOneEdge) {
  // A 10 m rack side drawn as 1,000 separate segments, and a footprint with 250 points on each side.
  std::vector<model::Occluder> pieces;
  for (int k = 0; k < 1000; ++k) pieces.push_back({{{0.01 * k, 2.0}, {0.01 * (k + 1), 2.0}}, false, false, 3.0});
  pieces.push_back({{{20.0, 2.0}, {21.0, 2.0}}, false, false, 3.0});  // on the line, but 10 m away: its own edge
  pieces.push_back({{{5.0, 2.0}, {6.0, 2.0}}, false, false, 4.0});    // on it, but taller: its own edge
  const model::Occluders walls(pieces);
  EXPECT_EQ(walls.edge_count(), 3u);
  std::vector<Vector2d> ring;
  const Vector2d corner[4] = {{0, 0}, {10, 0}, {10, 2}, {0, 2}};
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < 250; ++k) ring.push_back(corner[s] + (corner[(s + 1) % 4] - corner[s]) * (k / 250.0));
  const model::Occluders rack({{ring, true, true, 3.0}});
  EXPECT_EQ(rack.edge_count(), 4u);
  // The same answers as the pieces one by one.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> x(-2.0, 23.0), y(-2.0, 6.0);
  for (int q = 0; q < 2000; ++q) {
    const Vector2d p(x(rng), y(rng)), l(x(rng), y(rng));
    bool want = false;
    for (const auto& o : pieces) want = want || model::Occluders({o}).blocks(p, 1.0, l, 1.0);
    ASSERT_EQ(walls.blocks(p, 1.0, l, 1.0), want) << q;
  }
}

TEST(OccluderIndex, TheCorridorWalkFindsEveryCrossedEdge) {
  // 25,000 short segments: the plain rule through the index against every segment on its own.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 100.0), d(-0.4, 0.4);
  std::vector<model::Occluder> bits;
  for (int k = 0; k < 25000; ++k) {
    const Vector2d a(u(rng), u(rng));
    bits.push_back({{a, a + Vector2d(d(rng), d(rng))}, false, false, model::full_height});
  }
  const model::Occluders occ(bits);
  std::vector<std::vector<int>> cells;  // brute force per query
  for (int q = 0; q < 300; ++q) {
    const Vector2d p(u(rng), u(rng)), l = p + Vector2d(d(rng), d(rng)) * 40.0;
    bool want = false;
    double s = 0.0;
    int which = -1;
    for (size_t k = 0; k < bits.size() && !want; ++k) {
      const Vector2d a = bits[k].points[0], b = bits[k].points[1];
      const Vector2d r = l - p, e = b - a, w = a - p;
      const double den = r.x() * e.y() - r.y() * e.x();
      if (std::abs(den) < 1e-15) continue;
      const double t = (w.x() * e.y() - w.y() * e.x()) / den, v = (w.x() * r.y() - w.y() * r.x()) / den;
      want = t >= 0 && t <= 1 && v >= 0 && v <= 1 && (1 - t) * r.norm() > model::face_tolerance;
    }
    ASSERT_EQ(occ.blocks(p, 1.0, l, 1.0), want) << q;
    ASSERT_EQ(occ.first_crossing(p, l, s, which), want) << q;
    // A hint (the edge that blocked a line from nearby, or any edge) changes nothing but the order.
    const int blocker = occ.blocking_edge(p, 1.0, l, 1.0);
    ASSERT_EQ(blocker >= 0, want) << q;
    for (int hint : {blocker, q % 25000, -1})
      ASSERT_EQ(occ.blocks(p, 1.0, l, 1.0, hint), want) << q << " hint " << hint;
  }
}

TEST(SightClearance, TheEvaluatorWithCachedSightAgreesWithTheRecursionFromScratch) {
  // The NAV350 warehouse's racks and walls; the plan with every third reflector gone, candidates along the
  // faces: the incremental outcome with the cache against a fresh recursion (exact hull test every step).
  auto p = test_support::load_example("warehouse-60x40-nav350-racks");
  auto lins = estimation::linearize_project(p);
  ASSERT_TRUE(lins[0].occluders && !lins[0].occluders->empty());
  std::vector<Eigen::Vector2d> set;
  for (size_t i = 0; i < p.landmarks.size(); ++i)
    if (i % 3 != 0) set.push_back(p.landmarks[i].position());
  placement::TrajectoryEvaluator tr(lins[0]);
  tr.reset(set);
  int differs = 0;
  for (size_t i = 0; i < p.landmarks.size(); i += 3) {
    const Eigen::Vector2d cand = p.landmarks[i].position();
    const auto inc = tr.with_candidate(cand);
    auto with = set;
    with.push_back(cand);
    const auto fresh = estimation::apriori_covariances(tr.lin(), with);
    EXPECT_EQ(inc.t_max, std::min(fresh.t_max, tr.T())) << "candidate " << i;
    differs += inc.t_max != tr.t_max();
  }
  EXPECT_GT(differs, 0) << "some candidate changes the outcome";
  // The stored states after a removal, from the cache, against the recursion from scratch.
  tr.remove(2);
  set.erase(set.begin() + 2);
  const auto fresh = estimation::apriori_covariances(tr.lin(), set);
  for (int t = 0; t <= tr.T(); ++t) ASSERT_NEAR(tr.a(t), fresh.a[t], 1e-9 * fresh.a[t]) << t;
  EXPECT_EQ(tr.t_max(), fresh.t_max);
}

}  // namespace waymark
