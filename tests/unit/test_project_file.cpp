// The project file: round trip and one test per kind of bad input, with its message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/base/error.hpp"
#include "core/project/project_file.hpp"
#include "support/examples.hpp"
#include "support/load_error.hpp"

using namespace waymark;
using namespace waymark::project;
using nlohmann::json;

namespace {

json minimal() {
  return json::parse(R"({"format": "waymark-project", "version": 1, "name": "m",
    "trajectories": [{"name": "a", "waypoints": [{"x": 1, "y": 1}, {"x": 5, "y": 1}, {"x": 5, "y": 4}]}],
    "landmarks": [{"id": "L1", "x": 2, "y": 2}]})");
}

std::string error_of(const json& j) { return test_support::load_error(j); }

TEST(ProjectFile, ExamplesRoundTripExactly) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test_support::examples_dir)) {
    if (entry.path().extension() != ".json") continue;
    const auto a = load_project(entry.path());
    const std::string once = serialize_project(a.project);
    const auto b = parse_project(once, "again");
    EXPECT_EQ(serialize_project(b.project), once) << entry.path();
    EXPECT_TRUE(b.warnings.empty());
    ++n;
  }
  EXPECT_GE(n, 15);
}

TEST(ProjectFile, FullRoundTripKeepsEveryField) {
  Project p;
  p.name = "full";
  p.robot.sigma_b = 0.1234567890123;
  p.sensor = model::SensorType::bearing;
  p.p_min = 0.95;
  model::TrajectorySpec t;
  t.name = "r";
  t.closed = true;
  t.cruise_speed = 0.7;
  t.waypoints = {{{0.1, 0.2}, 1.5}, {{3.3, 0.2}, 0.0}, {{3.3, 4.4}, 0.0}};
  p.trajectories.push_back(t);
  model::Region g;
  g.name = "zone";
  g.d_max = 0.2;
  g.polygon = {{0, 0}, {1, 0}, {0.5, 1}};
  p.regions.push_back(g);
  p.landmarks.push_back({"L7", 1.0 / 3.0, 2.0, 3.1, true, "north wall"});
  p.mounting.allowed.push_back(model::rectangle(0, 0, 15, 15));
  p.mounting.forbidden.push_back(model::rectangle(4, 4, 5, 5));
  p.mounting.min_spacing = 0.5;
  p.montecarlo = project::read_montecarlo_section({{"episodes", 500}, {"note", "kept"}}, "x", nullptr);
  const auto s = serialize_project(p);
  const auto back = parse_project(s, "x").project;
  EXPECT_EQ(serialize_project(back), s);
  EXPECT_EQ(back.landmarks[0].x, 1.0 / 3.0);
  EXPECT_EQ(*back.landmarks[0].height, 3.1);
  EXPECT_TRUE(back.landmarks[0].fixed);
  EXPECT_EQ(back.trajectories[0].waypoints[0].dwell, 1.5);
  EXPECT_EQ(back.montecarlo->settings.episodes, 500);
  EXPECT_EQ(back.montecarlo->extra["note"], "kept");
}

TEST(ProjectFile, SaveIsAtomicAndLoadable) {
  const auto dir = std::filesystem::temp_directory_path() / "waymark-save-test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "p.json";
  Project p = from_json(minimal(), "m").project;
  save_project(p, path);
  p.name = "second";
  save_project(p, path);
  EXPECT_EQ(load_project(path).project.name, "second");
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "p.json") << "a temporary file was left behind";
  std::filesystem::remove_all(dir);
}

TEST(ProjectFile, NotANumber) {
  auto j = minimal();
  j["trajectories"][0]["waypoints"][2]["x"] = "three";
  EXPECT_EQ(error_of(j), "t.json: /trajectories/0/waypoints/2/x: expected a number");
}

TEST(ProjectFile, BrokenJson) {
  try {
    parse_project("{\"format\": ", "broken.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json: not valid JSON"), std::string::npos) << e.what();
  }
}

TEST(ProjectFile, NumberOverflowIsBadJsonNotACrash) {
  // Regression: fuzz_project_loader found json::parse throwing out_of_range, which escaped the loader.
  try {
    parse_project(R"({"format": "waymark-project", "version": 1, "d_max": 4.342264628E69124})", "huge.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("huge.json: not valid JSON"), std::string::npos) << e.what();
  }
}

TEST(ProjectFile, MissingFile) {
  try {
    load_project("/nonexistent/x.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.json: no such file");
  }
  // A folder or a device is not "Operation not supported" (issue 19).
  for (const char* path : {"/tmp", "/dev/null"}) {
    try {
      load_project(path);
      FAIL() << path;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string(path) + ": ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(path == std::string("/tmp") ? "is a folder" : "not a regular file"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(ProjectFile, WrongFormatAndNewerVersion) {
  auto j = minimal();
  j["format"] = "something";
  EXPECT_EQ(error_of(j), "t.json: /format: not a waymark project");
  j = minimal();
  j["version"] = project::project_format_version + 1;
  EXPECT_NE(error_of(j).find("t.json: /version: written by a newer Waymark (format version " +
                             std::to_string(project::project_format_version + 1) + ")"),
            std::string::npos);
}

TEST(ProjectFile, ZeroLengthSegment) {
  auto j = minimal();
  j["trajectories"][0]["waypoints"][2] = {{"x", 5}, {"y", 1}};
  EXPECT_EQ(error_of(j), "t.json: /trajectories/0/waypoints/2: repeats waypoint 1 (zero-length segment)");
}

TEST(ProjectFile, EmptyTrajectory) {
  auto j = minimal();
  j["trajectories"][0]["waypoints"] = json::array();
  EXPECT_EQ(error_of(j), "t.json: /trajectories/0/waypoints: a trajectory needs at least two waypoints, has 0");
}

TEST(ProjectFile, ImpossibleDmaxAndPmin) {
  auto j = minimal();
  j["d_max"] = -0.5;
  EXPECT_EQ(error_of(j), "t.json: /d_max: expected a positive number, got -0.5");
  j = minimal();
  j["p_min"] = 1.0;
  EXPECT_EQ(error_of(j), "t.json: /p_min: expected a probability in (0, 1), got 1.0");
  j = minimal();
  j["regions"] = json::parse(R"([{"name": "z", "d_max": 0, "rect": [0, 0, 1, 1]}])");
  EXPECT_EQ(error_of(j), "t.json: /regions/0/d_max: expected a positive number, got 0");
}

TEST(ProjectFile, NegativeSigma) {
  auto j = minimal();
  j["robot"] = {{"sigma_v", -0.1}};
  EXPECT_EQ(error_of(j), "t.json: /robot/sigma_v: expected a number >= 0, got -0.1");
}

TEST(ProjectFile, UnknownSensorAndDuplicateIds) {
  auto j = minimal();
  j["sensor"] = "lidar";
  EXPECT_NE(error_of(j).find("t.json: /sensor: unknown sensor \"lidar\""), std::string::npos);
  j = minimal();
  j["landmarks"].push_back({{"id", "L1"}, {"x", 3}, {"y", 3}});
  EXPECT_EQ(error_of(j), "t.json: /landmarks/1: duplicate landmark id \"L1\"");
}

TEST(ProjectFile, NanIsRejected) {
  auto j = minimal();
  j["landmarks"][0]["x"] = std::nan("");
  EXPECT_EQ(error_of(j), "t.json: /landmarks/0/x: expected a finite number");
  j = minimal();
  j["landmarks"][0]["x"] = nullptr;  // what a NaN becomes in a written file
  EXPECT_EQ(error_of(j), "t.json: /landmarks/0/x: expected a number");
}

TEST(ProjectFile, UnknownKeysWarnNotDropSilently) {
  auto j = minimal();
  j["colour"] = "red";
  j["trajectories"][0]["speed"] = 3;
  const auto r = from_json(j, "t.json");
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_EQ(r.warnings[0], "t.json: /trajectories/0/speed: unknown key, ignored");
  EXPECT_EQ(r.warnings[1], "t.json: /colour: unknown key, not used (kept when saved)");
  // What the warning promises: a save writes the top-level key back, as it was.
  EXPECT_EQ(to_json(r.project)["colour"], "red");
}

}  // namespace

// Hardware profiles (docs/model.md, Hardware sensors): a named profile gives its figures, the file's keys
// override them, everything round-trips, and a camera without a height to look at is refused by name.
TEST(ProjectFile, HardwareProfilesHeightsAndTheCamera) {
  auto j = minimal();
  j["robot"] = {{"profile", "uwb-anchors"}, {"sigma_r", 0.2}};
  j["sensor"] = "range";
  j["ceiling_height"] = 9.0;
  j["landmarks"] = json::array({{{"id", "A1"}, {"x", 1.0}, {"y", 2.0}, {"height", 4.0}, {"yaw", 0.5}}});
  const auto p = from_json(j, "u.json").project;
  EXPECT_EQ(p.robot.name, "uwb-anchors");
  EXPECT_EQ(p.robot.fov, 25.0) << "from the profile";
  EXPECT_EQ(p.robot.sigma_r, 0.2) << "the file overrides the profile";
  EXPECT_EQ(p.robot.landmark_height, 3.5);
  EXPECT_FALSE(p.robot.source.empty());
  EXPECT_EQ(p.ceiling_height, 9.0);
  EXPECT_EQ(p.landmarks[0].yaw, 0.5);
  EXPECT_EQ(p.landmark_dz(), std::vector<double>{4.0 - 0.5});
  EXPECT_EQ(p.default_dz(), 3.5 - 0.5) << "the profile's mounting height before the ceiling";
  const auto back = from_json(to_json(p), "u.json").project;
  EXPECT_EQ(back.robot, p.robot);
  EXPECT_EQ(back.ceiling_height, p.ceiling_height);
  EXPECT_EQ(back.landmarks, p.landmarks);
  EXPECT_FALSE(to_json(from_json(minimal(), "m").project)["robot"].contains("r_min"))
      << "a reference project is written as before";

  auto cam = minimal();
  cam["robot"] = {{"profile", "ceiling-camera-apriltag"}};
  cam["sensor"] = "camera-marker";
  try {
    from_json(cam, "c.json");
    FAIL() << "a camera with no ceiling height";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("c.json: /robot: the camera-marker sensor needs the markers' height"),
              std::string::npos)
        << e.what();
  }
  cam["ceiling_height"] = 0.5;  // below the camera
  try {
    from_json(cam, "c.json");
    FAIL() << "a ceiling below the camera";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("c.json: /ceiling_height: a marker"), std::string::npos) << e.what();
  }
  cam["ceiling_height"] = 4.0;
  const auto c = from_json(cam, "c.json").project;
  EXPECT_NEAR(c.view().r_max, 3.6 * std::tan(M_PI / 6) - 0.2 / std::sqrt(2.0), 1e-12);
}

// Issue 34: a mistyped profile name no longer means the reference robot in silence.
TEST(ProjectFile, AnUnknownProfileIsAnError) {
  auto j = nlohmann::json::parse(std::ifstream(std::string(WAYMARK_SOURCE_DIR) + "/projects/t5-pick-place-range.json"));
  j["robot"]["profile"] = "sick-nav35";
  try {
    project::from_json(j, "typo.json");
    FAIL() << "loaded";
  } catch (const Error& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("typo.json: /robot/profile: unknown profile \"sick-nav35\"; known: reference, "
                                    "ceiling-camera-apriltag",
                                    0),
        0u)
        << e.what();
  }
  j["robot"]["profile"] = "sick-nav350";
  EXPECT_NO_THROW(project::from_json(j, "ok.json"));
}

// Issue 34: p_min has a documented upper bound, where a guarantee can still be confirmed.
TEST(ProjectFile, PMinHasAnUpperBound) {
  auto j =
      nlohmann::json::parse(std::ifstream(std::string(WAYMARK_SOURCE_DIR) + "/projects/t1-figure-eight-range.json"));
  j["p_min"] = 1.0 - 1e-16;
  try {
    project::from_json(j, "p.json");
    FAIL() << "loaded";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("p.json: /p_min: p_min must be at most 0.99999", 0), 0u) << e.what();
  }
  j["p_min"] = project::max_p_min;
  EXPECT_NO_THROW(project::from_json(j, "p.json"));
}
