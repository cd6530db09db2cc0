// Landmark placement (000 Algorithm 1), its baselines, pruning and constraints.
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "core/base/progress.hpp"
#include "core/estimation/analysis.hpp"
#include "core/placement/constraints.hpp"
#include "core/placement/placement.hpp"
#include "core/project/project_file.hpp"
#include "support/examples.hpp"

using namespace waymark;
using placement::Method;

namespace {

const std::array<std::string, 5> tasks = {"t1-figure-eight", "t2-square", "t3-curve", "t4-sweep", "t5-pick-place"};
const std::array<std::string, 3> sensors = {"range", "bearing", "range-bearing"};

project::Project load(const std::string& name) { return test_support::load_example(name); }

bool holds_from_scratch(project::Project p, const std::vector<project::Landmark>& landmarks) {
  p.landmarks = landmarks;
  return estimation::analyze(p).guarantee_holds();
}

placement::Result place(const project::Project& p, Method m = Method::greedy, int threads = 0) {
  placement::Options o;
  o.method = m;
  o.threads = threads;
  return placement::place_landmarks(p, o);
}

// 000 Table I, "our approach": range, bearing, range-and-bearing for T1..T5.
const int table1[3][5] = {{14, 12, 11, 18, 10}, {11, 9, 7, 16, 7}, {9, 8, 6, 13, 5}};
// Ours, with docs/model.md's rule that a landmark inside the deviation ellipse is never p-visible for a
// bearing or planar range row: bearing-only needs one more landmark on T1-T4 than with 000's rule.
// Placed with the default 5 mm installation tolerance, on routes that follow the drawing (docs/model.md).
const int counts[3][5] = {{11, 11, 8, 16, 6}, {10, 10, 8, 15, 5}, {8, 8, 6, 12, 4}};
// With 000's rule and no installation tolerance: every task and sensor meets or beats Table I, 133
// landmarks against the paper's 156.
const int paper_rule_counts[3][5] = {{11, 11, 8, 16, 6}, {9, 9, 7, 14, 4}, {8, 8, 6, 12, 4}};

TEST(Placement, GreedyHoldsBeatsBaselinesAndTableI) {
  for (size_t s = 0; s < sensors.size(); ++s)
    for (size_t k = 0; k < tasks.size(); ++k) {
      const std::string name = tasks[k] + "-" + sensors[s];
      const auto p = load(name);
      const auto r = place(p);
      ASSERT_TRUE(r.valid) << name;
      EXPECT_TRUE(holds_from_scratch(p, r.landmarks)) << name;
      EXPECT_LE(r.placed_count, r.greedy_count) << name;
      EXPECT_EQ(r.placed_count, counts[s][k]) << name << ": the counts docs/table-one.md reports";
      // 000's own p-visibility rule (a landmark inside the ellipse may count) reproduces Table I or beats it.
      auto paper = p;
      paper.robot.paper_visibility = true;
      placement::Options exact;
      exact.install_tolerance = 0.0;
      const int with_paper_rule = placement::place_landmarks(paper, exact).placed_count;
      EXPECT_EQ(with_paper_rule, paper_rule_counts[s][k]) << name << " with 000's rule";
      EXPECT_LE(with_paper_rule, table1[s][k]) << name << " with 000's rule";
      for (Method m : {Method::on_trajectory, Method::on_grid, Method::random}) {
        const auto b = place(p, m);
        if (!b.valid) continue;  // a dash in Table I
        EXPECT_TRUE(holds_from_scratch(p, b.landmarks)) << name << " " << placement::to_string(m);
        EXPECT_LE(r.placed_count, b.placed_count) << name << " " << placement::to_string(m);
      }
    }
}

TEST(Placement, ExamplesShipWithValidLandmarks) {
  for (const auto& t : tasks)
    for (const auto& s : sensors) {
      const auto p = load(t + "-" + s);
      EXPECT_FALSE(p.landmarks.empty()) << t << "-" << s;
      EXPECT_TRUE(estimation::analyze(p).guarantee_holds()) << t << "-" << s;
    }
}

TEST(Placement, SameLandmarksForOneAndTwoThreads) {
  const auto p = load("t1-figure-eight-range-bearing");
  const auto a = place(p, Method::greedy, 1), b = place(p, Method::greedy, 2);
  ASSERT_EQ(a.landmarks.size(), b.landmarks.size());
  for (size_t i = 0; i < a.landmarks.size(); ++i) {
    EXPECT_EQ(a.landmarks[i].x, b.landmarks[i].x);
    EXPECT_EQ(a.landmarks[i].y, b.landmarks[i].y);
    EXPECT_EQ(a.landmarks[i].id, b.landmarks[i].id);
  }
}

TEST(Placement, ConstraintsAreRespected) {
  auto p = load("t2-square-range-bearing");
  p.mounting.forbidden = {model::rectangle(2.0, 2.0, 13.0, 5.0)};  // a skylight strip over the south side
  p.mounting.allowed = {model::rectangle(1.0, 1.0, 14.0, 14.0)};
  p.mounting.min_spacing = 1.5;
  const auto r = place(p);
  ASSERT_TRUE(r.valid) << (r.infeasible ? r.infeasible->message : "");
  for (const auto& l : r.landmarks) {
    EXPECT_FALSE(model::contains(p.mounting.forbidden[0], l.position())) << l.id;
    EXPECT_TRUE(model::contains(p.mounting.allowed[0], l.position())) << l.id;
    for (const auto& o : r.landmarks) {
      if (&o != &l) {
        EXPECT_GE((o.position() - l.position()).norm(), 1.5 - 1e-12);
      }
    }
  }
  EXPECT_TRUE(holds_from_scratch(p, r.landmarks));
}

TEST(Placement, FixedLandmarksStayAndAreUsed) {
  auto p = load("t1-figure-eight-range-bearing");
  const auto free_run = place(p);
  p.landmarks = {free_run.landmarks[0], free_run.landmarks[1]};
  p.landmarks[0].fixed = p.landmarks[1].fixed = true;
  p.landmarks[0].id = "installed-A";
  p.landmarks[1].id = "installed-B";
  const auto r = place(p);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.fixed_count, 2);
  EXPECT_EQ(r.landmarks[0].id, "installed-A");
  EXPECT_EQ(r.landmarks[0].x, p.landmarks[0].x);
  EXPECT_EQ(r.landmarks[1].y, p.landmarks[1].y);
  EXPECT_TRUE(r.landmarks[0].fixed);
}

TEST(Placement, PruningNeverWorse) {
  for (const char* name : {"t4-sweep-range", "t2-square-bearing"}) {
    const auto p = load(name);
    placement::Options o;
    o.prune = false;
    const auto plain = placement::place_landmarks(p, o);
    const auto pruned = place(p);
    ASSERT_TRUE(plain.valid && pruned.valid);
    EXPECT_LE(pruned.placed_count, plain.placed_count) << name;
  }
}

TEST(Placement, InfeasibleTaskReportsWhereAndWhy) {
  auto p = load("t2-square-range-bearing");
  model::Region tiny;
  tiny.name = "impossible";
  tiny.d_max = 0.002;
  tiny.rect = Eigen::Vector4d(8.0, 3.0, 9.0, 4.0);
  tiny.polygon = model::rectangle(8.0, 3.0, 9.0, 4.0);
  p.regions.push_back(tiny);
  const auto r = place(p);
  EXPECT_FALSE(r.valid);
  ASSERT_TRUE(r.infeasible);
  EXPECT_EQ(r.infeasible->trajectory, "square");
  EXPECT_NEAR(r.infeasible->d_max, 0.002, 1e-12);
  EXPECT_GT(r.infeasible->best_a, 0.002);
  EXPECT_GE(r.infeasible->where.x(), 7.9);
  EXPECT_LE(r.infeasible->where.x(), 9.1);
  EXPECT_NE(r.infeasible->message.find("trajectory \"square\""), std::string::npos) << r.infeasible->message;

  auto q = load("t2-square-range-bearing");
  q.d_max = 0.01;  // below the initial uncertainty
  const auto r0 = place(q);
  ASSERT_TRUE(r0.infeasible);
  EXPECT_EQ(r0.infeasible->t, 0);
  EXPECT_NE(r0.infeasible->message.find("Sigma_0"), std::string::npos);
}

TEST(Placement, LandmarkCapStopsPlacement) {
  const auto p = load("t4-sweep-range");
  placement::Options o;
  o.max_landmarks = 3;
  const auto r = placement::place_landmarks(p, o);
  EXPECT_FALSE(r.valid);
  ASSERT_TRUE(r.infeasible);
  EXPECT_NE(r.infeasible->message.find("cap of 3"), std::string::npos);
  EXPECT_EQ(r.placed_count, 3);
}

TEST(Placement, ProgressAndCancellation) {
  const auto p = load("t4-sweep-range");
  base::CancelToken token;
  placement::Options o;
  o.cancel = &token;
  int reports = 0;
  o.progress = [&](const base::Progress& pr) {
    ++reports;
    EXPECT_EQ(pr.stage, "placing");
    if (reports == 2) token.cancel();
  };
  EXPECT_THROW(placement::place_landmarks(p, o), base::Cancelled);
  EXPECT_EQ(reports, 2);
}

// The editor draws the set as it grows: each report carries it, and the greedy's last report is the result.
TEST(Placement, ProgressCarriesTheGrowingSet) {
  const auto p = load("t1-figure-eight-range-bearing");
  placement::Options o;
  o.prune = false;
  std::vector<std::vector<Eigen::Vector2d>> seen;
  o.progress = [&](const placement::Growth& pr) { seen.push_back(pr.positions); };
  const auto r = placement::place_landmarks(p, o);
  ASSERT_GE(seen.size(), 2u);
  for (size_t i = 1; i < seen.size(); ++i) {
    ASSERT_GE(seen[i].size(), seen[i - 1].size());
    for (size_t j = 0; j < seen[i - 1].size(); ++j) EXPECT_EQ(seen[i][j], seen[i - 1][j]) << "the greedy only adds";
  }
  ASSERT_EQ(seen.back().size(), r.landmarks.size());
  for (size_t j = 0; j < r.landmarks.size(); ++j) EXPECT_EQ(seen.back()[j], r.landmarks[j].position());
}

TEST(Placement, RedundancySurvivesAnyOneMissing) {
  const auto p = load("t5-pick-place-range-bearing");
  placement::Options o;
  o.redundancy = true;
  const auto r = placement::place_landmarks(p, o);
  ASSERT_TRUE(r.valid) << (r.infeasible ? r.infeasible->message : "");
  EXPECT_GT(r.placed_count, place(p).placed_count);
  for (size_t j = 0; j < r.landmarks.size(); ++j) {
    auto rest = r.landmarks;
    rest.erase(rest.begin() + static_cast<long>(j));
    EXPECT_TRUE(holds_from_scratch(p, rest)) << "without " << r.landmarks[j].id;
  }
}

TEST(Placement, IdsAreStableAcrossReplans) {
  auto p = load("t1-figure-eight-range-bearing");
  const auto first = place(p);
  p.landmarks = first.landmarks;
  p.landmarks[0].label = "by the door";
  const auto again = place(p);
  ASSERT_EQ(again.landmarks.size(), first.landmarks.size());
  for (size_t i = 0; i < first.landmarks.size(); ++i) EXPECT_EQ(again.landmarks[i].id, first.landmarks[i].id);
  EXPECT_EQ(again.landmarks[0].label, "by the door");
}

// A distribution centre's hundreds of lights and sprinklers are found through a grid over the hall: every point
// gets the answer of testing every zone, on zone edges and corners, across cell borders and beyond the hall too.
TEST(Placement, ForbiddenZonesThroughTheirGridGiveEveryZonesAnswer) {
  project::Project p;
  p.bounds = {0.0, 0.0, 60.0, 40.0};
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> x(-2.0, 62.0), y(-2.0, 42.0), size(0.05, 6.0);
  for (int i = 0; i < 300; ++i) {
    const double x0 = x(rng), y0 = y(rng);
    p.mounting.forbidden.push_back(model::rectangle(x0, y0, x0 + size(rng), y0 + 0.3 * size(rng)));
  }
  p.mounting.forbidden.push_back({{10, 10}, {20, 12}, {12, 25}});  // not a box
  const auto c = placement::Constraints::of(p);
  ASSERT_FALSE(c.forbidden_cells.empty());
  std::uniform_real_distribution<double> px(0.0, 60.0), py(0.0, 40.0);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 5000; ++i) points.emplace_back(px(rng), py(rng));
  for (const auto& zone : p.mounting.forbidden) points.insert(points.end(), zone.begin(), zone.end());
  for (double v = 0.0; v <= 60.0; v += c.forbidden_cell) points.emplace_back(v, 0.5 * v), points.emplace_back(v, 40.0);
  int inside = 0;
  for (const auto& q : points) {
    bool any = false;
    for (const auto& zone : p.mounting.forbidden) any = any || model::contains(zone, q);
    ASSERT_EQ(c.in_forbidden(q), any) << q.transpose();
    inside += any;
  }
  EXPECT_GT(inside, 250);
}

}  // namespace
