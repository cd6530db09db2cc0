// The control variate (docs/model.md, Control variate): the inside probability against closed forms and
// sampling, the linearized loop against its exact mean, and the estimator's interval against the truth over
// independent seeds, in a nearly linear loop and in a strongly non-linear one.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>

#include "core/estimation/analysis.hpp"
#include "core/estimation/apriori.hpp"
#include "core/montecarlo/episode.hpp"
#include "core/montecarlo/inside_probability.hpp"
#include "core/montecarlo/montecarlo.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;

namespace {

std::shared_ptr<montecarlo::Task> cv_task(estimation::Linearization lin, std::vector<Eigen::Vector2d> landmarks) {
  auto task = std::make_shared<montecarlo::Task>();
  task->names.push_back("test");
  task->trajectories.push_back(std::move(lin));
  task->landmarks = std::move(landmarks);
  return task;
}

// A 1.2 m route among a grid of landmarks, with the reference robot's noise scaled by `noise`.
estimation::Linearization short_route(double noise, model::SensorType sensor, std::vector<Eigen::Vector2d>& landmarks) {
  auto profile = model::reference_profile();
  profile.sigma_v *= noise, profile.sigma_omega *= noise, profile.sigma_r *= noise, profile.sigma_b *= noise;
  profile.sigma0 *= noise;
  model::TrajectorySpec spec;
  spec.name = "short";
  spec.waypoints = {{{1.0, 1.0}, 0.0}, {{2.2, 1.0}, 0.0}};
  const auto traj = model::generate_trajectory(spec, profile);
  landmarks.clear();
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; j <= 2; ++j) landmarks.emplace_back(i + 0.37, j + 0.21);
  return estimation::linearize(traj, profile, sensor, 0.99, {}, 0.5);
}

}  // namespace

TEST(InsideProbability, CircleAndLineInClosedForm) {
  for (double sigma : {0.01, 0.1, 0.3, 1.0, 5.0})
    for (double d : {0.05, 0.5, 2.0}) {
      const double circle = -std::expm1(-d * d / (2.0 * sigma * sigma));
      EXPECT_NEAR(montecarlo::inside_probability(sigma * sigma, sigma * sigma, d), circle, 1e-12);
      // A hair off the circle goes through the quadrature and must land on the same value.
      EXPECT_NEAR(montecarlo::inside_probability(sigma * sigma, sigma * sigma * (1.0 - 1e-9), d), circle, 1e-9);
      // A flat ellipse is the 1-D normal: P(|N(0, l1)| <= d) = erf(d / sqrt(2 l1)).
      EXPECT_NEAR(montecarlo::inside_probability(sigma * sigma, 0.0, d), std::erf(d / (std::sqrt(2.0) * sigma)), 1e-9);
    }
  EXPECT_EQ(montecarlo::inside_probability(0.0, 0.0, 0.1), 1.0);
  EXPECT_EQ(montecarlo::inside_probability(1.0, 1.0, 0.0), 0.0);
}

// Against sampling, down to an eigenvalue ratio of 1e-6, and with a rotated covariance.
TEST(InsideProbability, AgreesWithSamplingForFlatEllipses) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01;
  constexpr int samples = 400'000;
  for (double ratio : {1.0, 0.3, 1e-2, 6.5e-5, 1e-6}) {
    const double l1 = 0.04, l2 = l1 * ratio, angle = 0.7;
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(angle).toRotationMatrix();
    const Eigen::Matrix2d S = R * Eigen::Vector2d(l1, l2).asDiagonal() * R.transpose();
    for (double d : {0.05, 0.2, 0.4}) {
      int inside = 0;
      for (int k = 0; k < samples; ++k) {
        const Eigen::Vector2d z(std::sqrt(l1) * n01(rng), std::sqrt(l2) * n01(rng));
        inside += (R * z).norm() <= d;
      }
      const double p = montecarlo::inside_probability(S, d), sampled = static_cast<double>(inside) / samples;
      const double se = std::sqrt(std::max(p * (1.0 - p), 1e-12) / samples);
      EXPECT_NEAR(sampled, p, 5.0 * se + 1e-6) << "ratio " << ratio << ", d " << d;
    }
  }
}

// The linearized loop beside the episodes is the 001 model exactly: the share of its steps inside d_max
// matches gamma, the mean of the closed-form inside probabilities, within its own sampling error.
TEST(ControlVariate, TheLinearLoopHasTheKnownMean) {
  std::vector<Eigen::Vector2d> landmarks;
  auto lin = short_route(1.0, model::SensorType::range_bearing, landmarks);
  for (auto& d : lin.d_max) d = 0.02;  // tight, so that the share is far from 1 and the test can fail
  const auto task = cv_task(lin, landmarks);
  montecarlo::Settings s;
  s.episodes = 4000;
  s.seed = 5;
  const auto r = montecarlo::run(task, s);
  const auto& t = r.trajectories[0];
  ASSERT_TRUE(t.control_variate);
  const double n = static_cast<double>(t.episodes), steps = t.T + 1.0;
  const double g = static_cast<double>(t.inside_linear) / (n * steps);
  const double var_g = (static_cast<double>(t.inside_linear_sq) / (steps * steps) - n * g * g) / (n - 1.0);
  EXPECT_LT(t.gamma, 0.9);
  EXPECT_NEAR(g, t.gamma, 4.0 * std::sqrt(var_g / n)) << "gamma " << t.gamma;
  // The real loop of a low-noise robot is nearly linear: the two loops agree closely, and the estimate with
  // the control variate is much tighter than the plain one.
  EXPECT_GT(t.variance_reduction, 3.0);
  EXPECT_LT(t.interval.hi - t.interval.lo, t.interval_plain.hi - t.interval_plain.lo);
}

TEST(ControlVariate, OffGivesThePlainEstimateAndTheSameRealLoop) {
  std::vector<Eigen::Vector2d> landmarks;
  auto lin = short_route(1.0, model::SensorType::bearing, landmarks);
  const auto task = cv_task(lin, landmarks);
  montecarlo::Settings on, off;
  on.episodes = off.episodes = 300;
  off.control_variate = false;
  const auto a = montecarlo::run(task, on), b = montecarlo::run(task, off);
  // The linear loop draws from a stream of its own: the real loop's counts do not change.
  EXPECT_EQ(a.inside, b.inside);
  EXPECT_EQ(a.trajectories[0].misses, b.trajectories[0].misses);
  EXPECT_EQ(b.trajectories[0].p_mc, b.trajectories[0].p_mc_plain);
  EXPECT_DOUBLE_EQ(a.trajectories[0].p_mc_plain, b.trajectories[0].p_mc);
  EXPECT_EQ(b.variance_reduction, 1.0);
}

// The interval with the control variate covers the true p_MC for about 95% of independent seeds, in the
// nearly linear loop (the truth in closed form) and in a strongly non-linear one (the truth from a run 40x
// longer, whose own error is a sixth of one seed's).
TEST(ControlVariate, IntervalCoversTheTruthOverSeeds) {
  struct Case {
    const char* name;
    double noise;
    model::SensorType sensor;
    double d_scale;
  };
  for (const Case c : {Case{"nearly linear", 0.02, model::SensorType::range_bearing, 1.6},
                       Case{"non-linear", 2.5, model::SensorType::bearing, 1.2}}) {
    std::vector<Eigen::Vector2d> landmarks;
    auto lin = short_route(c.noise, c.sensor, landmarks);
    const auto ap = estimation::apriori_covariances(lin, landmarks);
    for (int t = 0; t <= lin.T(); ++t) lin.d_max[t] = c.d_scale * std::sqrt(ap.S[t].topLeftCorner<2, 2>().trace());
    const auto task = cv_task(lin, landmarks);
    double truth = 0.0;
    if (c.noise < 0.1) {
      for (int t = 0; t <= lin.T(); ++t)
        truth += montecarlo::inside_probability(ap.S[t].topLeftCorner<2, 2>(), lin.d_max[t]) / (lin.T() + 1);
    } else {
      montecarlo::Settings big;
      big.episodes = 40'000;
      big.seed = 999'999;
      truth = montecarlo::run(task, big).p_mc;
    }
    int covered = 0;
    double reduction = 0.0;
    constexpr int seeds = 200;
    for (int k = 0; k < seeds; ++k) {
      montecarlo::Settings s;
      s.episodes = 1000;
      s.seed = 5000 + k;
      const auto& t = montecarlo::run(task, s).trajectories[0];
      covered += t.interval.lo <= truth && truth <= t.interval.hi;
      reduction += t.variance_reduction / seeds;
    }
    const double coverage = static_cast<double>(covered) / seeds;
    std::printf("%s: coverage %.3f, mean variance reduction %.2f (truth %.5f)\n", c.name, coverage, reduction, truth);
    EXPECT_GE(coverage, 0.93) << c.name;
    EXPECT_LE(coverage, 0.97) << c.name;
    EXPECT_GT(reduction, 1.0) << c.name;
  }
}

// After an edit only the routes whose inputs changed run their episodes again (the editor's live run), and
// the result is the one a fresh run gives, to the bit.
TEST(MonteCarloReuse, OnlyTheRouteNearAnEditRunsAgainAndTheResultIsTheSame) {
  const auto profile = model::reference_profile();
  auto route = [&](double y) {
    model::TrajectorySpec spec;
    spec.waypoints = {{{1.0, y}, 0.0}, {{9.0, y}, 0.0}};
    auto lin = estimation::linearize(model::generate_trajectory(spec, profile), profile,
                                     model::SensorType::range_bearing, 0.99, {}, 0.5);
    for (auto& d : lin.d_max) d = 0.05;  // tight, so that an edit shows in the counts
    return lin;
  };
  auto task = std::make_shared<montecarlo::Task>();
  task->trajectories = {route(1.0), route(40.0)};
  task->names = {"south", "north"};
  for (double x = 1.5; x < 9.0; x += 1.5) task->landmarks.emplace_back(x, 2.0), task->landmarks.emplace_back(x, 39.0);
  montecarlo::Settings s;
  s.episodes = 600;
  s.batch = 200;
  const auto first = montecarlo::run(task, s);
  ASSERT_TRUE(first.memo);

  // Move a landmark beside the north route: the south route keeps its episodes.
  auto edited = std::make_shared<montecarlo::Task>(*task);
  edited->landmarks[1] += Eigen::Vector2d(0.3, 0.0);
  const auto again = montecarlo::run(edited, s, {}, nullptr, first.memo);
  const auto fresh = montecarlo::run(edited, s);
  EXPECT_EQ(again.reused_trajectories, 1);
  EXPECT_EQ(fresh.reused_trajectories, 0);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(again.trajectories[i].inside, fresh.trajectories[i].inside) << i;
    EXPECT_EQ(again.trajectories[i].inside_sq, fresh.trajectories[i].inside_sq) << i;
    EXPECT_EQ(again.trajectories[i].inside_linear, fresh.trajectories[i].inside_linear) << i;
    EXPECT_EQ(again.trajectories[i].misses, fresh.trajectories[i].misses) << i;
    EXPECT_EQ(again.trajectories[i].p_mc, fresh.trajectories[i].p_mc) << i;
  }
  EXPECT_EQ(again.p_mc, fresh.p_mc);
  EXPECT_NE(again.trajectories[1].inside_linear + again.trajectories[1].inside,
            first.trajectories[1].inside_linear + first.trajectories[1].inside)
      << "the edit changes the north route";

  // A landmark far from both routes changes neither.
  auto far = std::make_shared<montecarlo::Task>(*task);
  far->landmarks.emplace_back(100.0, 100.0);
  EXPECT_EQ(montecarlo::run(far, s, {}, nullptr, first.memo).reused_trajectories, 2);
  // Other settings (a seed) reuse nothing.
  auto seeded = s;
  seeded.seed = 2;
  EXPECT_EQ(montecarlo::run(task, seeded, {}, nullptr, first.memo).reused_trajectories, 0);
}

namespace {
estimation::Linearization straight_route(double y, double d_max) {
  const auto profile = model::reference_profile();
  model::TrajectorySpec spec;
  spec.waypoints = {{{1.0, y}, 0.0}, {{9.0, y}, 0.0}};
  auto lin = estimation::linearize(model::generate_trajectory(spec, profile), profile, model::SensorType::range_bearing,
                                   0.99, {}, 0.5);
  for (auto& d : lin.d_max) d = d_max;
  return lin;
}
}  // namespace

// "Run more" in the editor: a longer run of the same batches takes the shorter run's batches as they are
// and gives, to the bit, what a fresh run of its length gives; a batch the shorter run cut short is run again.
TEST(MonteCarloReuse, ALongerRunContinuesAShorterOne) {
  auto task = std::make_shared<montecarlo::Task>();
  task->trajectories = {straight_route(1.0, 0.05)};
  task->names = {"south"};
  for (double x = 1.5; x < 9.0; x += 1.5) task->landmarks.emplace_back(x, 2.0);
  montecarlo::Settings s;
  s.batch = 200;
  s.episodes = 600;
  const auto shorter = montecarlo::run(task, s);
  s.episodes = 1000;
  const auto longer = montecarlo::run(task, s, {}, nullptr, shorter.memo);
  const auto fresh = montecarlo::run(task, s);
  EXPECT_EQ(longer.reused_trajectories, 1);
  EXPECT_EQ(longer.episodes_done, 1000);
  EXPECT_EQ(longer.trajectories[0].inside, fresh.trajectories[0].inside);
  EXPECT_EQ(longer.trajectories[0].inside_sq, fresh.trajectories[0].inside_sq);
  EXPECT_EQ(longer.trajectories[0].misses, fresh.trajectories[0].misses);
  EXPECT_EQ(longer.p_mc, fresh.p_mc);
  EXPECT_NE(longer.trajectories[0].inside, shorter.trajectories[0].inside);
  // 500 episodes end their third batch at 500: a run of 1000 runs that batch again, and still agrees.
  s.episodes = 500;
  const auto cut = montecarlo::run(task, s);
  s.episodes = 1000;
  const auto after_cut = montecarlo::run(task, s, {}, nullptr, cut.memo);
  EXPECT_EQ(after_cut.trajectories[0].inside, fresh.trajectories[0].inside);
  EXPECT_EQ(after_cut.trajectories[0].misses, fresh.trajectories[0].misses);
}

// The editor's automatic run goes on while a route is undecided, though one failing route already
// decides the overall verdict; a plain automatic run stops there.
TEST(MonteCarloReuse, AnEveryRouteRunGoesOnForTheUndecidedRoute) {
  // The d_max at which the north route's p_MC is nearest p_min 0.99: undecided for a while.
  auto task = std::make_shared<montecarlo::Task>();
  for (double x = 1.5; x < 9.0; x += 1.5) task->landmarks.emplace_back(x, 2.0), task->landmarks.emplace_back(x, 41.0);
  montecarlo::Settings probe;
  probe.episodes = 1000;
  double best = 0.0, gap = 1.0;
  for (double d = 0.08; d <= 0.4; d += 0.01) {
    auto one = std::make_shared<montecarlo::Task>(*task);
    one->trajectories = {straight_route(40.0, d)};
    one->names = {"north"};
    const double p = montecarlo::run(one, probe).p_mc;
    if (std::abs(p - 0.99) < gap) gap = std::abs(p - 0.99), best = d;
  }
  ASSERT_LT(gap, 0.005) << "no d_max puts the route near p_min";
  task->trajectories = {straight_route(1.0, 0.03), straight_route(40.0, best)};
  task->names = {"south", "north"};
  montecarlo::Settings s;
  s.until_decided = true;
  s.episodes = 20000;
  const auto plain = montecarlo::run(task, s);
  EXPECT_EQ(plain.verdict, montecarlo::Verdict::fails);
  EXPECT_EQ(plain.episodes_done, montecarlo::auto_batch) << "the failing route decides at once";
  s.every_route = true;
  const auto every = montecarlo::run(task, s);
  EXPECT_GT(every.episodes_done, plain.episodes_done);
  EXPECT_TRUE(every.every_route_decided(montecarlo::z99) || every.episodes_done == s.episodes);
  EXPECT_FALSE(plain.every_route_decided(montecarlo::z99));
}

// The editor's Monte Carlo takes its task from the analysis it just published: the same task, to the bit,
// as linearizing the project again, with a route the analysis could not analyse left out.
TEST(MonteCarloReuse, ATaskFromTheAnalysisIsTheProjectsTask) {
  auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t2-square-range-bearing.json").project;
  const auto a = estimation::analyze(p);
  montecarlo::Settings s;
  s.episodes = 200;
  const auto from_project = montecarlo::run(montecarlo::make_task(p), s);
  const auto from_analysis = montecarlo::run(montecarlo::make_task(p, a), s);
  ASSERT_EQ(from_analysis.trajectories.size(), from_project.trajectories.size());
  for (size_t i = 0; i < from_project.trajectories.size(); ++i) {
    EXPECT_EQ(from_analysis.trajectories[i].name, from_project.trajectories[i].name);
    EXPECT_EQ(from_analysis.trajectories[i].inside, from_project.trajectories[i].inside);
    EXPECT_EQ(from_analysis.trajectories[i].misses, from_project.trajectories[i].misses);
  }
  EXPECT_EQ(from_analysis.p_mc, from_project.p_mc);
  auto broken = a;
  broken.trajectories[0].broken = "/trajectories/0: needs at least two waypoints";
  EXPECT_EQ(montecarlo::make_task(p, broken)->trajectories.size(), a.trajectories.size() - 1);
}
