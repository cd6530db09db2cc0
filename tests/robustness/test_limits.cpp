// Bounded resources: absurd inputs are refused with a message instead of exhausting memory or time.
#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/formation/ekf_check.hpp"
#include "core/model/trajectory.hpp"
#include "core/project/project_file.hpp"
#include "core/scene/view.hpp"
#include "support/load_error.hpp"

using namespace waymark;
using nlohmann::json;

namespace {

std::string load_error_of(const json& j) { return test_support::load_error(j, "big.json"); }

json base() { return json{{"format", "waymark-project"}, {"version", 1}}; }

TEST(Limits, MillionsOfWaypointsAreRefused) {
  json w = json::array();
  for (int i = 0; i < 100'001; ++i) w.push_back({{"x", i * 0.1}, {"y", 0.0}});
  auto j = base();
  j["trajectories"] = json::array({{{"name", "huge"}, {"waypoints", w}}});
  EXPECT_EQ(load_error_of(j), "big.json: /trajectories/0/waypoints: more than 100000 waypoints");
}

TEST(Limits, HundredThousandLandmarksAreRefused) {
  json l = json::array();
  for (int i = 0; i < 100'000; ++i) l.push_back({{"id", "L" + std::to_string(i)}, {"x", 1.0}, {"y", 1.0}});
  auto j = base();
  j["landmarks"] = l;
  EXPECT_EQ(load_error_of(j), "big.json: /landmarks: more than 10000 landmarks");
}

TEST(Limits, TenMillionStepTrajectoryIsRefused) {
  model::TrajectorySpec s;
  s.name = "to the moon";
  s.waypoints = {{{0, 0}, 0.0}, {{1e6, 0}, 0.0}};  // 2e7 steps at 0.5 m/s and 10 Hz
  try {
    model::generate_trajectory(s, model::reference_profile());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "trajectory \"to the moon\": 1000000 m of route needs 2e+07 steps at 0.5 m/s and dt 0.1 s, more than "
              "the 2000000 a trajectory may have: split it into shorter trajectories");
  }
}

TEST(Limits, HugeDwellIsBoundedToo) {
  model::TrajectorySpec s;
  s.name = "long nap";
  s.waypoints = {{{0, 0}, 1e9}, {{1, 0}, 0.0}};
  // The message blames the dwell, not the 1 m of route (issue 19).
  try {
    model::generate_trajectory(s, model::reference_profile());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("\"long nap\": its dwell times need 1e+10 steps at dt 0.1 s"),
              std::string::npos)
        << e.what();
  }
}

// Issue 19: the step limit is over all trajectories too, checked at load before anything is generated
// (1,000 trajectories of 24 km made analyze grow to 4 GB).
TEST(Limits, TheProjectsTotalStepsAreBoundedAtLoad) {
  auto j = base();
  j["bounds"] = {-10, -10, 25000, 200};
  json ts = json::array();
  for (int i = 0; i < 1000; ++i)
    ts.push_back({{"name", "t" + std::to_string(i)},
                  {"waypoints", {{{"x", 0.0}, {"y", i * 0.1}}, {{"x", 24000.0}, {"y", i * 0.1}}}}});
  j["trajectories"] = ts;
  EXPECT_EQ(load_error_of(j),
            "big.json: /trajectories: the trajectories need up to 4.8e+08 steps in all, more than the 5e+06 a project "
            "may have: split the site into several projects, or lengthen robot.dt");
  // One trajectory over its own limit is named by its pointer.
  j["trajectories"] = json::array(
      {ts[0], {{"name", "nap"},
               {"waypoints",
                {{{"x", 0.0}, {"y", 0.0}, {"dwell", 86400.0}}, {{"x", 5.0}, {"y", 0.0}, {"dwell", 86400.0}},
                 {{"x", 5.0}, {"y", 5.0}, {"dwell", 86400.0}}}}}});
  EXPECT_NE(load_error_of(j).find("big.json: /trajectories/1: trajectory \"nap\": its dwell times need"),
            std::string::npos)
      << load_error_of(j);
}

// Issue 19: a floor plan's cached outlines reach every sink as they are, so they are coordinates too.
TEST(Limits, FloorPlanOutlinesAreCoordinates) {
  auto j = base();
  j["floorplan"] = {{"path", "hall.dxf"}, {"outlines", {{{0.0, 0.0}, {1e250, 0.0}}}}};
  EXPECT_NE(load_error_of(j).find("big.json: /floorplan/outlines/0/1/0: expected metres within +-1,000 km"),
            std::string::npos)
      << load_error_of(j);
}

// Issue 19: "in/x.json: /sensor: in/x.json: /sensor: expected a string" said the place twice.
TEST(Limits, AWrongTypeNamesItsPlaceOnce) {
  auto j = base();
  j["sensor"] = 5;
  EXPECT_EQ(load_error_of(j), "big.json: /sensor: expected a string");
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
  EXPECT_NE(load_error_of(j).find("big.json: /landmarks/0/x: expected metres within +-1,000 km"), std::string::npos)
      << load_error_of(j);
  j = json{{"format", "waymark-project"}, {"version", 1}};
  j["bounds"] = {0, 0, 1e7, 10};
  EXPECT_NE(load_error_of(j).find("big.json: /bounds/2: expected metres within"), std::string::npos)
      << load_error_of(j);
  j = json{{"format", "waymark-project"}, {"version", 1}};
  j["trajectories"] = json::array({{{"waypoints", {{{"x", 0}, {"y", 0}}, {{"x", -2e6}, {"y", 0}}}}}});
  EXPECT_NE(load_error_of(j).find("/trajectories/0/waypoints/1/x: expected metres within"), std::string::npos)
      << load_error_of(j);
  for (long long v : {4294967297LL, -4294967297LL}) {
    j = json{{"format", "waymark-project"}, {"version", 1}};
    j["version"] = v;
    EXPECT_NE(load_error_of(j).find("big.json: /version: expected an integer in"), std::string::npos)
        << load_error_of(j);
  }
}

// Issue 19: profile values whose products overflow are refused at load. A route no longer depends on a
// follower's lookahead (which made a 10 m route T = 0 and "holds"): it is driven to its last waypoint,
// and the retired key only warns.
TEST(Limits, ProfileValuesThatWouldOverflowAndAShortRoute) {
  auto j = json{{"format", "waymark-project"}, {"version", 1}};
  j["robot"] = {{"sigma_v", 1e308}};
  EXPECT_NE(load_error_of(j).find("big.json: /robot: robot profile: sigma_v must be in [0, 10] m/s"), std::string::npos)
      << load_error_of(j);
  j["robot"] = {{"lqr_c", {1e308, 1, 1}}};
  EXPECT_NE(load_error_of(j).find("LQR weight C must be in [0, 1e6]"), std::string::npos) << load_error_of(j);
  model::TrajectorySpec spec;
  spec.name = "short";
  spec.waypoints = {{{0.0, 0.0}, 0.0}, {{10.0, 0.0}, 0.0}};
  const auto tr = model::generate_trajectory(spec, model::reference_profile());
  EXPECT_EQ(tr.T(), 200);
  EXPECT_LE((tr.x.back().head<2>() - Eigen::Vector2d(10.0, 0.0)).norm(), 1e-12);
  j["robot"] = {{"path_tolerance", -0.1}};
  EXPECT_NE(load_error_of(j).find("big.json: /robot/path_tolerance: expected a number >= 0"), std::string::npos)
      << load_error_of(j);
  j["robot"] = {{"lookahead", 40}};
  const auto loaded = project::from_json(j, "old.json");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_EQ(loaded.warnings[0],
            "old.json: /robot/lookahead: no longer used: routes follow the drawing within robot.path_tolerance");
}

// Issue 19: robots x EKF size and pixels are bounded before anything is allocated (formation --ekf died
// of bad_alloc at 100 robots; screenshot at 16384 x 16384 at 3.3 GB).
TEST(Limits, EkfWorkAndImagePixelsAreBounded) {
  formation::EkfCheckOptions o;
  EXPECT_NO_THROW(formation::check_ekf_work(100, o));
  try {
    formation::check_ekf_work(500, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "/formation/ekf: the EKF check of 500 robots over 600 steps is about 1.2e+12 operations, more than "
              "the 2e+11 it may take (about a minute): lower formation.ekf.steps to 100 or check a smaller team");
  }
  EXPECT_EQ(formation::ekf_check_work(500, 100), 100 * 2.0 * 1000.0 * 1000.0 * 1000.0);
  EXPECT_EQ(scene::parse_size("8192x8192"), Eigen::Vector2i(8192, 8192));
  EXPECT_EQ(scene::parse_size("16384x4096"), Eigen::Vector2i(16384, 4096));
  try {
    scene::parse_size("16384x16384");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "--size: 16384x16384 is 268 megapixels, more than the 67 (8192x8192) an image may have; for a print "
              "at this size export a PDF or SVG");
  }
}
