// The placement's whole-job time left (jobs::PlaceClock) on a made-up timeline: the stages' own rates, the
// estimates for the stages to come, and the fraction of the whole job.
#include <gtest/gtest.h>

#include "core/jobs/place_clock.hpp"

using waymark::base::Progress;
using waymark::jobs::PlaceClock;
using Stage = PlaceClock::Stage;

namespace {
Progress at(PlaceClock& c, int plan, Stage s, double f, double t) {
  Progress p;
  c.report(plan, s, f, t, p);
  return p;
}
}  // namespace

TEST(PlaceClock, OnePlanIsItsGreedyAndItsPruning) {
  PlaceClock c(false);
  EXPECT_LT(at(c, 0, Stage::greedy, 0.01, 0.1).left_s, 0.0) << "too early to tell";
  EXPECT_TRUE(at(c, 0, Stage::greedy, 0.01, 0.1).timed);
  // 40% of the greedy in 2 s: 3 s more of it, then the removals and the local search as shares of a 5 s greedy.
  Progress p = at(c, 0, Stage::greedy, 0.4, 2.0);
  const double after = (PlaceClock::removals_share + PlaceClock::local_search_share) * 5.0;
  EXPECT_NEAR(p.left_s, 3.0 + after, 1e-12);
  EXPECT_NEAR(p.fraction, 2.0 / (2.0 + p.left_s), 1e-12);
  // The greedy took 5 s; the removals run at their own rate (a quarter in 1 s: 3 s more).
  at(c, 0, Stage::removals, 0.0, 5.0);
  p = at(c, 0, Stage::removals, 0.25, 6.0);
  EXPECT_NEAR(p.left_s, 3.0 + PlaceClock::local_search_share * 5.0, 1e-12);
  // The local search timed by its first round, a third of its fraction and 1 - later_rounds_share of its time:
  // half of it in 2 s; past the first round, the later rounds at the rate they show.
  const double q = PlaceClock::later_rounds_share;
  at(c, 0, Stage::local_search, 0.0, 9.0);
  p = at(c, 0, Stage::local_search, 1.0 / 6.0, 11.0);
  EXPECT_NEAR(p.left_s, 2.0 / (0.5 * (1.0 - q)) - 2.0, 1e-12);
  p = at(c, 0, Stage::local_search, 0.4, 13.5);  // the first round and a tenth of the later ones in 4.5 s
  EXPECT_NEAR(p.left_s, 4.5 / ((1.0 - q) + 0.1 * q) - 4.5, 1e-12);
}

TEST(PlaceClock, TwoPlansCountThePilotAndTheSecondPlan) {
  PlaceClock c(true);
  c.second_plan_weight(1.0);  // as the pilot's looks would say where each finds a radius
  // Greedy 4 s and removals 0.5 s, measured; the pilot runs on that set, at 0.4 of the plan with its local search
  // at its prior; the first plan's local search is then not made, and the second plan counts as the first.
  at(c, 0, Stage::greedy, 0.5, 2.0);
  at(c, 0, Stage::removals, 0.0, 4.0);
  Progress p = at(c, 0, Stage::pilot, 0.0, 4.5);
  const double plan = 4.0 + 0.5 + PlaceClock::local_search_share * 4.0;
  EXPECT_NEAR(p.left_s, PlaceClock::pilot_share * plan + plan, 1e-12);
  // The pilot's own rate: a quarter in 1 s.
  p = at(c, 0, Stage::pilot, 0.25, 5.5);
  EXPECT_NEAR(p.left_s, 3.0 + plan, 1e-12);
  // The second greedy at its own rate, its removals scaled from the first's by the greedies' times, its local
  // search as its prior share.
  at(c, 1, Stage::greedy, 0.0, 9.5);
  p = at(c, 1, Stage::greedy, 0.5, 10.5);
  EXPECT_NEAR(p.left_s, 1.0 + 0.5 * 2.0 / 4.0 + PlaceClock::local_search_share * 2.0, 1e-12);
  EXPECT_NEAR(p.fraction, 10.5 / (10.5 + p.left_s), 1e-12);
}

// Before the pilot a second plan counts at half its time, and so does the first plan's local search; the pilot's
// looks set the weight.
TEST(PlaceClock, TheSecondPlanWeighsWhatThePilotSays) {
  PlaceClock c(true);
  at(c, 0, Stage::greedy, 0.5, 2.0);
  at(c, 0, Stage::removals, 0.0, 4.0);
  Progress p = at(c, 0, Stage::pilot, 0.0, 4.5);
  const double local = PlaceClock::local_search_share * 4.0, plan = 4.0 + 0.5 + local;
  EXPECT_NEAR(p.left_s, PlaceClock::pilot_share * plan + 0.5 * local + 0.5 * plan, 1e-12);
  c.second_plan_weight(0.0);
  p = at(c, 0, Stage::pilot, 0.5, 5.5);  // half the pilot in 1 s: 1 s more, then the first plan's local search
  EXPECT_NEAR(p.left_s, 1.0 + local, 1e-12);
  at(c, 0, Stage::local_search, 0.0, 6.5);
  p = at(c, 0, Stage::local_search, 0.2, 7.3);  // 0.8 s for 60% of its first round
  EXPECT_NEAR(p.left_s, 0.8 / (0.6 * (1.0 - PlaceClock::later_rounds_share)) - 0.8, 1e-12);
}

// Pruning's forecast of its local search (placement::Growth::local_search_s) replaces the prior share and the
// search's own rate; where a second plan follows, plan 0's forecast, scaled by the greedies, stands for the second
// plan's local search until that one forecasts its own.
TEST(PlaceClock, TheLocalSearchsForecastReplacesItsPriorAndItsRate) {
  PlaceClock one(false);
  at(one, 0, Stage::greedy, 0.5, 2.0);
  at(one, 0, Stage::removals, 0.0, 4.0);
  at(one, 0, Stage::local_search, 0.0, 5.0);
  one.local_search_forecast(0, 3.0);
  Progress p = at(one, 0, Stage::local_search, 1.0 / 6.0, 6.0);  // 1 s of a 3 s search
  EXPECT_NEAR(p.left_s, 2.0, 1e-12);
  p = at(one, 0, Stage::local_search, 0.9, 9.0);  // past its forecast: nothing more is known to be left
  EXPECT_NEAR(p.left_s, 0.0, 1e-12);

  PlaceClock two(true);
  two.second_plan_weight(1.0);
  at(two, 0, Stage::greedy, 0.5, 2.0);
  at(two, 0, Stage::removals, 0.0, 4.0);
  two.local_search_forecast(0, 0.8);  // the removal pass's, before the pilot
  at(two, 0, Stage::pilot, 0.0, 4.5);
  at(two, 1, Stage::greedy, 0.0, 6.0);
  p = at(two, 1, Stage::greedy, 0.5, 7.0);  // a 2 s greedy against the first's 4 s
  EXPECT_NEAR(p.left_s, 1.0 + 0.5 * 2.0 / 4.0 + 0.8 * 2.0 / 4.0, 1e-12);
}

// Once pruning has timed an analysis of the plan, the pilot is its (episode, step) pairs at pilot_pair_cost
// analysis steps each, not a share of the plan; its own rate takes over as before.
TEST(PlaceClock, ThePilotIsItsPairsAtTheAnalysissCostPerStep) {
  PlaceClock c(true);
  c.second_plan_weight(0.0);
  at(c, 0, Stage::greedy, 0.5, 2.0);
  at(c, 0, Stage::removals, 0.0, 4.0);
  c.pilot_forecast(3e6, 1e-6);  // 3 million pairs, 1 us per analysis step
  Progress p = at(c, 0, Stage::pilot, 0.0, 4.5);
  const double pilot = 3.0 * PlaceClock::pilot_pair_cost, local = PlaceClock::local_search_share * 4.0;
  EXPECT_NEAR(p.left_s, pilot + local, 1e-12);
  p = at(c, 0, Stage::pilot, 0.25, 5.5);  // a quarter in 1 s: 3 s more
  EXPECT_NEAR(p.left_s, 3.0 + local, 1e-12);
}
