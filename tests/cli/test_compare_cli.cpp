// `waymark compare`: 000 Table I for the given projects, with p_MC's interval over episodes, p_run and
// both verdicts per valid plan, and counts only under --no-mc.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"

using nlohmann::json;
using test_cli::example;
using test_cli::scratch;

TEST(CompareCli, EveryValidPlanCarriesPMcPRunAndTheirVerdicts) {
  const auto out = scratch("compare.json");
  const auto r = test_cli::run_waymark("compare " + example("t5-pick-place-range.json") + " --episodes 300 --json " +
                                       out.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(test_cli::slurp(out));
  EXPECT_EQ(j["episodes"], 300);
  EXPECT_EQ(j["until_decided"], false);
  ASSERT_EQ(j["methods"].size(), 4u);
  EXPECT_EQ(j["methods"][0]["method"], "greedy");
  EXPECT_EQ(j["methods"][0]["cells"][0]["landmarks"], 6) << "T5 range, as in docs/table-one.md";
  int valid = 0;
  for (const auto& m : j["methods"])
    for (const auto& c : m["cells"]) {
      if (!c["valid"].get<bool>()) {
        EXPECT_TRUE(c["p_mc"].is_null());
        continue;
      }
      ++valid;
      const double p_mc = c["p_mc"], p_run = c["p_run"];
      EXPECT_LE(p_run, p_mc);
      EXPECT_LE(c["p_run_interval"][0].get<double>(), p_run);
      EXPECT_GE(c["p_run_interval"][1].get<double>(), p_run);
      EXPECT_LE(c["p_mc_interval"][0].get<double>(), p_mc);
      const std::string v = c["verdict"], rv = c["run_verdict"];
      EXPECT_EQ(v, c["p_mc_interval"][0].get<double>() >= 0.99  ? "meets"
                   : c["p_mc_interval"][1].get<double>() < 0.99 ? "fails"
                                                                : "undecided");
      EXPECT_EQ(rv, c["p_run_interval"][0].get<double>() >= 0.99  ? "meets"
                    : c["p_run_interval"][1].get<double>() < 0.99 ? "fails"
                                                                  : "undecided");
      EXPECT_EQ(c["episodes"], 300);
    }
  EXPECT_GE(valid, 3);
  EXPECT_NE(r.out.find("p_run: runs never outside d_max"), std::string::npos) << r.out;
}

TEST(CompareCli, CountsOnly) {
  const auto out = scratch("counts.json");
  const auto r = test_cli::run_waymark("compare " + example("t3-curve-range.json") + " --no-mc --json " + out.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(test_cli::slurp(out));
  EXPECT_EQ(j["episodes"], 0);
  EXPECT_EQ(j["methods"][0]["cells"][0]["landmarks"], 8);
  EXPECT_TRUE(j["methods"][0]["cells"][0]["p_mc"].is_null());
  EXPECT_EQ(r.out.find("p_MC"), std::string::npos) << r.out;
}
