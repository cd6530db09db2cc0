// Monte Carlo validation (000 V-B; docs/model.md): agreement with the Gaussian S_t in a nearly linear case,
// determinism, cancellation, no NaN.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <thread>

#include "core/estimation/analysis.hpp"
#include "core/estimation/apriori.hpp"
#include "core/model/hardware_profiles.hpp"
#include "core/montecarlo/montecarlo.hpp"
#include "core/montecarlo/rng.hpp"
#include "support/random_tasks.hpp"
#include "support/slowdown.hpp"

using namespace waymark;

namespace {

// The mass of N(0, S) outside the circle of radius d: in the eigenbasis, integrate the radial part in
// closed form, int_0^d exp(-r^2 a(phi) / 2) r dr = (1 - exp(-d^2 a / 2)) / a, a = cos^2/l1 + sin^2/l2,
// and the angle by the trapezoid rule (spectrally accurate for a periodic integrand).
double gaussian_mass_outside(const Eigen::Matrix2d& S, double d) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
  const double l1 = es.eigenvalues()[0], l2 = es.eigenvalues()[1];
  constexpr int n = 2000;
  double inside = 0.0;
  for (int i = 0; i < n; ++i) {
    const double phi = 2.0 * std::numbers::pi * i / n;
    const double a = std::cos(phi) * std::cos(phi) / l1 + std::sin(phi) * std::sin(phi) / l2;
    inside += -std::expm1(-0.5 * d * d * a) / a;
  }
  inside *= (2.0 * std::numbers::pi / n) / (2.0 * std::numbers::pi * std::sqrt(l1 * l2));
  return 1.0 - inside;
}

std::shared_ptr<montecarlo::Task> task_of(estimation::Linearization lin, std::vector<Eigen::Vector2d> landmarks) {
  auto task = std::make_shared<montecarlo::Task>();
  task->names.push_back(lin.x.empty() ? "" : "test");
  task->trajectories.push_back(std::move(lin));
  task->landmarks = std::move(landmarks);
  return task;
}

// A 20 m random path and 30 random landmarks: the plan the verdict and auto-stop tests judge.
std::shared_ptr<montecarlo::Task> twenty_metre_task() {
  std::mt19937_64 rng(5);
  auto lin = test_support::random_linearization(rng, 20.0);
  const auto landmarks = test_support::random_landmarks(rng, 30);
  return task_of(lin, landmarks);
}

// The reference robot with 1/50 of its noise: the closed loop is linear to first order, so the true
// deviation at t is N(0, S_t) and Monte Carlo can be held against closed forms.
model::RobotProfile quiet_profile() {
  auto profile = model::reference_profile();
  profile.sigma_v /= 50, profile.sigma_omega /= 50, profile.sigma_r /= 50, profile.sigma_b /= 50;
  profile.sigma0 /= 50;
  return profile;
}

void expect_no_nan(const montecarlo::Result& r) {
  EXPECT_TRUE(std::isfinite(r.p_mc));
  EXPECT_TRUE(std::isfinite(r.interval.lo) && std::isfinite(r.interval.hi));
  for (const auto& t : r.trajectories) {
    EXPECT_TRUE(std::isfinite(t.p_mc) && std::isfinite(t.episode_se));
    EXPECT_LE(t.interval.lo, t.p_mc);
    EXPECT_GE(t.interval.hi, t.p_mc);
    for (double s : t.miss_share()) ASSERT_TRUE(s >= 0.0 && s <= 1.0);
    EXPECT_TRUE(std::isfinite(t.worst.mean_miss) && std::isfinite(t.worst.length));
  }
}

}  // namespace

TEST(MonteCarlo, WilsonInterval) {
  const auto i = montecarlo::wilson_interval(81, 263);  // Wilson's textbook example: [0.2553, 0.3662]
  EXPECT_NEAR(i.lo, 0.2553, 1e-4);
  EXPECT_NEAR(i.hi, 0.3662, 1e-4);
  const auto all = montecarlo::wilson_interval(1000, 1000);
  EXPECT_EQ(all.hi, 1.0);
  EXPECT_NEAR(all.lo, 0.99617, 1e-5);
  EXPECT_EQ(montecarlo::wilson_interval(0, 0).lo, 0.0);
  for (std::int64_t n : {1, 7, 250, 300, 4999}) {  // exact ends at p = 0 and 1, whatever the rounding
    EXPECT_EQ(montecarlo::wilson_interval(n, n).hi, 1.0) << n;
    EXPECT_EQ(montecarlo::wilson_interval(0, n).lo, 0.0) << n;
  }
}

TEST(MonteCarlo, RngIsSeededByCounter) {
  montecarlo::Rng a(7, 0, 3), b(7, 0, 3), c(7, 0, 4), d(7, 1, 3);
  const auto x = a.next();
  EXPECT_EQ(x, b.next());
  EXPECT_NE(x, c.next());
  EXPECT_NE(x, d.next());
  // The ziggurat's normals: moments and tail masses of N(0, 1) (Phi(-1) = 0.158655, 2 Phi(-3) = 0.0026998,
  // 2 Phi(-3.5) = 4.6525e-4, beyond the ziggurat's tail start r = 3.4426).
  double sum = 0.0, sq = 0.0, quart = 0.0;
  long above1 = 0, beyond3 = 0, beyond35 = 0;
  montecarlo::Rng r(1, 0, 0);
  constexpr int n = 1'000'000;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z, sq += z * z, quart += z * z * z * z;
    above1 += z > 1.0, beyond3 += std::abs(z) > 3.0, beyond35 += std::abs(z) > 3.5;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.005);
  EXPECT_NEAR(sq / n, 1.0, 0.005);
  EXPECT_NEAR(quart / n, 3.0, 0.05);
  EXPECT_NEAR(static_cast<double>(above1) / n, 0.158655, 0.0015);
  EXPECT_NEAR(static_cast<double>(beyond3) / n, 0.0026998, 0.0003);
  EXPECT_NEAR(static_cast<double>(beyond35) / n, 4.6525e-4, 0.0001);
  double uniform_sum = 0.0;
  for (int i = 0; i < 100000; ++i) uniform_sum += r.uniform();
  EXPECT_NEAR(uniform_sum / 100000, 0.5, 0.005);
}

TEST(MonteCarlo, WorstStretchIsTheLargestExcess) {
  std::vector<model::State> x(8);
  for (int t = 0; t < 8; ++t) x[t] = model::State(t * 0.1, 0.0, 0.0);
  // Excess over 1 - p_min = 0.1: -.1 .05 .02 -.1 -.1 .2 .04 -.1; steps 5..6 hold the largest sum.
  const std::vector<double> share{0.0, 0.15, 0.12, 0.0, 0.0, 0.3, 0.14, 0.0};
  const auto s = montecarlo::worst_stretch(share, 0.9, x);
  EXPECT_EQ(s.t_begin, 5);
  EXPECT_EQ(s.t_end, 6);
  EXPECT_EQ(s.peak_t, 5);
  EXPECT_DOUBLE_EQ(s.peak_miss, 0.3);
  EXPECT_NEAR(s.length, 0.1, 1e-12);
  const std::vector<double> fine{0.0, 0.004, 0.001};
  const auto f = montecarlo::worst_stretch(fine, 0.99, x);
  EXPECT_EQ(f.t_begin, 1);
  EXPECT_EQ(f.t_end, 1);
}

TEST(MonteCarlo, NearlyLinearMissShareMatchesGaussian) {
  // Noise 1/50 of the reference robot's and landmarks on a 1 m grid: the loop is linear to first order,
  // so the true deviation at t is N(0, S_t) and the share of episodes outside d_max(t) is its mass there.
  const auto profile = quiet_profile();
  model::TrajectorySpec spec;
  spec.name = "square";
  spec.waypoints = {{{1.0, 1.0}, 0.0}, {{5.0, 1.0}, 0.0}, {{5.0, 4.0}, 0.0}};
  const auto traj = model::generate_trajectory(spec, profile);
  auto lin = estimation::linearize(traj, profile, model::SensorType::range_bearing, 0.99, {}, 0.5);
  std::vector<Eigen::Vector2d> landmarks;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 5; ++j) landmarks.emplace_back(i + 0.37, j + 0.21);  // off the path's lines
  const auto ap = estimation::apriori_covariances(lin, landmarks);
  // d_max chosen per step so that about a quarter of the mass lies outside: a sensitive test.
  std::vector<double> predicted(lin.T() + 1);
  for (int t = 0; t <= lin.T(); ++t) {
    const Eigen::Matrix2d Sp = ap.S[t].topLeftCorner<2, 2>();
    lin.d_max[t] = 1.2 * std::sqrt(Sp.trace());
    predicted[t] = gaussian_mass_outside(Sp, lin.d_max[t]);
  }
  montecarlo::Settings s;
  s.episodes = 2000;
  s.seed = 11;
  const auto r = montecarlo::run(task_of(lin, landmarks), s);
  const auto share = r.trajectories[0].miss_share();
  const double n = static_cast<double>(s.episodes);
  double worst_z = 0.0, mean_share = 0.0, mean_pred = 0.0;
  for (int t = 0; t <= lin.T(); ++t) {
    const double p = predicted[t];
    ASSERT_GT(p, 0.05);
    ASSERT_LT(p, 0.6);
    const double z = std::abs(share[t] - p) / std::sqrt(p * (1.0 - p) / n);
    worst_z = std::max(worst_z, z);
    mean_share += share[t] / (lin.T() + 1), mean_pred += p / (lin.T() + 1);
  }
  // Per step the episodes are independent, so the share is binomial: over ~200 steps the largest of the
  // standardised errors stays below 4.5 sigma; the mean over steps within 3 sigma of one step's error.
  EXPECT_LT(worst_z, 4.5);
  EXPECT_NEAR(mean_share, mean_pred, 3.0 * std::sqrt(mean_pred * (1 - mean_pred) / n));
  EXPECT_EQ(r.diverged, 0);
  RecordProperty("worst_z", std::to_string(worst_z));
}

TEST(MonteCarlo, BitIdenticalForAnyThreadsAndBatch) {
  std::mt19937_64 rng(42);
  auto task = std::make_shared<montecarlo::Task>();
  for (int i = 0; i < 2; ++i) {
    task->trajectories.push_back(test_support::random_linearization(rng, 25.0, model::SensorType::bearing));
    task->names.push_back("r" + std::to_string(i));
  }
  task->landmarks = test_support::random_landmarks(rng, 25);
  montecarlo::Settings s;
  s.episodes = 60;
  s.seed = 2024;
  std::vector<montecarlo::Result> runs;
  for (auto [threads, batch] : {std::pair{1, 0}, {2, 7}, {2, 60}, {1, 1}, {2, 13}}) {
    s.threads = threads, s.batch = batch;
    int calls = 0;
    runs.push_back(montecarlo::run(task, s, [&](const montecarlo::Result&) { ++calls; }));
    EXPECT_EQ(calls, batch == 0 ? 1 : (60 + batch - 1) / batch);
  }
  for (const auto& r : runs) {
    EXPECT_EQ(r.p_mc, runs[0].p_mc);  // bitwise
    EXPECT_EQ(r.inside, runs[0].inside);
    for (size_t i = 0; i < r.trajectories.size(); ++i) {
      EXPECT_EQ(r.trajectories[i].misses, runs[0].trajectories[i].misses);
      EXPECT_EQ(r.trajectories[i].p_mc, runs[0].trajectories[i].p_mc);
      EXPECT_EQ(r.trajectories[i].episode_se, runs[0].trajectories[i].episode_se);
    }
  }
  EXPECT_LT(runs[0].p_mc, 1.0);  // something happened
  s.seed = 2025;
  EXPECT_NE(montecarlo::run(task, s).inside, runs[0].inside);
}

TEST(MonteCarlo, StreamsCumulativeBatches) {
  std::mt19937_64 rng(3);
  auto task = task_of(test_support::random_linearization(rng, 15.0), test_support::random_landmarks(rng, 20));
  montecarlo::Settings s;
  s.episodes = 50, s.batch = 20;
  std::vector<std::int64_t> done;
  const auto r = montecarlo::run(task, s, [&](const montecarlo::Result& b) {
    done.push_back(b.episodes_done);
    EXPECT_EQ(b.episodes_total, 50);
  });
  EXPECT_EQ(done, (std::vector<std::int64_t>{20, 40, 50}));
  EXPECT_TRUE(r.complete());
}

TEST(MonteCarlo, CancelsWithin50ms) {
  std::mt19937_64 rng(9);
  auto task = task_of(test_support::random_linearization(rng, 300.0), test_support::random_landmarks(rng, 20));
  montecarlo::Settings s;
  s.episodes = montecarlo::max_episodes;
  base::CancelToken token;
  std::atomic<bool> cancelled{false};
  std::chrono::steady_clock::time_point returned;
  std::thread worker([&] {
    try {
      montecarlo::run(task, s, {}, &token);
    } catch (const base::Cancelled&) {
      cancelled = true;
    }
    returned = std::chrono::steady_clock::now();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const auto asked = std::chrono::steady_clock::now();
  token.cancel();
  worker.join();
  EXPECT_TRUE(cancelled);
  const double latency = std::chrono::duration<double>(returned - asked).count();
  EXPECT_LT(latency, 0.05 * test_support::slowdown);
  RecordProperty("cancel_latency_ms", std::to_string(latency * 1e3));

  // From the callback: the run stops before the next batch.
  token.reset();
  s.episodes = 40, s.batch = 10;
  int calls = 0;
  EXPECT_THROW(montecarlo::run(
                   task, s, [&](const montecarlo::Result&) { ++calls, token.cancel(); }, &token),
               base::Cancelled);
  EXPECT_EQ(calls, 1);
}

TEST(MonteCarlo, NoLandmarksGivesAFiniteResult) {
  std::mt19937_64 rng(5);
  auto task = task_of(test_support::random_linearization(rng, 60.0, model::SensorType::bearing), {});
  montecarlo::Settings s;
  s.episodes = 200;
  const auto r = montecarlo::run(task, s);
  expect_no_nan(r);
  EXPECT_EQ(r.diverged, 0);
  EXPECT_LT(r.p_mc, 0.99);  // dead reckoning over 60 m drifts out of 0.5 m
  EXPECT_GT(r.p_mc, 0.0);
  EXPECT_GT(r.trajectories[0].worst.peak_miss, 0.01);
}

TEST(MonteCarlo, DivergingEpisodesAreFailuresNotNaN) {
  std::mt19937_64 rng(6);
  auto profile = model::reference_profile();
  profile.sigma_v = 1e160;  // the first step throws the robot beyond any finite hall
  const auto traj = model::generate_trajectory(test_support::random_spec(rng, 10.0), profile);
  auto task = task_of(estimation::linearize(traj, profile, model::SensorType::range, 0.99, {}, 0.5),
                      test_support::random_landmarks(rng, 20));
  montecarlo::Settings s;
  s.episodes = 30;
  const auto r = montecarlo::run(task, s);
  expect_no_nan(r);
  const auto& t = r.trajectories[0];
  EXPECT_EQ(t.diverged, 30);
  EXPECT_EQ(t.first_diverged, 0);
  EXPECT_EQ(t.inside, 30);  // only t = 0, before any motion
  EXPECT_DOUBLE_EQ(t.p_mc, 1.0 / (t.T + 1));
}

TEST(MonteCarlo, ReadsTheProjectSection) {
  std::vector<std::string> warnings;
  const auto s = project::read_montecarlo_settings(nlohmann::json{{"episodes", 250}, {"seed", 99}, {"colour", "red"}},
                                                   "p.json", &warnings);
  EXPECT_EQ(s.episodes, 250);
  EXPECT_EQ(s.seed, 99u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("/montecarlo/colour"), std::string::npos);
  EXPECT_EQ(project::read_montecarlo_settings(nlohmann::json::object(), "p.json", nullptr).episodes, 1000);
  try {
    project::read_montecarlo_settings(nlohmann::json{{"episodes", -3}}, "p.json", nullptr);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("p.json: /montecarlo/episodes"), std::string::npos) << e.what();
  }
  EXPECT_THROW(project::read_montecarlo_settings(nlohmann::json{{"seed", 1.5}}, "p.json", nullptr), Error);
}

TEST(MonteCarlo, WithoutNoiseTheLoopFollowsTheDesiredPath) {
  // x*_t = f(x*_{t-1}, u*_t, 0) exactly, so with every noise zero the true state never leaves x*.
  std::mt19937_64 rng(8);
  auto profile = model::reference_profile();
  profile.sigma_v = profile.sigma_omega = profile.sigma_r = profile.sigma_b = 0.0;
  profile.sigma0.setZero();
  const auto traj = model::generate_trajectory(test_support::random_spec(rng, 30.0), profile);
  auto lin = estimation::linearize(traj, profile, model::SensorType::bearing, 0.99, {}, 0.5);
  for (auto& d : lin.d_max) d = 1e-9;
  montecarlo::Settings s;
  s.episodes = 3;
  const auto r = montecarlo::run(task_of(lin, {}), s);
  EXPECT_EQ(r.inside, r.pairs);
  EXPECT_EQ(r.p_mc, 1.0);
}

// docs/model.md, Confidence: the interval over episodes is honest where the pair interval is not. In the
// nearly linear loop the true p_MC is known (one minus the mean Gaussian mass outside d_max): the 95%
// interval from 1000 episodes must cover it for about 95% of independent seeds; the Wilson interval over
// (episode, t) pairs, which treats correlated steps as independent, covers it far less often.
TEST(MonteCarloConfidence, EpisodeIntervalCoversTheTrueValueAndThePairIntervalDoesNot) {
  const auto profile = quiet_profile();
  model::TrajectorySpec spec;
  spec.name = "short";
  spec.waypoints = {{{1.0, 1.0}, 0.0}, {{2.2, 1.0}, 0.0}};
  const auto traj = model::generate_trajectory(spec, profile);
  auto lin = estimation::linearize(traj, profile, model::SensorType::range_bearing, 0.99, {}, 0.5);
  std::vector<Eigen::Vector2d> landmarks;
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; j <= 2; ++j) landmarks.emplace_back(i + 0.37, j + 0.21);
  const auto ap = estimation::apriori_covariances(lin, landmarks);
  double truth = 0.0;
  for (int t = 0; t <= lin.T(); ++t) {
    const Eigen::Matrix2d Sp = ap.S[t].topLeftCorner<2, 2>();
    lin.d_max[t] = 1.6 * std::sqrt(Sp.trace());
    truth += (1.0 - gaussian_mass_outside(Sp, lin.d_max[t])) / (lin.T() + 1);
  }
  const auto task = task_of(lin, landmarks);
  int covered = 0, pair_covered = 0;
  constexpr int seeds = 200;
  for (int k = 0; k < seeds; ++k) {
    montecarlo::Settings s;
    s.episodes = 1000;
    s.seed = 1000 + k;
    const auto r = montecarlo::run(task, s);
    const auto& t = r.trajectories[0];
    covered += t.interval.lo <= truth && truth <= t.interval.hi;
    const auto pairs = montecarlo::wilson_interval(t.inside, t.pairs);
    pair_covered += pairs.lo <= truth && truth <= pairs.hi;
  }
  const double coverage = static_cast<double>(covered) / seeds,
               pair_coverage = static_cast<double>(pair_covered) / seeds;
  RecordProperty("coverage", std::to_string(coverage));
  RecordProperty("pair_coverage", std::to_string(pair_coverage));
  EXPECT_GE(coverage, 0.93) << "truth " << truth;
  EXPECT_LE(coverage, 0.97) << "truth " << truth;
  EXPECT_LT(pair_coverage, 0.85) << "the pair interval is too narrow";
  std::printf("coverage over episodes %.3f, over pairs %.3f (truth %.5f, T %d)\n", coverage, pair_coverage, truth,
              lin.T());
}

TEST(MonteCarloConfidence, VerdictAtTheBoundaries) {
  using montecarlo::Verdict;
  EXPECT_EQ(montecarlo::verdict({0.99, 0.995}, 0.99), Verdict::meets) << "lower bound equal to p_min meets";
  EXPECT_EQ(montecarlo::verdict({0.98, 0.98999}, 0.99), Verdict::fails);
  EXPECT_EQ(montecarlo::verdict({0.98, 0.99}, 0.99), Verdict::undecided) << "upper bound equal to p_min is not below";
  EXPECT_EQ(montecarlo::verdict({0.9899, 0.9999}, 0.99), Verdict::undecided);
  // The interval over episodes: f = 1, 1, 0.5, 0.5 over 4 episodes of 2 steps: mean 0.75, s = 0.288675.
  const auto i = montecarlo::episode_interval(4, 2, 6, 4 + 4 + 1 + 1, 1.96);
  EXPECT_NEAR(i.lo, 0.75 - 1.96 * 0.288675134594813 / 2.0, 1e-12);
  EXPECT_NEAR(i.hi, std::min(1.0, 0.75 + 1.96 * 0.288675134594813 / 2.0), 1e-12);
  // No spread, all inside: Wilson's interval of n successes in n.
  const auto all = montecarlo::episode_interval(100, 10, 1000, 100 * 100, montecarlo::z95);
  EXPECT_DOUBLE_EQ(all.lo, montecarlo::wilson_interval(100, 100).lo);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
}

// --episodes auto: a clear case stops after its first batches; a borderline one runs to the cap. Either
// way the result is the same for any thread count.
TEST(MonteCarloConfidence, AutoStopsEarlyWhenClearAndRunsToTheCapWhenNot) {
  auto task = twenty_metre_task();
  montecarlo::Settings s;
  s.until_decided = true;
  s.episodes = 5000;
  s.seed = 3;
  task->p_min = 0.5;  // far below whatever this plan reaches: decided at once
  auto clear = montecarlo::run(task, s);
  EXPECT_TRUE(clear.stopped_early);
  EXPECT_EQ(clear.episodes_done, montecarlo::auto_batch);
  EXPECT_EQ(clear.verdict, montecarlo::Verdict::meets);
  // p_min at the plan's own p_MC: it can never be decided, so the run goes to the cap.
  montecarlo::Settings fixed = s;
  fixed.until_decided = false;
  task->p_min = montecarlo::run(task, fixed).p_mc;
  const auto borderline = montecarlo::run(task, s);
  EXPECT_FALSE(borderline.stopped_early);
  EXPECT_EQ(borderline.episodes_done, s.episodes);
  EXPECT_EQ(borderline.verdict, montecarlo::Verdict::undecided);
  s.threads = 1;
  const auto one = montecarlo::run(task, s);
  EXPECT_EQ(one.episodes_done, borderline.episodes_done);
  EXPECT_EQ(one.inside, borderline.inside);
}

// The run guarantee: p_run's Wilson interval over episodes against p_min decides, and an automatic run
// stops on that verdict. A plan can meet p_min for steps and still fail it for whole runs.
TEST(MonteCarloConfidence, TheRunGuaranteeJudgesPRunAndStopsOnIt) {
  auto task = twenty_metre_task();
  montecarlo::Settings fixed;
  fixed.episodes = 2000;
  fixed.seed = 3;
  const auto full = montecarlo::run(task, fixed);
  ASSERT_LT(full.p_run, full.p_mc);
  // p_min between the two: far enough from both that 2000 episodes decide either way.
  const double gap = full.p_mc - full.p_run;
  task->p_min = full.p_run + 0.5 * gap;
  const auto both = montecarlo::run(task, fixed);
  ASSERT_GT(both.interval.lo, task->p_min) << "p_MC must clearly meet for this test";
  ASSERT_LT(both.p_run_interval.hi, task->p_min) << "p_run must clearly fail for this test";
  EXPECT_EQ(both.verdict, montecarlo::Verdict::meets);
  EXPECT_EQ(both.run_verdict, montecarlo::Verdict::fails);
  EXPECT_EQ(both.decisive(), montecarlo::Verdict::meets) << "steps is the default";
  for (const auto& t : both.trajectories) {
    EXPECT_EQ(t.run_verdict, montecarlo::verdict(t.p_run_interval, task->p_min));
    EXPECT_EQ(t.p_run_interval.lo, montecarlo::wilson_interval(t.clean, t.episodes).lo);
  }
  montecarlo::Settings run = fixed;
  run.guarantee = montecarlo::Guarantee::run;
  run.until_decided = true;
  run.episodes = 100000;
  const auto automatic = montecarlo::run(task, run);
  EXPECT_TRUE(automatic.stopped_early);
  EXPECT_EQ(automatic.decisive(), montecarlo::Verdict::fails);
  EXPECT_EQ(automatic.verdict_at(montecarlo::z99, montecarlo::Guarantee::run), montecarlo::Verdict::fails);
  // Stopped at the first batch whose p_run verdict at 99% is decided: the batch before was not.
  if (automatic.episodes_done > montecarlo::auto_batch) {
    montecarlo::Settings before = fixed;
    before.episodes = automatic.episodes_done - montecarlo::auto_batch;
    EXPECT_EQ(montecarlo::run(task, before).verdict_at(montecarlo::z99, montecarlo::Guarantee::run),
              montecarlo::Verdict::undecided);
  }
}

TEST(MonteCarlo, ReadsAndWritesTheGuarantee) {
  const auto s = project::read_montecarlo_settings(nlohmann::json{{"guarantee", "run"}}, "p.json", nullptr);
  EXPECT_EQ(s.guarantee, montecarlo::Guarantee::run);
  EXPECT_EQ(project::montecarlo_settings_json(s)["guarantee"], "run");
  EXPECT_FALSE(project::montecarlo_settings_json(montecarlo::Settings{}).contains("guarantee"))
      << "steps, the default, is implied";
  try {
    project::read_montecarlo_settings(nlohmann::json{{"guarantee", "episodes"}}, "p.json", nullptr);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("p.json: /montecarlo/guarantee: expected \"steps\" (p_MC) or \"run\""),
              std::string::npos)
        << e.what();
  }
}

// docs/model.md, Hardware sensors: the camera-marker is defined straight overhead, so markers right on
// the path are seen both a priori and in the real loop; a bearing sensor counts none of them a priori
// (inside the ellipse) and never measures one from exactly overhead.
TEST(MonteCarlo, ACameraSeesMarkersStraightOverhead) {
  project::Project p;
  p.robot = *model::hardware_profile("ceiling-camera-apriltag");
  p.sensor = model::SensorType::camera_marker;
  p.ceiling_height = 4.0;
  model::TrajectorySpec spec;
  spec.name = "aisle";
  spec.waypoints = {{{1.0, 5.0}, 0.0}, {{13.0, 5.0}, 0.0}};
  p.trajectories = {spec};
  for (int i = 0; i < 9; ++i) p.landmarks.push_back({"L" + std::to_string(i + 1), 1.5 + 1.5 * i, 5.0});
  // The step nearest each marker: the marker lies inside that step's deviation ellipse.
  auto nearest_step = [](const estimation::TrajectoryAnalysis& ta, const Eigen::Vector2d& l) {
    int best = 0;
    for (int t = 0; t <= ta.lin.T(); ++t)
      if ((ta.lin.x[t].head<2>() - l).norm() < (ta.lin.x[best].head<2>() - l).norm()) best = t;
    return best;
  };
  auto seen_overhead = [&](const estimation::ProjectAnalysis& a) {
    int n = 0;
    for (size_t i = 0; i < p.landmarks.size(); ++i) {
      const auto& ta = a.trajectories[0];
      const auto& v = ta.apriori.visible[nearest_step(ta, p.landmarks[i].position())];
      n += std::count(v.begin(), v.end(), static_cast<int>(i)) > 0;
    }
    return n;
  };
  const auto a = estimation::analyze(p);
  ASSERT_EQ(a.trajectories.size(), 1u);
  EXPECT_EQ(seen_overhead(a), 9) << "the camera sees every marker from right below it";
  EXPECT_TRUE(a.guarantee_holds());
  montecarlo::Settings s;
  s.episodes = 300;
  const auto r = montecarlo::validate(p, s);
  EXPECT_EQ(r.diverged, 0);
  EXPECT_GE(r.p_mc, 0.99);
  EXPECT_TRUE(std::isfinite(r.interval.lo));
  // The same markers for a bearing sensor: none counts at a step whose ellipse holds it, so most are
  // lost from right below (the first, passed while the ellipse is still a few cm, may lie outside it).
  p.robot = model::reference_profile();
  p.sensor = model::SensorType::bearing;
  const auto b = estimation::analyze(p);
  EXPECT_LE(seen_overhead(b), 1);
  const auto& tb = b.trajectories[0];
  const double c = tb.lin.c;
  for (int t = 0; t <= tb.lin.T(); ++t)
    for (int i : tb.apriori.visible[t]) {
      const Eigen::Vector2d d = p.landmarks[i].position() - tb.lin.x[t].head<2>();
      const Eigen::Matrix2d S = tb.apriori.S[t].topLeftCorner<2, 2>();
      ASSERT_GT(d.dot(S.ldlt().solve(d)), c * c) << "landmark " << i << " counted inside the ellipse at t " << t;
    }
  const auto rb = montecarlo::validate(p, s);
  EXPECT_TRUE(std::isfinite(rb.p_mc));
}
