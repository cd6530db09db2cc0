// Bounded resources: absurd inputs are refused with a message instead of exhausting memory or time.
#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/model/trajectory.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;
using nlohmann::json;

namespace {

std::string error_of(const json& j) {
  try {
    project::from_json(j, "big.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

json base() { return json{{"format", "waymark-project"}, {"version", 1}}; }

TEST(Limits, MillionsOfWaypointsAreRefused) {
  json w = json::array();
  for (int i = 0; i < 100'001; ++i) w.push_back({{"x", i * 0.1}, {"y", 0.0}});
  auto j = base();
  j["trajectories"] = json::array({{{"name", "huge"}, {"waypoints", w}}});
  EXPECT_EQ(error_of(j), "big.json: /trajectories/0/waypoints: more than 100000 waypoints");
}

TEST(Limits, HundredThousandLandmarksAreRefused) {
  json l = json::array();
  for (int i = 0; i < 100'000; ++i) l.push_back({{"id", "L" + std::to_string(i)}, {"x", 1.0}, {"y", 1.0}});
  auto j = base();
  j["landmarks"] = l;
  EXPECT_EQ(error_of(j), "big.json: /landmarks: more than 10000 landmarks");
}

TEST(Limits, TenMillionStepTrajectoryIsRefused) {
  model::TrajectorySpec s;
  s.name = "to the moon";
  s.waypoints = {{{0, 0}, 0.0}, {{1e6, 0}, 0.0}};  // 2e7 steps at 0.5 m/s and 10 Hz
  try {
    model::generate_trajectory(s, model::reference_profile());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("more than 2000000 steps"), std::string::npos) << e.what();
  }
}

TEST(Limits, HugeDwellIsBoundedToo) {
  model::TrajectorySpec s;
  s.name = "long nap";
  s.waypoints = {{{0, 0}, 1e9}, {{1, 0}, 0.0}};
  EXPECT_THROW(model::generate_trajectory(s, model::reference_profile()), Error);
}

}  // namespace

// Issue 19: nesting deep enough to overflow the stack of a recursive copy is refused before parsing, in a
// section a feature owns as much as under an unknown key.
TEST(Limits, DeepNestingIsRefusedBeforeParsing) {
  const std::string deep(100'000, '[');
  for (const char* key : {"placement", "floorplan", "montecarlo", "whatever"}) {
    const std::string text =
        std::string(R"({"format": "waymark-project", "version": 1, ")") + key + R"(": {"x": )" + deep + "}}";
    try {
      project::parse_project(text, "deep.json");
      FAIL() << key;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("deep.json: nested deeper than 256 levels at byte"), std::string::npos)
          << e.what();
    }
  }
  // Brackets inside strings are text, not nesting.
  const std::string in_string = R"({"format": "waymark-project", "version": 1, "name": ")" + deep + R"("})";
  EXPECT_EQ(project::parse_project(in_string, "s.json").project.name, deep);
}

// Issue 19: coordinates every sink can write (NAV350 millimetres in an int64, DXF text, PDF), and
// integers that do not wrap.
TEST(Limits, CoordinatesAndIntegersAreBounded) {
  auto j = json{{"format", "waymark-project"}, {"version", 1}};
  j["landmarks"] = json::array({{{"id", "L1"}, {"x", 1e250}, {"y", 0.0}}});
  EXPECT_NE(error_of(j).find("big.json: /landmarks/0/x: expected metres within +-1,000 km"), std::string::npos)
      << error_of(j);
  j = json{{"format", "waymark-project"}, {"version", 1}};
  j["bounds"] = {0, 0, 1e7, 10};
  EXPECT_NE(error_of(j).find("big.json: /bounds/2: expected metres within"), std::string::npos) << error_of(j);
  j = json{{"format", "waymark-project"}, {"version", 1}};
  j["trajectories"] = json::array({{{"waypoints", {{{"x", 0}, {"y", 0}}, {{"x", -2e6}, {"y", 0}}}}}});
  EXPECT_NE(error_of(j).find("/trajectories/0/waypoints/1/x: expected metres within"), std::string::npos)
      << error_of(j);
  for (long long v : {4294967297LL, -4294967297LL}) {
    j = json{{"format", "waymark-project"}, {"version", 1}};
    j["version"] = v;
    EXPECT_NE(error_of(j).find("big.json: /version: expected an integer in"), std::string::npos) << error_of(j);
  }
}

// Issue 19: profile values whose products overflow are refused at load, and a lookahead longer than half
// the route is an error, not a route of length 0 that "holds".
TEST(Limits, ProfileValuesThatWouldOverflowAndALookaheadPastTheEnd) {
  auto j = json{{"format", "waymark-project"}, {"version", 1}};
  j["robot"] = {{"sigma_v", 1e308}};
  EXPECT_NE(error_of(j).find("big.json: /robot: robot profile: sigma_v must be in [0, 10] m/s"), std::string::npos)
      << error_of(j);
  j["robot"] = {{"lqr_c", {1e308, 1, 1}}};
  EXPECT_NE(error_of(j).find("LQR weight C must be in [0, 1e6]"), std::string::npos) << error_of(j);
  model::TrajectorySpec spec;
  spec.name = "short";
  spec.waypoints = {{{0.0, 0.0}, 0.0}, {{10.0, 0.0}, 0.0}};
  auto profile = model::reference_profile();
  profile.lookahead = 40.0;
  try {
    model::generate_trajectory(spec, profile);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory \"short\": the route is 10.00 m long, not more than twice the "
                                         "lookahead of 40.00 m"),
              std::string::npos)
        << e.what();
  }
}
