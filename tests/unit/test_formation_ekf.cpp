// 003 Fig. 2's EKF check and the bad-input messages (the command line is tested in tests/cli).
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
#include "support/examples.hpp"

using namespace waymark;
using namespace waymark::formation;
using nlohmann::json;

namespace {

json fig1_section(int n) {
  return formation_section_json(
      *project::load_project(test_support::examples_dir + "formation-n" + std::to_string(n) + ".json")
           .project.formation);
}

std::string ekf_error_of(const json& section) {
  try {
    steady_state(parse_formation_section(section, "t.json").team);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string ekf_error_of(const Team& t) {
  try {
    steady_state(t);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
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
  EXPECT_EQ(ekf_error_of(s), "t.json: /formation/d_min: expected a positive number, got 0.0");
  s = fig1_section(4);
  s["d_min"] = -1;
  EXPECT_NE(ekf_error_of(s).find("/formation/d_min: expected a positive number"), std::string::npos);
  s = fig1_section(4);
  s["robots"][1]["sigma_V"] = -0.1;
  EXPECT_EQ(ekf_error_of(s), "t.json: /formation/robots/1/sigma_V: expected a value in [1e-09, 100] m/s, got -0.1");
  s = fig1_section(4);
  s["robots"][2]["sigma_alpha"] = -0.2;
  EXPECT_EQ(ekf_error_of(s), "t.json: /formation/robots/2/sigma_alpha: expected a value in [1e-09, 1000] m, got -0.2");
  s = fig1_section(4);
  s["robots"] = json::array({s["robots"][0]});
  EXPECT_EQ(ekf_error_of(s), "t.json: /formation/robots: a formation needs at least 2 robots, got 1");
  s = fig1_section(4);
  s["rpmg"] = {{"preset", "free"}, {"edges", json::array()}};
  EXPECT_EQ(ekf_error_of(s), "t.json: /formation/rpmg/edges: the RPMG has no edges: no robot measures another");
  s = fig1_section(4);
  s["rpmg"] = {{"preset", "star"}};
  EXPECT_NE(ekf_error_of(s).find("/formation/rpmg/preset: unknown RPMG preset \"star\""), std::string::npos);
  s = fig1_section(4);
  s["rpmg"] = {{"preset", "free"}, {"edges", json::array({json::array({"r1", "r9"})})}};
  EXPECT_EQ(ekf_error_of(s), "t.json: /formation/rpmg/edges/0/1: no robot has the id \"r9\"");
  s = fig1_section(4);
  for (int i = 0; i < 500; ++i) s["robots"].push_back(s["robots"][1]);
  EXPECT_NE(ekf_error_of(s).find("/formation/robots: 504 robots are more than this build handles (500)"),
            std::string::npos);
}

TEST(FormationErrors, UnlocalizableTeamsAreNamed) {
  Team t = parse_formation_section(fig1_section(4), "n4").team;
  t.rpmg.preset = GraphPreset::free;
  t.rpmg.edges = {{0, 1}, {1, 2}, {2, 1}};
  EXPECT_EQ(ekf_error_of(t), "robot r4 cannot be localized: no path to an absolute sensor");
  t.rpmg.edges = {{2, 3}, {0, 1}};
  EXPECT_EQ(ekf_error_of(t), "robots r3 and r4 cannot be localized: no path to an absolute sensor");
  t.rpmg.preset = GraphPreset::complete;
  t.robots[0].sigma_alpha.reset();
  EXPECT_EQ(ekf_error_of(t),
            "/formation/robots: no robot has an absolute position sensor (sigma_alpha): the team cannot be localized");
  t = parse_formation_section(fig1_section(4), "n4").team;
  t.robots[3].position = t.robots[2].position;
  EXPECT_EQ(ekf_error_of(t), "robots r3 and r4 coincide: the bearing between them is undefined");
  t = parse_formation_section(fig1_section(4), "n4").team;
  t.robots[1].sigma_theta = -0.01;
  EXPECT_EQ(ekf_error_of(t), "robot r2: sigma_theta must be a positive number, got -0.01");
  t.robots.resize(1);
  EXPECT_EQ(ekf_error_of(t), "a formation needs at least 2 robots, got 1");
}
