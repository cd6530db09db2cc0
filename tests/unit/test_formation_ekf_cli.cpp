// 003 Fig. 2's EKF check, the bad-input messages, and `waymark formation` on an example project.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/formation/ekf_check.hpp"
#include "core/formation/formation_json.hpp"
#include "core/formation/steady_state.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;
using namespace waymark::formation;
using nlohmann::json;

namespace {

const std::string examples = std::string(WAYMARK_SOURCE_DIR) + "/projects/";

json fig1_section(int n) {
  return project::load_project(examples + "formation-n" + std::to_string(n) + ".json").project.formation;
}

std::string error_of(const json& section) {
  try {
    steady_state(parse_formation_section(section, "t.json").team);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string error_of(const Team& t) {
  try {
    steady_state(t);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

int run(const std::string& args, std::string* err = nullptr) {
  const std::string err_file = ::testing::TempDir() + "formation_cli.err";
  const int rc = std::system((std::string(WAYMARK_BINARY) + " " + args + " 2>" + err_file + " >/dev/null").c_str());
  if (err) {
    std::ifstream in(err_file);
    *err = std::string(std::istreambuf_iterator<char>(in), {});
  }
  return rc;
}

}  // namespace

TEST(FormationEkf, TraceSettlesAtTheSteadyState) {
  const Team t = parse_formation_section(fig1_section(5), "n5").team;  // 003 Fig. 2 shows a team of 5
  const EkfCheck c = ekf_check(t, {});
  ASSERT_EQ(c.trace_P.size(), 600u);
  EXPECT_GT(c.trace_P.front(), 2.0 * c.trace_P_inf);  // starts from sigma_0 = 5 cm per coordinate
  EXPECT_LT(std::abs(c.relative_difference), 0.03) << c.settled_trace << " vs " << c.trace_P_inf;
  // A consistent filter: its actual squared error is of the size of the trace it reports.
  EXPECT_GT(c.settled_squared_error, 0.5 * c.trace_P_inf);
  EXPECT_LT(c.settled_squared_error, 2.0 * c.trace_P_inf);
}

TEST(FormationErrors, BadValuesNameFileAndPointer) {
  json s = fig1_section(4);
  s["d_min"] = 0.0;
  EXPECT_EQ(error_of(s), "t.json: /formation/d_min: expected a positive number, got 0.0");
  s = fig1_section(4);
  s["d_min"] = -1;
  EXPECT_NE(error_of(s).find("/formation/d_min: expected a positive number"), std::string::npos);
  s = fig1_section(4);
  s["robots"][1]["sigma_V"] = -0.1;
  EXPECT_EQ(error_of(s), "t.json: /formation/robots/1/sigma_V: expected a positive number, got -0.1");
  s = fig1_section(4);
  s["robots"][2]["sigma_alpha"] = -0.2;
  EXPECT_EQ(error_of(s), "t.json: /formation/robots/2/sigma_alpha: expected a positive number, got -0.2");
  s = fig1_section(4);
  s["robots"] = json::array({s["robots"][0]});
  EXPECT_EQ(error_of(s), "t.json: /formation/robots: a formation needs at least 2 robots, got 1");
  s = fig1_section(4);
  s["rpmg"] = {{"preset", "free"}, {"edges", json::array()}};
  EXPECT_EQ(error_of(s), "t.json: /formation/rpmg/edges: the RPMG has no edges: no robot measures another");
  s = fig1_section(4);
  s["rpmg"] = {{"preset", "star"}};
  EXPECT_NE(error_of(s).find("/formation/rpmg/preset: unknown RPMG preset \"star\""), std::string::npos);
  s = fig1_section(4);
  s["rpmg"] = {{"preset", "free"}, {"edges", json::array({json::array({"r1", "r9"})})}};
  EXPECT_EQ(error_of(s), "t.json: /formation/rpmg/edges/0/1: no robot has the id \"r9\"");
  s = fig1_section(4);
  for (int i = 0; i < 500; ++i) s["robots"].push_back(s["robots"][1]);
  EXPECT_NE(error_of(s).find("/formation/robots: 504 robots are more than this build handles (500)"), std::string::npos);
}

TEST(FormationErrors, UnlocalizableTeamsAreNamed) {
  Team t = parse_formation_section(fig1_section(4), "n4").team;
  t.rpmg.preset = GraphPreset::free;
  t.rpmg.edges = {{0, 1}, {1, 2}, {2, 1}};
  EXPECT_EQ(error_of(t), "robot r4 cannot be localized: no path to an absolute sensor");
  t.rpmg.edges = {{2, 3}, {0, 1}};
  EXPECT_EQ(error_of(t), "robots r3 and r4 cannot be localized: no path to an absolute sensor");
  t.rpmg.preset = GraphPreset::complete;
  t.robots[0].sigma_alpha.reset();
  EXPECT_EQ(error_of(t), "no robot has an absolute position sensor (sigma_alpha): the team cannot be localized");
  t = parse_formation_section(fig1_section(4), "n4").team;
  t.robots[3].position = t.robots[2].position;
  EXPECT_EQ(error_of(t), "robots r3 and r4 coincide: the bearing between them is undefined");
  t = parse_formation_section(fig1_section(4), "n4").team;
  t.robots[1].sigma_theta = -0.01;
  EXPECT_EQ(error_of(t), "robot r2: sigma_theta must be a positive number, got -0.01");
  t.robots.resize(1);
  EXPECT_EQ(error_of(t), "a formation needs at least 2 robots, got 1");
}

TEST(FormationCli, JsonHasTheIssueShape) {
  const std::string out = ::testing::TempDir() + "formation-n4.out.json";
  ASSERT_EQ(run("formation " + examples + "formation-n4.json --json " + out), 0);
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
    EXPECT_EQ(rk, (std::set<std::string>{"id", "x", "y", "sigma_V", "sigma_phi", "sigma_rho", "sigma_theta",
                                         "sigma_alpha"}));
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
  const std::string out = ::testing::TempDir() + "formation-n3.optimised.json";
  ASSERT_EQ(run("formation " + examples + "formation-n3.json --optimize --seed 3 -o " + out), 0);
  const auto loaded = project::load_project(out);
  const Team t = parse_formation_section(loaded.project.formation, out).team;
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
