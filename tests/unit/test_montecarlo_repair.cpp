// The repair loop (issue 4; 000 V-B): a bearing-only plan that falls short of p_min in the true non-linear
// loop is tightened until its p_MC reaches p_min.
#include <gtest/gtest.h>

#include "core/jobs/repair.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;

TEST(MonteCarloRepair, RaisesBearingOnlyPlanToPMin) {
  auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t2-square-bearing.json").project;
  // 000's p-visibility lets the plan lean on landmarks inside the deviation ellipse, where the bearing
  // linearization fails: such a plan falls short in the real loop (000 Table I), and repair must raise it.
  p.robot.paper_visibility = true;
  jobs::RepairOptions o;
  o.validation.episodes = 200;
  o.validation.seed = 4;
  o.max_rounds = 6;
  std::vector<jobs::RepairRound> seen;
  o.on_round = [&](const jobs::RepairRound& r) { seen.push_back(r); };
  const auto r = jobs::validate_and_repair(p, o);
  ASSERT_GE(r.rounds.size(), 2u) << "the plain plan should fall short (000 Table I: bearing-only below p_min)";
  EXPECT_LT(r.rounds.front().p_mc, p.p_min);
  // docs/model.md's rule (the default) needs no repair on T1: its plan meets p_min as placed. (T2's own is
  // undecided, p_MC 0.9882 [0.9849, 0.9915] at 1000 episodes: see docs/table-one.md.)
  auto t1 = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t1-figure-eight-bearing.json").project;
  auto plain_options = o;
  plain_options.on_round = {};
  plain_options.validation.until_decided = true;
  plain_options.validation.episodes = 20000;
  const auto plain = jobs::validate_and_repair(t1, plain_options);
  EXPECT_TRUE(plain.reached) << plain.stop_reason;
  EXPECT_EQ(plain.rounds.size(), 1u);
  EXPECT_TRUE(r.reached) << r.stop_reason;
  EXPECT_GE(r.validation.p_mc, p.p_min);
  EXPECT_EQ(seen.size(), r.rounds.size());
  for (size_t i = 1; i < r.rounds.size(); ++i) {
    EXPECT_LT(r.rounds[i].target_scale, r.rounds[i - 1].target_scale);
    EXPECT_GE(r.rounds[i].landmarks, r.rounds[i - 1].landmarks);  // keep_placed: only adds
  }
  EXPECT_EQ(static_cast<int>(r.landmarks.size()), r.rounds.back().landmarks);
  for (const auto& l : r.landmarks) EXPECT_FALSE(l.fixed);  // the project's flags, not the loop's
  RecordProperty("rounds", std::to_string(r.rounds.size()));
}

// --guarantee run: the loop goes on until p_run (whole runs never outside d_max) meets p_min, which costs
// at least as many landmarks as the step guarantee.
TEST(MonteCarloRepair, TheRunGuaranteeRepairsUntilPRunMeetsPMin) {
  auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t1-figure-eight-range.json").project;
  jobs::RepairOptions o;
  o.validation.until_decided = true;
  o.validation.episodes = 20000;
  o.validation.seed = 1;
  o.max_rounds = 8;
  const auto steps = jobs::validate_and_repair(p, o);
  o.validation.guarantee = montecarlo::Guarantee::run;
  const auto runs = jobs::validate_and_repair(p, o);
  ASSERT_TRUE(steps.reached) << steps.stop_reason;
  ASSERT_TRUE(runs.reached) << runs.stop_reason;
  EXPECT_EQ(runs.validation.run_verdict, montecarlo::Verdict::meets);
  EXPECT_GE(runs.validation.p_run_interval.lo, p.p_min);
  EXPECT_EQ(runs.rounds.back().verdict, montecarlo::Verdict::meets);
  EXPECT_LT(steps.validation.p_run_interval.lo, p.p_min) << "the step guarantee alone leaves runs short here";
  EXPECT_GT(runs.landmarks.size(), steps.landmarks.size());
  RecordProperty("landmarks_steps", std::to_string(steps.landmarks.size()));
  RecordProperty("landmarks_run", std::to_string(runs.landmarks.size()));
}
