// Issue 18, the robots' formats: routes from VDMA LIF layouts and floor plans from ROS maps, each read
// back and compared with the plan (the localizers' marker maps: test_localizer_maps.cpp).
#include <gtest/gtest.h>
#include <sys/stat.h>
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

using test_support::source_dir;
const fs::path hall_lif = source_dir / "projects/layouts/example-hall.lif.json";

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
  auto p = project::load_project(source_dir / "projects/t1-figure-eight-range.json").project;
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

// Issue 46 point 1: the LIF 2 draft's names (VDMA dev/V2: origins, vehicleTypeIds[], maxSpeed) give the same
// routes; the names earlier Waymark versions read and no LIF document uses are refused, naming the draft's.
TEST(Lif, TheLifTwoDraftReadsTheSame) {
  json v2 = hall();
  for (auto& l : v2["layouts"]) {
    for (auto& n : l["nodes"])
      for (auto& q : n["vehicleTypeNodeProperties"]) q["vehicleTypeIds"] = {q["vehicleTypeId"]}, q.erase("vehicleTypeId");
    for (auto& e : l["edges"])
      for (auto& q : e["vehicleTypeEdgeProperties"]) q["vehicleTypeIds"] = {q["vehicleTypeId"]}, q.erase("vehicleTypeId");
  }
  v2 = {{"metaInformation", v2["metaInformation"]}, {"origins", {{{"originId", "site"}, {"layouts", v2["layouts"]}}}}};
  v2["origins"][0]["layouts"][0]["edges"][0]["vehicleTypeEdgeProperties"][0]["corridor"] = {
      {"maximumLeftWidth", 0.5}, {"maximumRightWidth", 0.7}, {"corridorReferencePoint", "KINEMATIC_CENTER"}};
  const auto a = imports::read_lif(hall(), "v1.json"), b = imports::read_lif(v2, "v2.json");
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  for (size_t i = 0; i < a.trajectories.size(); ++i) EXPECT_EQ(a.trajectories[i], b.trajectories[i]);
  // The corridor becomes a zone along its edge, with the d_max of its narrower side.
  ASSERT_EQ(b.corridors.size(), 1u);
  EXPECT_DOUBLE_EQ(b.corridors[0].d_max, 0.5);
  auto renamed = [&](const std::string& from, const std::string& to) {
    return json::parse(std::regex_replace(v2.dump(), std::regex("\"" + from + "\""), "\"" + to + "\""));
  };
  EXPECT_EQ(layout_error_of(renamed("vehicleTypeEdgeProperties", "mobileRobotTypeEdgeProperties")),
            "hall.lif.json: /origins/0/layouts/0/edges/0/mobileRobotTypeEdgeProperties: \"mobileRobotTypeEdgeProperties\" "
            "is no LIF name (earlier Waymark versions read it); the LIF 2 draft writes \"vehicleTypeEdgeProperties\"");
  EXPECT_NE(layout_error_of(renamed("vehicleTypeIds", "mobileRobotTypes")).find("the LIF 2 draft writes \"vehicleTypeIds\""),
            std::string::npos);
  json fast = v2;
  fast["origins"][0]["layouts"][0]["edges"][0]["vehicleTypeEdgeProperties"][0]["maximumSpeed"] = 1.0;
  EXPECT_NE(layout_error_of(fast).find("vehicleTypeEdgeProperties/0/maximumSpeed: \"maximumSpeed\" is no LIF name"),
            std::string::npos)
      << layout_error_of(fast);
}

// Issue 46 point 1: an edge with properties for two vehicle types (the draft's vehicleTypeIds), written in
// either order: without a choice the import refuses, listing the types; with one, that type's speed and
// corridor, whatever the order (before, the first property silently won: 0.80 or 1.00 m/s by the order).
TEST(Lif, TwoVehicleTypesOnAnEdgeNeedAChoiceAndGiveTheirOwnSpeed) {
  for (const bool swapped : {false, true}) {
    json j = hall();
    for (auto& l : j["layouts"])
      for (auto& e : l["edges"]) {
        json amr = {{"vehicleTypeIds", {"acme.amr1"}}, {"maxSpeed", 1.0},
                    {"corridor", {{"maximumLeftWidth", 0.6}, {"maximumRightWidth", 0.6}}}};
        json tug = {{"vehicleTypeIds", {"acme.tug2", "other.tug"}}, {"maxSpeed", 0.8},
                    {"corridor", {{"maximumLeftWidth", 0.3}, {"maximumRightWidth", 0.3}}}};
        e["vehicleTypeEdgeProperties"] = swapped ? json::array({tug, amr}) : json::array({amr, tug});
      }
    for (auto& l : j["layouts"])
      for (auto& n : l["nodes"]) n["vehicleTypeNodeProperties"] = {{{"vehicleTypeIds", {"acme.amr1", "acme.tug2"}}}};
    try {
      imports::read_lif(j, "two.json", {.level = "0"});
      ADD_FAILURE() << "no vehicle type chosen, yet imported";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("the edges name the vehicle types acme.amr1, acme.tug2, other.tug: choose "
                                           "one with --vehicle-type"),
                std::string::npos)
          << e.what();
    }
    for (const auto& [asked, speed, d_max] :
         {std::tuple{"acme.amr1", 1.0, 0.6}, std::tuple{"amr1", 1.0, 0.6}, std::tuple{"acme.tug2", 0.8, 0.3}}) {
      const auto l = imports::read_lif(j, "two.json", {.level = "0", .vehicle_type = asked});
      ASSERT_FALSE(l.trajectories.empty());
      for (const auto& t : l.trajectories) EXPECT_DOUBLE_EQ(*t.cruise_speed, speed) << asked << " " << swapped;
      ASSERT_FALSE(l.corridors.empty());
      for (const auto& c : l.corridors) EXPECT_DOUBLE_EQ(c.d_max, d_max) << asked << " " << swapped;
    }
  }
}

// Issue 46 point 1: allowedDeviationXY, on a node (its vehicle type's property, or its nodePosition) and on
// an edge, is the deviation allowed there: a d_max zone, an ellipse around the node, a band along the edge,
// d_max the semi-minor axis; none with --ignore-allowed-deviation, none for a zero ("as precisely as it can").
TEST(Lif, AllowedDeviationsBecomeDMaxZones) {
  json j = hall();
  auto& nodes = j["layouts"][0]["nodes"];
  auto& edges = j["layouts"][0]["edges"];
  nodes[0]["vehicleTypeNodeProperties"][0]["allowedDeviationXY"] = {{"a", 0.4}, {"b", 0.15}, {"theta", 0.5}};
  nodes[1]["nodePosition"]["allowedDeviationXY"] = {{"a", 0.1}, {"b", 0.1}, {"theta", 0.0}};
  nodes[2]["vehicleTypeNodeProperties"][0]["allowedDeviationXY"] = {{"a", 0.0}, {"b", 0.0}, {"theta", 0.0}};
  edges[1]["vehicleTypeEdgeProperties"][0]["allowedDeviationXY"] = {{"a", 0.25}, {"b", 0.25}, {"theta", 0.0}};
  const auto l = imports::read_lif(j, "dev.json", {.level = "0"});
  ASSERT_EQ(l.deviations.size(), 3u);
  const std::string n0 = nodes[0]["nodeId"], n1 = nodes[1]["nodeId"], e1 = edges[1]["edgeId"];
  const Eigen::Vector2d p0(nodes[0]["nodePosition"]["x"], nodes[0]["nodePosition"]["y"]);
  EXPECT_EQ(l.deviations[0].name, "allowed deviation " + n0);
  EXPECT_DOUBLE_EQ(l.deviations[0].d_max, 0.15);
  // The ellipse: 0.39 m along its major axis (theta 0.5 rad) lies inside, 0.2 m across it does not.
  const Eigen::Vector2d major(std::cos(0.5), std::sin(0.5)), minor(-std::sin(0.5), std::cos(0.5));
  EXPECT_TRUE(model::contains(l.deviations[0].polygon, p0 + 0.39 * major));
  EXPECT_FALSE(model::contains(l.deviations[0].polygon, p0 + 0.2 * minor));
  EXPECT_EQ(l.deviations[1].name, "allowed deviation " + n1);
  EXPECT_DOUBLE_EQ(l.deviations[1].d_max, 0.1);
  EXPECT_EQ(l.deviations[2].name, "allowed deviation " + e1);
  EXPECT_DOUBLE_EQ(l.deviations[2].d_max, 0.25);
  EXPECT_NE(std::find(l.notes.begin(), l.notes.end(),
                      "1 allowed deviation of 0 (as precisely as the vehicle can): no zone, the project's d_max "
                      "applies there"),
            l.notes.end());
  EXPECT_TRUE(imports::read_lif(j, "dev.json", {.level = "0", .ignore_allowed_deviation = true}).deviations.empty());
  // Into the project: zones of their own names.
  project::Project p;
  auto imported = imports::read_lif(j, "dev.json", {.level = "0"});
  imports::apply_layout(p, imported);
  EXPECT_EQ(std::count_if(p.regions.begin(), p.regions.end(),
                          [](const auto& r) { return r.name.rfind("allowed deviation ", 0) == 0; }),
            3);
}

// --corridors area: a corridor is the band it allows, driven freely; its lanes stay inside it.
TEST(Lif, CorridorsAsAreasAreTheirBandsDrivenFreely) {
  json j = hall();
  auto& edges = j["layouts"][0]["edges"];
  edges[0]["vehicleTypeEdgeProperties"][0]["corridor"] = {{"maximumLeftWidth", 0.5}, {"maximumRightWidth", 0.7}};
  edges[2]["vehicleTypeEdgeProperties"][0]["corridor"] = {
      {"maximumLeftWidth", 1.0}, {"maximumRightWidth", 1.0}, {"corridorReferencePoint", "CONTOUR"}};
  const auto zones = imports::read_lif(j, "hall.json");
  EXPECT_EQ(zones.corridors.size(), 1u) << "a contour corridor without --vehicle-width is no zone";
  EXPECT_TRUE(zones.areas.empty());
  auto l = imports::read_lif(j, "hall.json", {.corridors_as_areas = true, .robot_radius = 0.3});
  EXPECT_TRUE(l.corridors.empty());
  ASSERT_EQ(l.areas.size(), 2u);
  EXPECT_EQ(l.areas[0].name, "corridor AB");
  EXPECT_EQ(l.areas[1].name, "corridor CD");
  EXPECT_DOUBLE_EQ(*l.areas[0].speed, 1.0);
  EXPECT_DOUBLE_EQ(l.areas[0].lane_spacing, 0.6);  // half the 1.2 m band
  EXPECT_DOUBLE_EQ(l.areas[1].lane_spacing, 0.7);  // the contour's 2 m less the robot's 0.6 m, halved

  auto p = project::load_project(source_dir / "projects/t1-figure-eight-range.json").project;
  p.robot.radius = 0.3;
  imports::apply_layout(p, l);
  ASSERT_EQ(p.areas.size(), 2u);
  const auto a = estimation::analyze(p);
  int along_ab = 0, in_ab = 0, in_cd = 0;
  for (const auto& t : a.trajectories) {
    if (t.lin.area < 0) continue;
    for (const auto& x : t.lin.x) {
      if (t.trajectory.name.rfind("corridor AB", 0) == 0) {
        // A-B runs along +x at y = 2: 0.5 m to its left, 0.7 m to its right, the kinematic centre's band.
        ASSERT_GE(x.y(), 2.0 - 0.7 - 1e-6);
        ASSERT_LE(x.y(), 2.0 + 0.5 + 1e-6);
        ASSERT_GE(x.x(), 2.0 - 1e-3 - 0.3);
        ASSERT_LE(x.x(), 22.0 + 1e-3 + 0.3);
        ++in_ab;
      } else {
        // C-D runs along +y at x = 25: the contour within 1 m each side, the centre within 0.7 m.
        ASSERT_GE(x.x(), 25.0 - 0.7 - 1e-6);
        ASSERT_LE(x.x(), 25.0 + 0.7 + 1e-6);
        ++in_cd;
      }
    }
    along_ab += t.trajectory.name.rfind("corridor AB / heading 0 deg", 0) == 0;
  }
  EXPECT_GE(along_ab, 2) << "two lanes along a narrow band";
  EXPECT_GT(in_ab, 0);
  EXPECT_GT(in_cd, 0);
  // A contour corridor narrower than the robot is refused with the edge's name.
  edges[2]["vehicleTypeEdgeProperties"][0]["corridor"] = {
      {"maximumLeftWidth", 0.2}, {"maximumRightWidth", 0.3}, {"corridorReferencePoint", "CONTOUR"}};
  try {
    imports::read_lif(j, "hall.json", {.corridors_as_areas = true, .robot_radius = 0.3});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("edge CD: its corridor (0.2 m left, 0.3 m right of the path, for the "
                                         "robot's contour) leaves no room for a robot of radius 0.3 m"),
              std::string::npos)
        << e.what();
  }
}

TEST(Lif, BadLayoutsNameTheirPlace) {
  json j = hall();
  j["layouts"][0]["edges"][2]["endNodeId"] = "Z";
  EXPECT_EQ(layout_error_of(j),
            "hall.lif.json: /layouts/0/edges/2/endNodeId: no node \"Z\" in layout \"hall-1\" or any other layout of "
            "the file");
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
  // Two levels: one is chosen. Two layouts of one level are one site, so their node ids must differ.
  j = hall();
  j["layouts"].push_back(j["layouts"][0]);
  j["layouts"][1]["layoutId"] = "hall-2";
  EXPECT_EQ(layout_error_of(j), "hall.lif.json: /layouts/1/nodes/0/nodeId: duplicate node \"A\"");
  j["layouts"][1]["layoutLevelId"] = "1";
  EXPECT_EQ(layout_error_of(j),
            "hall.lif.json: /: the file holds the levels 0 (hall-1), 1 (hall-2): choose one with --level (every "
            "layout of a level is imported as one site), or a layout with --layout");
  EXPECT_EQ(imports::read_lif(j, "x", {.layout_id = "hall-2"}).layout_id, "hall-2");
  EXPECT_EQ(imports::read_lif(j, "x", {.level = "1"}).layout_id, "hall-2");
  for (auto& l : j["layouts"]) l.erase("layoutLevelId");
  EXPECT_EQ(layout_error_of(j),
            "hall.lif.json: /: the file holds the layouts hall-1, hall-2: choose one with --layout");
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

// --area-from-free: a 10 m x 6 m map of 5 cm cells; a wall at x = 8 m parts a closet off the floor, a diagonal
// wall cuts the floor's lower right corner, a 1 m pillar stands in the floor, an unknown patch sits in its upper
// left corner with two free cells inside (speckle, left out).
TEST(RosMap, FreeCellsBecomeAreasWithTheirObstaclesAsHoles) {
  const int W = 200, H = 120;
  const double res = 0.05;
  auto cell = [&](int c, int r) -> unsigned char {  // r from the bottom
    const double x = (c + 0.5) * res, y = (r + 0.5) * res;
    if (c == 0 || r == 0 || c == W - 1 || r == H - 1 || c == 160) return 0;
    if (x > 4.0 && x < 5.0 && y > 2.0 && y < 3.0) return 0;
    if (x > 6.0 && x < 8.0 && y < x - 6.0) return 0;  // the diagonal wall's far side, solid
    if (x < 1.0 && y > 5.0) return (c == 5 && (r == 110 || r == 111)) ? 254 : 205;
    return 254;
  };
  std::string pgm = "P5\n" + std::to_string(W) + " " + std::to_string(H) + "\n255\n";
  for (int row = 0; row < H; ++row)
    for (int c = 0; c < W; ++c) pgm += static_cast<char>(cell(c, H - 1 - row));
  std::ofstream(test_support::scratch_file("integrations", "free.pgm"), std::ios::binary) << pgm;
  std::ofstream(test_support::scratch_file("integrations", "free.yaml"))
      << "image: free.pgm\nmode: trinary\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
         "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  imports::FloorplanImportOptions o;
  o.free_regions = true;
  const auto l = imports::import_floorplan(test_support::scratch_file("integrations", "free.yaml"), o);
  ASSERT_EQ(l.free.size(), 2u) << "the floor and the closet; the speckle is left out";
  const auto& floor = l.free[0];
  const auto& closet = l.free[1];
  // Along the cells' edges: the floor from x 0.05 to 8.0, y 0.05 to 5.95, less the unknown corner and the cut.
  const double cut = 0.5 * 2.0 * 2.0, unknown = 0.95 * 0.95;
  EXPECT_NEAR(model::polygon_area(floor.outline), 7.95 * 5.9 - unknown - cut, 0.3);
  EXPECT_LT(floor.outline.size(), 16u) << "straightened: the diagonal is one edge, not a staircase";
  ASSERT_EQ(floor.holes.size(), 1u);
  EXPECT_NEAR(model::polygon_area(floor.holes[0]), 1.0, 0.1);
  EXPECT_TRUE(closet.holes.empty());
  EXPECT_NEAR(model::polygon_area(closet.outline), (9.95 - 8.05) * 5.9, 1e-9);
  // As areas of a project, the lanes keep robot.radius from the pillar and from every wall.
  auto p = project::load_project(source_dir / "projects/t1-figure-eight-range.json").project;
  p.trajectories.clear();
  p.landmarks.clear();
  p.bounds = {0, 0, 10, 6};
  p.robot.radius = 0.3;
  for (size_t k = 0; k < l.free.size(); ++k)
    p.areas.push_back({.name = "floor " + std::to_string(k + 1), .outline = l.free[k].outline, .holes = l.free[k].holes});
  const auto lins = estimation::linearize_project(p);
  int on_floor = 0;
  for (const auto& lin : lins) {
    on_floor += lin.area == 0;
    for (const auto& x : lin.x) {
      const Eigen::Vector2d q = x.head<2>();
      ASSERT_FALSE(q.x() > 4.0 - 0.3 + 0.06 && q.x() < 5.0 + 0.3 - 0.06 && q.y() > 2.0 - 0.3 + 0.06 &&
                   q.y() < 3.0 + 0.3 - 0.06)
          << "a lane through the pillar's clearance at " << q.transpose();
      ASSERT_GT(std::min({q.x() - 0.05, q.y() - 0.05, 5.95 - q.y()}), 0.3 - 0.06);
    }
  }
  EXPECT_GT(on_floor, 20);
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
            f + ": the map needs a resolution in metres per cell, from 0.0001 to 100");
  EXPECT_EQ(message("image: map.pgm\nresolution: 0.05\norigin: [0, 0]\n"),
            f + ": line 3 (origin): expected [x, y, yaw], three numbers");
  EXPECT_EQ(message("image: map.pgm\nresolution: fine\n"),
            f + ": line 2 (resolution): expected a number, got \"fine\"");
  EXPECT_NE(
      message("image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n").find("missing.pgm: cannot read this image"),
      std::string::npos);
  EXPECT_EQ(message("image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: fancy\n"),
            f + ": mode must be trinary, scale or raw, got \"fancy\"");
  // Issue 34: the header must match the data, and hold pixels.
  const fs::path dir = fs::path(f).parent_path();
  std::ofstream(dir / "short.pgm") << "P5\n# a comment\n14000 14000\n255\n" << std::string(100, '\0');
  EXPECT_EQ(message("image: short.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"),
            (dir / "short.pgm").string() +
                ": the PNM header says 14000 x 14000 px (196000000 bytes) but the file holds 100: it is truncated; "
                "nothing was imported");
  std::ofstream(dir / "deep.pgm") << "P5\n2 2\n65535\n" << std::string(8, '\0');  // stb overflows on 16 bits
  EXPECT_NE(message("image: deep.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n").find("a 16-bit PNM (maximum 65535)"),
            std::string::npos);
  std::ofstream(dir / "empty.pgm") << "P5\n0 5\n255\n";
  EXPECT_NE(message("image: empty.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n")
                .find("0 x 5 px with maximum 255: not an image"),
            std::string::npos);
  ::unlink((dir / "fifo.pgm").c_str());
  ASSERT_EQ(::mkfifo((dir / "fifo.pgm").c_str(), 0600), 0);
  EXPECT_NE(message("image: fifo.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n").find("not a regular file"),
            std::string::npos)
      << "a FIFO is refused, not waited on";
}
