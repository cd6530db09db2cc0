// `waymark validate` end to end: waymark_validation 2, the verdict as the exit code, an automatic run that
// stops once decided, and a project with nothing to validate refused by name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"

using nlohmann::json;
using test_cli::example;
using test_cli::scratch;

TEST(ValidateCli, JsonVersion2CarriesTheVerdictAndTheExitCodeFollowsIt) {
  const auto out = scratch("v.json");
  const auto r = test_cli::run_waymark("validate " + example("t1-figure-eight-range-bearing.json") + " --json " +
                                       out.string() + " --seed 2");
  const json j = json::parse(test_cli::slurp(out));
  EXPECT_EQ(j["waymark_validation"], 2);
  for (const char* key : {"p_mc", "interval", "p_run", "p_run_interval", "verdict", "meets_p_min", "stopped_early"})
    EXPECT_TRUE(j.contains(key)) << key;
  const std::string v = j["verdict"];
  EXPECT_EQ(r.rc, v == "meets" ? 0 : v == "fails" ? 3 : 5) << r.err;
  EXPECT_EQ(j["meets_p_min"], v == "meets");
  EXPECT_LE(j["interval"][0].get<double>(), j["p_mc"].get<double>());
  EXPECT_LE(j["p_run"].get<double>(), j["p_mc"].get<double>()) << "a clean run is rarer than a clean step";
  for (const auto& t : j["trajectories"])
    for (const char* key : {"p_run", "p_run_interval", "verdict"}) EXPECT_TRUE(t.contains(key)) << key;
  // The default is automatic: p_MC is far from p_min here, so it stops well before the cap.
  EXPECT_TRUE(j["stopped_early"].get<bool>());
  EXPECT_LT(j["episodes"].get<long long>(), 100000);
  EXPECT_NE(r.out.find("p_run"), std::string::npos) << r.out;
}

TEST(ValidateCli, AFixedCountAndBadCountsAndNothingToValidate) {
  const auto fixed =
      test_cli::run_waymark("validate " + example("t5-pick-place-range-bearing.json") + " --episodes 50");
  EXPECT_NE(fixed.out.find("50 episodes"), std::string::npos) << fixed.out;
  EXPECT_TRUE(fixed.rc == 0 || fixed.rc == 3 || fixed.rc == 5) << fixed.rc;
  const auto bad =
      test_cli::run_waymark("validate " + example("t5-pick-place-range-bearing.json") + " --episodes 0x1A");
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.err.find("--episodes: expected 'auto' or a whole number"), std::string::npos) << bad.err;
  const auto empty = scratch("empty.json");
  std::ofstream(empty) << R"({"format": "waymark-project", "version": 1, "name": "empty"})";
  const auto none = test_cli::run_waymark("validate " + empty.string());
  EXPECT_EQ(none.rc, 1);
  EXPECT_NE(none.err.find(empty.string() + ": /trajectories: there is no trajectory or area to validate"),
            std::string::npos)
      << none.err;
}

// --guarantee run: p_run's verdict decides the exit code; the JSON says which guarantee decided and keeps
// p_MC's verdict under "verdict". place --guarantee needs --validate.
TEST(ValidateCli, TheRunGuaranteeDecidesTheExitCode) {
  const auto out = scratch("run.json");
  // The warehouse's perimeter runs 183 m: p_run near 0.92, far below 0.99, while its p_MC meets p_min.
  const auto r = test_cli::run_waymark("validate " + example("warehouse-60x40.json") +
                                       " --guarantee run --episodes 500 --json " + out.string());
  const json j = json::parse(test_cli::slurp(out));
  EXPECT_EQ(j["guarantee"], "run");
  EXPECT_EQ(j["run_verdict"], "fails") << "p_run of the warehouse is far below 0.99";
  EXPECT_EQ(r.rc, 3) << r.err;
  EXPECT_NE(r.out.find("verdict (guarantee run: p_run against p_min): FAILS p_min"), std::string::npos) << r.out;
  for (const auto& t : j["trajectories"]) EXPECT_TRUE(t.contains("run_verdict"));
  const auto bad = test_cli::run_waymark("validate " + example("t1-figure-eight-bearing.json") + " --guarantee always");
  EXPECT_EQ(bad.rc, 2) << bad.err;
  const auto place = test_cli::run_waymark("place " + example("t1-figure-eight-bearing.json") + " --guarantee run");
  EXPECT_EQ(place.rc, 2) << place.err;
  EXPECT_NE(place.err.find("--validate"), std::string::npos) << place.err;
}

// Issue 19: a negative seed is refused (it used to wrap to 2^64 - 1), with a message that names the range
// in words, not in 309 digits.
TEST(ValidateCli, ASeedIsAWholeNumber) {
  const auto r = test_cli::run_waymark("validate " + example("t5-pick-place-range.json") + " --seed -1");
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("--seed: expected a whole number from 0 to 18446744073709551615, got '-1'"), std::string::npos)
      << r.err;
  const auto threads = test_cli::run_waymark("validate " + example("t5-pick-place-range.json") + " --threads -3");
  EXPECT_EQ(threads.rc, 2);
  EXPECT_EQ(threads.err.find("179769313486"), std::string::npos) << threads.err;
}

// An area's truth: its random missions in the real loop, per area in the JSON, the overall verdict including
// them, and the missions written out as a project that validate replays with the same p_MC.
TEST(ValidateCli, AreasAreDrivenByRandomMissionsAndTheMissionsReplay) {
  const auto out = scratch("amr.json"), missions = scratch("missions.json"), again = scratch("again.json");
  const auto r = test_cli::run_waymark("validate " + example("warehouse-60x40-amr.json") + " --missions 6 --json " +
                                       out.string() + " --missions-out " + missions.string() + " --episodes 60");
  const json j = json::parse(test_cli::slurp(out));
  ASSERT_EQ(j["areas"].size(), 1u) << r.err;
  const auto& a = j["areas"][0];
  EXPECT_EQ(a["name"], "hall floor");
  EXPECT_EQ(a["missions"], 6);
  for (const char* key : {"p_mc", "interval", "p_run", "p_run_interval", "verdict", "run_verdict", "worst"})
    EXPECT_TRUE(a.contains(key)) << key;
  EXPECT_EQ(a["worst"].size(), 3u);
  const std::string v = j["overall_verdict"];
  EXPECT_EQ(r.rc, v == "meets" ? 0 : v == "fails" ? 3 : 5) << r.err;
  EXPECT_NE(r.out.find("area \"hall floor\": 6 random missions"), std::string::npos) << r.out;
  const auto replay =
      test_cli::run_waymark("validate " + missions.string() + " --episodes 60 --json " + again.string());
  const json k = json::parse(test_cli::slurp(again));
  ASSERT_EQ(k["trajectories"].size(), 6u) << replay.err;
  EXPECT_EQ(k["trajectories"][0]["name"], "hall floor / mission 1");
  EXPECT_DOUBLE_EQ(k["p_mc"].get<double>(), a["p_mc"].get<double>()) << "the replay drives the same missions";
}

// Missions drawn by a generator other than Waymark's (tests/readers/outside_missions.py: Python's random, an
// any-angle visibility graph over the racks' corners, its own drivable part) meet on both AMR examples.
TEST(ValidateCli, OutsideMissionsMeetOnTheAmrExamples) {
  for (const char* name : {"warehouse-60x40-amr.json", "warehouse-60x40-nav350-amr.json"}) {
    const auto missions = scratch(std::string("outside-") + name);
    const auto [rc, out] =
        test_cli::shell(test_cli::python + " " + std::string(WAYMARK_SOURCE_DIR) +
                        "/tests/readers/outside_missions.py " + example(name) + " " + missions.string() + " 8 11");
    ASSERT_EQ(rc, 0) << out;
    EXPECT_EQ(out, "8\n") << "eight missions drawn";
    const auto r = test_cli::run_waymark("validate " + missions.string());
    EXPECT_EQ(r.rc, 0) << name << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find("verdict (guarantee steps: p_MC against p_min): meets p_min"), std::string::npos) << r.out;
  }
}

// Issue 43 point 4: place --validate judges an area by its missions (before, an area alone validated nothing
// and tightened its target round after round); the camera hall meets in its first round.
TEST(ValidateCli, PlaceValidateDrivesTheAreasMissions) {
  const auto out = scratch("placed.json");
  const auto r =
      test_cli::run_waymark("place " + example("warehouse-60x40-amr.json") + " --validate -o " + out.string());
  EXPECT_EQ(r.rc, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("round 0: 116 landmarks"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("worst \"hall floor / mission"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out));
}
