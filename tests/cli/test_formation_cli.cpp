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

// Issue 34: --optimize is bounded. A team whose search would run for many minutes is refused before it
// starts, saying what to set; with a time limit it stops there with the best formation found.
TEST(FormationCli, OptimizeIsBoundedByWorkOrTime) {
  std::ifstream in(test_cli::example("formation-n10.json"));
  json j = json::parse(in);
  const json base = j["formation"]["robots"];
  json robots = json::array();
  for (int k = 0; k < 40; ++k) {
    json r = base[k % 10];
    r["id"] = "r" + std::to_string(k + 1);
    r["x"] = 2.0 * (k % 8);
    r["y"] = 2.0 * (k / 8);
    if (k > 0) r["sigma_alpha"] = nullptr;
    robots.push_back(r);
  }
  j["formation"]["robots"] = robots;
  const auto path = test_cli::scratch("f40.json");
  std::ofstream(path) << j.dump(1);
  std::string err;
  EXPECT_EQ(run("formation " + path.string() + " --optimize", &err), 1);
  EXPECT_NE(err.find("/formation/optimizer: optimizing 40 robots from 336 starts is about"), std::string::npos) << err;
  EXPECT_NE(err.find("set formation.optimizer.time_limit_s"), std::string::npos) << err;
  // Cut short: fewer starts than the 336 asked for (each start takes far longer than a second here).
  auto starts_done = [](const std::string& out) {
    const auto at = out.find("optimized (seed 1, ");
    return at == std::string::npos ? -1 : std::stoi(out.substr(at + 19));
  };
  auto r = test_cli::run_waymark("formation " + path.string() + " --optimize --time-limit 1");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_GE(starts_done(r.out), 1) << r.out;
  EXPECT_LT(starts_done(r.out), 336) << r.out;
  // The project's own limit is honoured as the option is.
  j["formation"]["optimizer"]["time_limit_s"] = 1.0;
  std::ofstream(path) << j.dump(1);
  r = test_cli::run_waymark("formation " + path.string() + " --optimize");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_LT(starts_done(r.out), 336) << r.out;
}
