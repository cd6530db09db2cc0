// `waymark formation` end to end: the --json file's shape, and --optimize writing the project.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "cli/cli_run.hpp"
#include "core/formation/formation_json.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;
using namespace waymark::formation;
using nlohmann::json;

namespace {

int run(const std::string& args, std::string* err = nullptr) {
  const auto r = test_cli::run_waymark(args);
  if (err) *err = r.err;
  return r.rc;
}

}  // namespace

TEST(FormationCli, JsonHasTheIssueShape) {
  const std::string out = ::testing::TempDir() + "formation-n4.out.json";
  ASSERT_EQ(run("formation " + test_cli::example("") + "formation-n4.json --json " + out), 0);
  std::ifstream in(out);
  const json j = json::parse(in);
  std::set<std::string> keys;
  for (const auto& item : j.items()) keys.insert(item.key());
  EXPECT_EQ(keys, (std::set<std::string>{"waymark_formation", "V_o", "phi_o", "dt", "d_min", "trace", "robots", "edges",
                                         "P_inf"}));
  EXPECT_EQ(j["waymark_formation"], 1);
  EXPECT_EQ(j["d_min"], 0.8);
  ASSERT_EQ(j["robots"].size(), 4u);
  for (const auto& r : j["robots"]) {
    std::set<std::string> rk;
    for (const auto& item : r.items()) rk.insert(item.key());
    EXPECT_EQ(
        rk, (std::set<std::string>{"id", "x", "y", "sigma_V", "sigma_phi", "sigma_rho", "sigma_theta", "sigma_alpha"}));
  }
  EXPECT_TRUE(j["robots"][0]["sigma_alpha"].is_number());
  EXPECT_TRUE(j["robots"][1]["sigma_alpha"].is_null());
  ASSERT_EQ(j["edges"].size(), 12u);
  for (const auto& e : j["edges"]) EXPECT_TRUE(e.size() == 2 && e[0].is_number_integer() && e[0] != e[1]);
  ASSERT_EQ(j["P_inf"].size(), 8u);
  double trace = 0.0;
  for (int k = 0; k < 8; ++k) {
    ASSERT_EQ(j["P_inf"][k].size(), 8u);
    trace += j["P_inf"][k][k].get<double>();
  }
  EXPECT_NEAR(j["trace"].get<double>(), trace, 1e-15);
}

TEST(FormationCli, OptimizeWritesTheProjectAndBadInputFails) {
  const std::string out = ::testing::TempDir() + "formation-n3.optimized.json";
  ASSERT_EQ(run("formation " + test_cli::example("") + "formation-n3.json --optimize --seed 3 -o " + out), 0);
  const auto loaded = project::load_project(out);
  const Team t = loaded.project.formation->team;
  EXPECT_NEAR((t.robots[0].position - t.robots[1].position).norm(), 0.8, 1e-6);
  EXPECT_NEAR((t.robots[1].position - t.robots[2].position).norm(), 0.8, 1e-6);

  json p = project::to_json(loaded.project);
  p["formation"]["robots"][0]["sigma_alpha"] = nullptr;
  const std::string bad = ::testing::TempDir() + "formation-bad.json";
  std::ofstream(bad) << p.dump();
  std::string err;
  EXPECT_NE(run("formation " + bad, &err), 0);
  EXPECT_NE(err.find("no robot has an absolute position sensor"), std::string::npos) << err;
}
