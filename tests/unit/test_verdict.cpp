// The verdict the editor's panel and the plans show (core/jobs/verdict.hpp): comparisons printed so that
// they are visibly true, the failing place, and one line of why when a priori and Monte Carlo disagree.
#include <gtest/gtest.h>

#include "core/base/compare_text.hpp"
#include "core/estimation/analysis.hpp"
#include "core/jobs/verdict.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;

namespace {

project::Project example() {
  return project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t2-square-range.json").project;
}

montecarlo::TrajectoryResult route(double lo, double hi, montecarlo::Verdict v) {
  montecarlo::TrajectoryResult t;
  t.p_mc = 0.5 * (lo + hi);
  t.interval = {lo, hi};
  t.p_run = 0.9;
  t.p_run_interval = {0.88, 0.92};
  t.verdict = v;
  t.worst.t_begin = 10, t.worst.t_end = 40, t.worst.peak_t = 25, t.worst.peak_miss = 0.043;
  t.worst.from = {1.0, 2.0};
  return t;
}

}  // namespace

TEST(Verdict, ComparisonsShowEnoughDigits) {
  EXPECT_EQ(base::compare_text(0.50031, ">", 0.5, "m"), "0.5003 > 0.5000 m");
  EXPECT_EQ(base::compare_text(0.7, ">", 0.5), "0.70 > 0.50");
  EXPECT_EQ(base::compare_text(0.9987, "<=", 1.0), "0.999 <= 1.000");
}

TEST(Verdict, AFailingRouteSaysWhereWithTheNumbersThatShowIt) {
  auto p = example();
  p.landmarks.resize(2);
  const auto a = estimation::analyze(p);
  ASSERT_FALSE(a.guarantee_holds());
  const auto rows = jobs::verdict_rows(p, &a, nullptr);
  ASSERT_EQ(rows.size(), p.trajectories.size() + 1);
  EXPECT_EQ(rows[0].scope, "overall");
  EXPECT_EQ(rows[0].apriori_tone, jobs::Tone::bad);
  EXPECT_EQ(rows[0].apriori, "FAILS: holds on 0 of 1 routes");
  const auto& r = rows[1];
  const auto& ta = a.trajectories[0];
  EXPECT_EQ(r.fails_t, ta.first_failure());
  ASSERT_TRUE(r.fails_at);
  EXPECT_EQ(*r.fails_at, Eigen::Vector2d(ta.trajectory.x[r.fails_t].head<2>()));
  EXPECT_NE(r.apriori.find("FAILS at t " + std::to_string(r.fails_t)), std::string::npos) << r.apriori;
  EXPECT_NE(r.apriori.find(base::compare_text(ta.apriori.a[r.fails_t], ">", ta.lin.d_max[r.fails_t], "m")),
            std::string::npos)
      << r.apriori;
  EXPECT_EQ(r.montecarlo_tone, jobs::Tone::unknown);
}

TEST(Verdict, ThePerRouteMonteCarloVerdictIsExplainedBesideAnOverallIntervalThatReaches) {
  auto p = example();
  const auto a = estimation::analyze(p);
  ASSERT_TRUE(a.guarantee_holds());
  montecarlo::Result mc;
  mc.p_min = 0.99;
  mc.trajectories = {route(0.970, 0.985, montecarlo::Verdict::fails)};
  mc.p_mc = 0.991, mc.interval = {0.987, 0.995};
  mc.verdict = montecarlo::Verdict::fails;
  mc.episodes_done = mc.episodes_total = 1000;
  const auto rows = jobs::verdict_rows(p, &a, &mc);
  EXPECT_EQ(rows[0].montecarlo_tone, jobs::Tone::bad);
  EXPECT_NE(rows[0].why.find("the verdict is per route"), std::string::npos) << rows[0].why;
  EXPECT_NE(rows[0].why.find("[0.9700, 0.9850] < 0.99"), std::string::npos) << rows[0].why;
  // The route: a priori holds, the real loop fails: optimistic, and where to look.
  EXPECT_NE(rows[1].why.find("optimistic"), std::string::npos) << rows[1].why;
  EXPECT_NE(rows[1].why.find("t 10-40"), std::string::npos) << rows[1].why;
  ASSERT_TRUE(rows[1].look_at);
  EXPECT_EQ(*rows[1].look_at, Eigen::Vector2d(1.0, 2.0));
}

TEST(Verdict, APessimisticLinearizationIsNamed) {
  auto p = example();
  p.landmarks.resize(2);
  const auto a = estimation::analyze(p);
  montecarlo::Result mc;
  mc.p_min = 0.99;
  mc.trajectories = {route(0.995, 0.999, montecarlo::Verdict::meets)};
  mc.interval = {0.995, 0.999};
  mc.verdict = montecarlo::Verdict::meets;
  const auto rows = jobs::verdict_rows(p, &a, &mc);
  EXPECT_NE(rows[1].why.find("pessimistic"), std::string::npos) << rows[1].why;
  EXPECT_NE(rows[0].why.find("pessimistic"), std::string::npos) << rows[0].why;
  EXPECT_EQ(rows[1].montecarlo_tone, jobs::Tone::good);
}

// Issue 33 point 5: an undecided route says which interval, against which p_min, about how many more
// episodes, and why the run stopped when another route's failure decided the plan.
TEST(Verdict, AnUndecidedRouteIsExplained) {
  auto p = example();
  const auto a = estimation::analyze(p);
  montecarlo::Result mc;
  mc.p_min = 0.99;
  // p_MC 0.9895 [0.9880, 0.9910]: half-width 0.0015 at 250 episodes, 0.0005 from p_min: about
  // 250 (0.0015 / 0.0005)^2 = 2250 episodes in all, 2000 more.
  mc.trajectories = {route(0.9880, 0.9910, montecarlo::Verdict::undecided)};
  mc.trajectories[0].p_mc = 0.9895;
  mc.verdict = montecarlo::Verdict::fails;
  mc.stopped_early = true;
  mc.episodes_done = 250;
  mc.episodes_total = 1000;
  const auto rows = jobs::verdict_rows(p, &a, &mc);
  const std::string& why = rows[1].why;
  EXPECT_NE(why.find("undecided: the 95% interval [0.9880, 0.9910] of p_MC still contains p_min 0.99"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("about 2000 more episodes would likely decide it"), std::string::npos) << why;
  EXPECT_NE(why.find("the run stopped at 250 episodes: another route already fails"), std::string::npos) << why;
  // Issue 47: p_MC 1.0000 [0.9849, 1.0000] at 250 episodes said "about 0 more episodes". At p = 1 the lower end
  // n / (n + 1.96^2) passes 0.99 after 380 episodes: 130 more; past them, nothing is said.
  mc.trajectories = {route(0.9849, 1.0, montecarlo::Verdict::undecided)};
  mc.trajectories[0].p_mc = 1.0;
  mc.stopped_early = false;
  const std::string at_one = jobs::verdict_rows(p, &a, &mc)[1].why;
  EXPECT_NE(at_one.find("about 130 more episodes would likely decide it"), std::string::npos) << at_one;
  mc.episodes_done = 400;
  const std::string past = jobs::verdict_rows(p, &a, &mc)[1].why;
  EXPECT_EQ(past.find("more episodes"), std::string::npos) << past;
}
