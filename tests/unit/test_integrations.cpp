// Issue 18, the robots' formats: routes from VDMA LIF layouts, floor plans from ROS maps, and marker
// maps for the localizers, each read back by a small reader written here and compared with the plan.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/base/error.hpp"
#include "core/estimation/analysis.hpp"
#include "core/exports/export_plan.hpp"
#include "core/imports/floorplan_import.hpp"
#include "core/imports/lif_import.hpp"
#include "core/project/project_file.hpp"
#include "support/examples.hpp"

namespace fs = std::filesystem;
using namespace waymark;
using nlohmann::json;

namespace {

const fs::path source = WAYMARK_SOURCE_DIR;
const fs::path hall_lif = source / "projects/layouts/example-hall.lif.json";

json hall() {
  std::ifstream in(hall_lif);
  return json::parse(in);
}

std::string layout_error_of(const json& j, const imports::LayoutImportOptions& o = {}) {
  try {
    imports::read_lif(j, "hall.lif.json", o);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const model::TrajectorySpec* named(const imports::ImportedLayout& l, const std::string& name) {
  for (const auto& t : l.trajectories)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace

// A rational quadratic with the middle weight sqrt(1/2) is a quarter circle: every point on it.
TEST(Lif, NurbsIsEvaluatedExactly) {
  const std::vector<double> U{0, 0, 0, 1, 1, 1};
  const std::vector<Eigen::Vector2d> P{{22, 2}, {25, 2}, {25, 5}};
  const std::vector<double> w{1, std::sqrt(0.5), 1};
  for (double u = 0.0; u <= 1.0; u += 0.05)
    EXPECT_NEAR((imports::nurbs_point(2, U, P, w, u) - Eigen::Vector2d(22, 5)).norm(), 3.0, 1e-12) << u;
  EXPECT_NEAR(
      (imports::nurbs_point(2, U, P, w, 0.5) - Eigen::Vector2d(22 + 3 * std::sqrt(0.5), 5 - 3 * std::sqrt(0.5))).norm(),
      0.0, 1e-12);
  // Degree 1 is the control polygon itself.
  EXPECT_NEAR((imports::nurbs_point(1, {0, 0, 1, 1}, {{0, 0}, {4, 2}}, {1, 1}, 0.25) - Eigen::Vector2d(1, 0.5)).norm(),
              0, 1e-12);
}

TEST(Lif, TheExampleHallBecomesALoopASpurAndAZone) {
  const auto l = imports::import_lif(hall_lif);
  EXPECT_EQ(l.layout_id, "hall-1");
  EXPECT_EQ(l.vehicle_type, "agv-1");
  ASSERT_EQ(l.trajectories.size(), 2u);
  const auto* loop = named(l, "hall-1: loop at E");
  const auto* spur = named(l, "hall-1: E -> S");
  ASSERT_TRUE(loop && spur);
  EXPECT_TRUE(loop->closed);
  EXPECT_FALSE(spur->closed);
  // The loop's speed is its slowest edge's (the curve, 0.5 m/s); the spur's 0.3 m/s.
  EXPECT_DOUBLE_EQ(*loop->cruise_speed, 0.5);
  EXPECT_DOUBLE_EQ(*spur->cruise_speed, 0.3);
  // The curved corner: every waypoint between B and C lies on the circle, and the polyline's chords
  // leave it by at most the tolerance (a millimetre).
  int on_arc = 0;
  for (size_t i = 0; i < loop->waypoints.size(); ++i) {
    const auto& q = loop->waypoints[i].p;
    if (q.x() > 22.0 + 1e-9 && q.y() < 5.0 - 1e-9) {
      ++on_arc;
      EXPECT_NEAR((q - Eigen::Vector2d(22, 5)).norm(), 3.0, 1e-9);
      const auto& next = loop->waypoints[(i + 1) % loop->waypoints.size()].p;
      EXPECT_LT(3.0 - ((q + next) / 2 - Eigen::Vector2d(22, 5)).norm(), 0.001 + 1e-9);
    }
  }
  EXPECT_GT(on_arc, 8);
  EXPECT_NE(std::find(l.notes.begin(), l.notes.end(), "1 two-way edge (the same path both ways) taken once"),
            l.notes.end());
  ASSERT_EQ(l.zones.size(), 1u);
  EXPECT_EQ(l.zones[0].name, "deposit");
  EXPECT_DOUBLE_EQ(l.zones[0].d_max, 0.2);
  EXPECT_EQ(*l.zones[0].rect, Eigen::Vector4d(11.5, 15.5, 12.5, 16.5));
}

TEST(Lif, ImportedRoutesAreAnalyzedInAProject) {
  auto p = project::load_project(source / "projects/t1-figure-eight-range.json").project;
  auto l = imports::import_lif(hall_lif, {.zone_d_max = 0.25});
  imports::apply_layout(p, l);
  ASSERT_EQ(p.trajectories.size(), 2u);
  EXPECT_LE(p.bounds[0], 0.0);
  EXPECT_GE(p.bounds[2], 27.0);
  EXPECT_GE(p.bounds[3], 18.0);
  const auto a = estimation::analyze(p);  // both drivable by the follower
  ASSERT_EQ(a.trajectories.size(), 2u);
  EXPECT_GT(a.trajectories[0].trajectory.length, 60.0);
  // Written and read back, the project keeps them (the zone too).
  const auto again = project::parse_project(project::serialize_project(p), "again.json").project;
  EXPECT_EQ(again.trajectories, p.trajectories);
  EXPECT_EQ(again.regions.back().name, "deposit");
  EXPECT_DOUBLE_EQ(again.regions.back().d_max, 0.25);
}

// The 2.0 draft's names give the same routes.
TEST(Lif, TheTwoPointZeroDraftReadsTheSame) {
  std::string text = hall().dump();
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"vehicleTypeEdgeProperties", "mobileRobotTypeEdgeProperties"},
                                                        {"vehicleTypeNodeProperties", "mobileRobotTypeNodeProperties"},
                                                        {"vehicleTypeId", "mobileRobotTypeId"},
                                                        {"maxSpeed", "maximumSpeed"},
                                                        {"layoutDescription", "layoutDescriptor"}})
    text = std::regex_replace(text, std::regex(from), to);
  json v2 = json::parse(text);
  v2 = {{"metaInformation", v2["metaInformation"]}, {"origins", {{{"originId", "site"}, {"layouts", v2["layouts"]}}}}};
  v2["origins"][0]["layouts"][0]["edges"][0]["mobileRobotTypeEdgeProperties"][0]["corridor"] = {{"leftWidth", 0.5}};
  const auto a = imports::read_lif(hall(), "v1.json"), b = imports::read_lif(v2, "v2.json");
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  for (size_t i = 0; i < a.trajectories.size(); ++i) EXPECT_EQ(a.trajectories[i], b.trajectories[i]);
}

TEST(Lif, BadLayoutsNameTheirPlace) {
  json j = hall();
  j["layouts"][0]["edges"][2]["endNodeId"] = "Z";
  EXPECT_EQ(layout_error_of(j), "hall.lif.json: /layouts/0/edges/2/endNodeId: no node \"Z\" in layout \"hall-1\"");
  j = hall();
  j["layouts"][0]["edges"][1]["vehicleTypeEdgeProperties"][0]["trajectory"]["knotVector"] = {0, 0, 1, 1};
  EXPECT_EQ(layout_error_of(j),
            "hall.lif.json: /layouts/0/edges/1/vehicleTypeEdgeProperties/0/trajectory/knotVector: expected 6 knots "
            "(control points + degree + 1), got 4");
  j = hall();
  j["layouts"][0]["nodes"][1]["nodePosition"]["x"] = "22";
  EXPECT_EQ(layout_error_of(j), "hall.lif.json: /layouts/0/nodes/1/nodePosition/x: expected a number");
  j = hall();
  j["layouts"][0]["nodes"][3]["nodeId"] = "C";
  EXPECT_EQ(layout_error_of(j), "hall.lif.json: /layouts/0/nodes/3/nodeId: duplicate node \"C\"");
  j = hall();
  j["layouts"].push_back(j["layouts"][0]);
  j["layouts"][1]["layoutId"] = "hall-2";
  EXPECT_EQ(layout_error_of(j),
            "hall.lif.json: /: the file holds the layouts hall-1, hall-2: choose one with --layout");
  EXPECT_EQ(imports::read_lif(j, "x", {.layout_id = "hall-2"}).layout_id, "hall-2");
  // Edges for two vehicle types: one must be chosen; the other's edges are left out.
  j = hall();
  j["layouts"][0]["edges"][5]["vehicleTypeEdgeProperties"][0]["vehicleTypeId"] = "forklift";
  j["layouts"][0]["edges"][6]["vehicleTypeEdgeProperties"][0]["vehicleTypeId"] = "forklift";
  EXPECT_EQ(layout_error_of(j),
            "hall.lif.json: /layouts/0/edges: the edges name the vehicle types agv-1, forklift: choose one with "
            "--vehicle-type");
  const auto agv = imports::read_lif(j, "x", {.vehicle_type = "agv-1"});
  EXPECT_EQ(agv.trajectories.size(), 1u);
  EXPECT_EQ(agv.notes.front(), "2 edges for other vehicle types left out");
  EXPECT_NE(layout_error_of(json{{"layouts", json::array()}}).find("no layouts"), std::string::npos);
}

// A map_server map: 20 x 10 cells of 0.5 m, a wall around it and a pillar, origin (-1, 2).
TEST(RosMap, OccupiedCellsArePlacedByResolutionAndOrigin) {
  const int W = 20, H = 10;
  std::string pgm = "P5\n" + std::to_string(W) + " " + std::to_string(H) + "\n255\n";
  int occupied = 0;
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) {
      const bool wall = r == 0 || r == H - 1 || c == 0 || c == W - 1 || (r == 3 && c == 5);
      occupied += wall;
      pgm += static_cast<char>(wall ? 0 : (r == 5 && c == 10 ? 205 : 254));  // 205: unknown
    }
  std::ofstream(test_support::scratch_file("integrations", "map.pgm"), std::ios::binary) << pgm;
  std::ofstream(test_support::scratch_file("integrations", "map.yaml"))
      << "image: map.pgm  # beside the YAML\nmode: trinary\nresolution: 0.5\n"
         "origin: [-1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n";
  imports::FloorplanImportOptions o;
  o.occupied_areas = true;
  const auto l = imports::import_floorplan(test_support::scratch_file("integrations", "map.yaml"), o);
  Eigen::Vector4d box(1e9, 1e9, -1e9, -1e9);
  for (const auto& line : l.plan.all_outlines())
    for (const auto& q : line)
      box = {std::min(box[0], q.x()), std::min(box[1], q.y()), std::max(box[2], q.x()), std::max(box[3], q.y())};
  EXPECT_NEAR(box[0], -1.0, 1e-9);
  EXPECT_NEAR(box[1], 2.0, 1e-9);
  EXPECT_NEAR(box[2], -1.0 + W * 0.5, 1e-9);
  EXPECT_NEAR(box[3], 2.0 + H * 0.5, 1e-9);
  // The pillar, row 3 from the top = row 6 from the bottom, column 5: a 0.5 m square at (1.5, 5).
  bool pillar = false;
  for (const auto& line : l.plan.all_outlines())
    if (line.size() == 5 && std::abs(line[0].x() - 1.5) + std::abs(line[0].y() - 5.0) < 0.51) pillar = true;
  EXPECT_TRUE(pillar);
  EXPECT_EQ(l.plan.layer_names(), std::vector<std::string>{"occupied"}) << "a map's cells are one layer";
  // The occupied rectangles cover exactly the occupied cells.
  double area = 0.0;
  for (const auto& r : l.occupied) area += (r[1] - r[0]).norm() * (r[3] - r[0]).norm();
  EXPECT_NEAR(area, occupied * 0.25, 1e-9);
  EXPECT_NE(l.plan.notes.front().find("20 x 10 cells of 0.5 m, " + std::to_string(occupied) + " occupied"),
            std::string::npos)
      << l.plan.notes.front();
  // Rotated by the map's yaw about its origin: the far corner turns with it.
  std::ofstream(test_support::scratch_file("integrations", "turned.yaml"))
      << "image: map.pgm\nresolution: 0.5\norigin: [0, 0, 1.5707963267948966]\n"
         "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n";
  const auto t = imports::import_floorplan(test_support::scratch_file("integrations", "turned.yaml"), {});
  double min_x = 1e9;
  for (const auto& line : t.plan.all_outlines())
    for (const auto& q : line) min_x = std::min(min_x, q.x());
  EXPECT_NEAR(min_x, -H * 0.5, 1e-9);
}

TEST(RosMap, BadMapsSayWhy) {
  auto message = [](const std::string& yaml) {
    std::ofstream(test_support::scratch_file("integrations", "bad.yaml")) << yaml;
    try {
      imports::import_floorplan(test_support::scratch_file("integrations", "bad.yaml"), {});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string f = test_support::scratch_file("integrations", "bad.yaml").string();
  EXPECT_EQ(message("image: map.pgm\norigin: [0, 0, 0]\n"),
            f + ": the map needs a resolution in metres per cell, above 0 and at most 100");
  EXPECT_EQ(message("image: map.pgm\nresolution: 0.05\norigin: [0, 0]\n"),
            f + ": line 3 (origin): expected [x, y, yaw], three numbers");
  EXPECT_EQ(message("image: map.pgm\nresolution: fine\n"),
            f + ": line 2 (resolution): expected a number, got \"fine\"");
  EXPECT_NE(
      message("image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n").find("missing.pgm: cannot read this image"),
      std::string::npos);
  EXPECT_EQ(message("image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: fancy\n"),
            f + ": mode must be trinary, scale or raw, got \"fancy\"");
}

namespace {

project::Project ceiling_plan() {
  auto p = project::load_project(source / "projects/t1-figure-eight-camera-marker.json").project;
  p.landmarks[1].yaw = 0.5;
  return p;
}

installation::InstallationList list_of(const project::Project& p, const std::string& family) {
  installation::InstallationOptions o;
  o.family = family;
  return installation::installation_list(p, o);
}

}  // namespace

// Written, then read back by a reader of the tags.yaml layout: every marker at its plan position and
// height within 1 mm, facing down, with its code and its yaw.
TEST(LocalizerMaps, AprilTagRosRoundTrip) {
  const auto p = ceiling_plan();
  const fs::path out = test_support::scratch_file("integrations", "tags.yaml");
  exports::ExportOptions o;
  o.sheet.installation.family = "apriltag_36h11";
  exports::export_plan(p, exports::ExportFormat::apriltag_ros, out, o);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto list = list_of(p, "apriltag_36h11");
  const std::regex entry(
      R"(\{id: (\d+), size: ([0-9.]+), x: (-?[0-9.]+), y: (-?[0-9.]+), z: (-?[0-9.]+), qw: (-?[0-9.]+), qx: (-?[0-9.]+), qy: (-?[0-9.]+), qz: (-?[0-9.]+)\})");
  size_t k = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it, ++k) {
    ASSERT_LT(k, list.rows.size());
    const auto& m = *it;
    const auto& row = list.rows[k];
    EXPECT_EQ(std::stoi(m[1]), row.code);
    EXPECT_NEAR(std::stod(m[2]), p.robot.marker_size, 1e-9);
    EXPECT_NEAR(std::stod(m[3]), row.x, 1e-3);
    EXPECT_NEAR(std::stod(m[4]), row.y, 1e-3);
    EXPECT_NEAR(std::stod(m[5]), *p.default_landmark_height(), 1e-3);
    const Eigen::Quaterniond q(std::stod(m[6]), std::stod(m[7]), std::stod(m[8]), std::stod(m[9]));
    const Eigen::Vector3d normal = q * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(normal.z(), -1.0, 1e-4) << "facing down";
    const double yaw = row.id == p.landmarks[1].id ? 0.5 : 0.0;
    const Eigen::Vector3d x_axis = q * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(std::atan2(x_axis.y(), x_axis.x()), yaw, 1e-3) << row.id;
  }
  EXPECT_EQ(k, p.landmarks.size());
  EXPECT_NE(text.find("standalone_tags:"), std::string::npos);
  EXPECT_NE(text.find("name: \"" + list.rows[0].id + "\""), std::string::npos);
}

TEST(LocalizerMaps, AprilTagRos2AndFiducialSlam) {
  const auto p = ceiling_plan();
  const auto list = list_of(p, "apriltag_36h11");
  const std::string ros2 = exports::localizer_map(p, list, exports::ExportFormat::apriltag_ros2, {});
  EXPECT_NE(ros2.find("    family: 36h11\n"), std::string::npos) << ros2;
  std::string ids;
  for (const auto& r : list.rows) ids += (ids.empty() ? "" : ", ") + std::to_string(r.code);
  EXPECT_NE(ros2.find("ids: [" + ids + "]"), std::string::npos) << ros2;
  // fiducial_slam's map.txt, read as its loader reads it: id x y z rx ry rz variance numObs.
  const auto aruco = list_of(p, "aruco_4x4_50");
  std::istringstream lines(exports::localizer_map(p, aruco, exports::ExportFormat::fiducial_slam, {}));
  size_t k = 0;
  for (std::string line; std::getline(lines, line); ++k) {
    std::istringstream f(line);
    int id = 0, obs = 0;
    double x, y, z, rx, ry, rz, var;
    ASSERT_TRUE(f >> id >> x >> y >> z >> rx >> ry >> rz >> var >> obs) << line;
    EXPECT_EQ(id, aruco.rows[k].code);
    EXPECT_NEAR(x, aruco.rows[k].x, 1e-3);
    EXPECT_NEAR(y, aruco.rows[k].y, 1e-3);
    EXPECT_NEAR(z, *p.default_landmark_height(), 1e-3);
    EXPECT_DOUBLE_EQ(rx, 180.0);
    EXPECT_NEAR(rz, aruco.rows[k].id == p.landmarks[1].id ? 0.5 * 180.0 / M_PI : 0.0, 1e-3);
    EXPECT_NEAR(var, 0.005 * 0.005, 1e-12);
    EXPECT_EQ(obs, 1);
  }
  EXPECT_EQ(k, p.landmarks.size());
}

TEST(LocalizerMaps, AFamilyTheLocalizerCannotReadIsAnError) {
  const auto p = ceiling_plan();
  try {
    exports::localizer_map(p, list_of(p, "aruco_4x4_50"), exports::ExportFormat::apriltag_ros, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "apriltag_ros detects the AprilTag families 36h11, 25h9 and 16h5, not \"aruco_4x4_50\": choose --family "
              "apriltag_36h11");
  }
  auto no_size = p;
  no_size.robot.marker_size = 0.0;
  EXPECT_THROW(
      exports::localizer_map(no_size, list_of(no_size, "apriltag_36h11"), exports::ExportFormat::apriltag_ros, {}),
      Error);
  installation::InstallationOptions sized;
  sized.family = "apriltag_36h11";
  sized.marker_size = 0.2;
  EXPECT_NO_THROW(exports::localizer_map(no_size, installation::installation_list(no_size, sized),
                                         exports::ExportFormat::apriltag_ros, {}));
  // An AprilTag camera's project defaults to AprilTags.
  EXPECT_EQ(installation::default_marker_family(p),
            p.robot.name.find("apriltag") != std::string::npos ? "apriltag_36h11" : "aruco_4x4_50");
  EXPECT_EQ(installation::default_marker_family(p, true), "apriltag_36h11");
}
