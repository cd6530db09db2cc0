// The incremental evaluator against the recursion from scratch: a landmark added, removed or moved
// changes S_t only where it can be seen, and the stored states after the change agree with a fresh
// run of 001 Alg. 1 on the changed set. Also the grid index against a linear scan, and placement at
// warehouse size independent of the thread count.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "core/estimation/analysis.hpp"
#include "core/estimation/point_grid.hpp"
#include "core/model/trajectory.hpp"
#include "core/placement/evaluator.hpp"
#include "core/placement/placement.hpp"
#include "core/project/project_file.hpp"
#include "support/new_aisle.hpp"
#include "support/random_tasks.hpp"

using namespace waymark;
using placement::TrajectoryEvaluator;

namespace {

// A 300 m random walk in the 15 m hall crosses itself often: every change is seen on several stretches.
struct Walk {
  std::mt19937_64 rng{7};
  estimation::Linearization lin = test_support::random_linearization(rng, 300.0);
  std::vector<Eigen::Vector2d> set = test_support::random_landmarks(rng, 40);
};

double relative_gap(const TrajectoryEvaluator& a, const estimation::AprioriResult& b) {
  double worst = 0.0;
  for (int t = 0; t <= a.T(); ++t) worst = std::max(worst, std::abs(a.a(t) - b.a[t]) / b.a[t]);
  return worst;
}

// Landmark j removed from the walk's stored set, committed: the stored states follow a recursion from scratch.
void expect_removal_matches_scratch(TrajectoryEvaluator& tr, const Walk& w, int j) {
  tr.remove(j);
  std::vector<Eigen::Vector2d> less = w.set;
  less.erase(less.begin() + j);
  const auto fresh = estimation::apriori_covariances(w.lin, less);
  EXPECT_LT(relative_gap(tr, fresh), 1e-8);
  EXPECT_EQ(tr.t_max(), fresh.t_max);
}

}  // namespace

TEST(PointGrid, NearMatchesALinearScan) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 2000; ++i) pts.emplace_back(u(rng), u(rng));
  for (int n : {5, 2000}) {  // below and above the linear-scan threshold
    const estimation::PointGrid grid(std::span<const Eigen::Vector2d>(pts).first(n), 2.5);
    std::vector<int> got;
    for (int q = 0; q < 200; ++q) {
      const Eigen::Vector2d x(u(rng), u(rng));
      grid.near(x, got);
      std::vector<int> want;
      for (int i = 0; i < n; ++i)
        if ((pts[i] - x).norm() <= 2.5) want.push_back(i);
      ASSERT_EQ(got, want) << "n " << n << " query " << q;
    }
  }
}

TEST(IncrementalEvaluator, AddingLandmarksAgreesWithTheRecursionFromScratch) {
  Walk w;
  TrajectoryEvaluator tr(w.lin);
  tr.reset({});
  std::vector<Eigen::Vector2d> so_far;
  for (const auto& l : w.set) {
    tr.add(l);
    so_far.push_back(l);
  }
  const auto fresh = estimation::apriori_covariances(w.lin, so_far);
  EXPECT_LT(relative_gap(tr, fresh), 1e-8);
  EXPECT_EQ(tr.t_max(), fresh.t_max);
  EXPECT_GT(fresh.t_max, 0);
}

// The greedy's add updates the states only up to the new first failure; its trials must not tell the
// difference, and a full change afterwards (pruning's) must find every state right.
TEST(IncrementalEvaluator, AddingUpToTheFailureGivesTheTrialsOfAFullAdd) {
  Walk w;
  TrajectoryEvaluator full(w.lin), lazy(w.lin);
  full.reset({});
  lazy.reset({});
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0.0, 15.0);
  int failing = 0;
  for (const auto& l : w.set) {
    full.add(l);
    lazy.add_to_failure(l);
    ASSERT_EQ(lazy.t_max(), full.t_max());
    failing += full.t_max() < full.T();
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::Vector2d q(u(rng), u(rng));
      const auto want = full.with_candidate(q), got = lazy.with_candidate(q);
      ASSERT_EQ(got.t_max, want.t_max);
      ASSERT_NEAR(got.a_fail, want.a_fail, 1e-9 * std::max(want.a_fail, 1.0));
    }
  }
  EXPECT_GT(failing, 10) << "the adds must leave failures behind, or the lazy states are never stale";
  expect_removal_matches_scratch(lazy, w, 3);
}

// A trial that mends the stored set's first failure and comes back on the stored states must still find the
// stored set's next failure: a 60 m aisle with a marker every metre, less one at a third and one at two thirds.
TEST(IncrementalEvaluator, ATrialMendingTheFirstFailureFindsTheNext) {
  model::TrajectorySpec spec;
  spec.name = "aisle";
  for (double x : {0.0, 60.0}) spec.waypoints.push_back({model::Point(x, 0.0), 0.0});
  const auto profile = model::reference_profile();
  const auto lin = estimation::linearize(model::generate_trajectory(spec, profile), profile,
                                         model::SensorType::range_bearing, 0.99, {}, 0.5);
  TrajectoryEvaluator tr(lin);
  std::vector<Eigen::Vector2d> line;
  for (double x = 0.5; x < 60.0; x += 1.0) line.emplace_back(x, 1.0);
  ASSERT_EQ(tr.evaluate(line).t_max, tr.T()) << "the whole line must hold";
  // d_max just above the line's a_t at every step: then a missing marker is a failure.
  const auto a = estimation::apriori_covariances(lin, line).a;
  auto tight_lin = lin;
  for (size_t t = 0; t < a.size(); ++t) tight_lin.d_max[t] = a[t] * 1.0001;
  TrajectoryEvaluator aisle(tight_lin);
  const int j1 = 20, j2 = 40;
  std::vector<Eigen::Vector2d> without_j2 = line;
  without_j2.erase(without_j2.begin() + j2);
  const auto want = aisle.evaluate(without_j2);
  ASSERT_LT(want.t_max, aisle.T()) << "the second gap must fail alone";
  std::vector<Eigen::Vector2d> stored = without_j2;
  stored.erase(stored.begin() + j1);
  aisle.reset(stored);
  ASSERT_LT(aisle.t_max(), want.t_max) << "the first gap must fail first";
  const auto got = aisle.with_candidate(line[j1]);
  EXPECT_EQ(got.t_max, want.t_max);
  EXPECT_NEAR(got.a_fail, want.a_fail, 1e-9);
}

TEST(IncrementalEvaluator, RemovalAndMoveAgreeWithTheRecursionFromScratch) {
  Walk w;
  TrajectoryEvaluator tr(w.lin);
  tr.reset(w.set);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 15.0);
  int changed_outcomes = 0;
  for (int j = 0; j < static_cast<int>(w.set.size()); ++j) {
    std::vector<Eigen::Vector2d> less = w.set;
    less.erase(less.begin() + j);
    const auto want = tr.evaluate(less);
    const auto got = tr.with_change({{j, -1}, nullptr});
    EXPECT_EQ(got.t_max, want.t_max) << "without landmark " << j;
    EXPECT_NEAR(got.a_fail, want.a_fail, 1e-8 * std::max(want.a_fail, 1.0));
    // Moved: landmark i goes to q while j is out (the local search's trial).
    const int i = (j + 1) % static_cast<int>(w.set.size());
    const Eigen::Vector2d q(u(rng), u(rng));
    std::vector<Eigen::Vector2d> moved = w.set;
    moved[i] = q;
    moved.erase(moved.begin() + j);
    const auto want_moved = tr.evaluate(moved);
    const auto got_moved = tr.with_change({{j, i}, &q});
    EXPECT_EQ(got_moved.t_max, want_moved.t_max) << "landmark " << i << " moved, " << j << " removed";
    changed_outcomes += want.t_max != tr.t_max();
  }
  EXPECT_GT(changed_outcomes, 0) << "some removals must matter, or the test shows nothing";
  // And committed: the stored states follow the smaller set.
  expect_removal_matches_scratch(tr, w, 3);
}

TEST(IncrementalEvaluator, CandidateOutcomeAgreesWithTheRecursionFromScratch) {
  Walk w;
  w.set.resize(15);
  TrajectoryEvaluator tr(w.lin);
  tr.reset(w.set);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 15.0);
  for (int k = 0; k < 30; ++k) {
    const Eigen::Vector2d l(u(rng), u(rng));
    std::vector<Eigen::Vector2d> more = w.set;
    more.push_back(l);
    const auto want = tr.evaluate(more);
    const auto got = tr.with_candidate(l);
    EXPECT_EQ(got.t_max, want.t_max) << "candidate " << k;
    EXPECT_NEAR(got.a_fail, want.a_fail, 1e-8 * std::max(want.a_fail, 1.0));
  }
}

// A candidate that mends the stored set's first failure runs on past it and must meet the later ones. At site
// scale: the distribution centre's perimeter with its plan thinned
// (every fourth marker gone), so that it fails on many stretches, each followed by stretches where the filter
// forgets. Every removed marker, tried back as a candidate, must give the outcome of the recursion from scratch.
TEST(IncrementalEvaluator, ACandidateOnAThinnedSitePlanAgreesWithTheRecursionFromScratch) {
  const auto p =
      project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/distribution-centre-240x160.json").project;
  std::vector<model::Trajectory> desired;
  auto lins = estimation::linearize_project(p, &desired);
  size_t perimeter = 0;
  while (perimeter < desired.size() && desired[perimeter].name != "perimeter") ++perimeter;
  ASSERT_LT(perimeter, desired.size());
  TrajectoryEvaluator tr(lins[perimeter]);
  std::vector<Eigen::Vector2d> kept, removed;
  for (size_t i = 0; i < p.landmarks.size(); ++i) (i % 4 == 3 ? removed : kept).push_back(p.landmarks[i].position());
  tr.reset(kept);
  ASSERT_LT(tr.t_max(), tr.T());
  int tried = 0, later_failures = 0;
  for (const auto& l : removed) {
    if (tried >= 60) break;
    std::vector<Eigen::Vector2d> more = kept;
    more.push_back(l);
    const auto want = tr.evaluate(more);
    if (want.t_max == tr.t_max()) continue;  // seen by no step before the first failure: nothing to compare
    ++tried;
    const auto got = tr.with_candidate(l);
    ASSERT_EQ(got.t_max, want.t_max) << "candidate at (" << l.x() << ", " << l.y() << ")";
    later_failures += want.t_max < tr.T();
  }
  EXPECT_GT(tried, 0);
  EXPECT_GT(later_failures, 0);
}

TEST(PlacementAtScale, WarehouseResultIsValidAndIndependentOfThreads) {
  auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/warehouse-60x40.json").project;
  p.landmarks.clear();
  placement::Options one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = placement::place_landmarks(p, one);
  const auto b = placement::place_landmarks(p, two);
  ASSERT_TRUE(a.valid);
  ASSERT_EQ(a.landmarks.size(), b.landmarks.size());
  for (size_t i = 0; i < a.landmarks.size(); ++i) EXPECT_EQ(a.landmarks[i].position(), b.landmarks[i].position());
  EXPECT_LE(a.placed_count, 139) << "the count committed in projects/ must not get worse";
  // Valid by the recursion from scratch, on every route.
  std::vector<Eigen::Vector2d> set;
  for (const auto& l : a.landmarks) set.push_back(l.position());
  for (const auto& lin : estimation::linearize_project(p)) {
    const auto r = estimation::apriori_covariances(lin, set);
    EXPECT_EQ(r.t_max, lin.T());
  }
}
