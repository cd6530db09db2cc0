// Issue 34 point 3: the robots' files are read with limits on the work they cause. A LIF layout's
// edges and control points are bounded (and read in time linear in them: a chain of 60,000 edges and a
// NURBS of 10,000 control points, which took minutes, now take a moment), and a ROS map of scattered
// cells is refused at a stated cap instead of filling memory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/base/error.hpp"
#include "core/imports/floorplan_import.hpp"
#include "core/imports/lif_import.hpp"
#include "support/examples.hpp"

namespace waymark {
namespace {

using nlohmann::json;

json chain(int edges) {
  json nodes = json::array(), es = json::array();
  for (int i = 0; i <= edges; ++i)
    nodes.push_back({{"nodeId", "N" + std::to_string(i)}, {"nodePosition", {{"x", 0.5 * i}, {"y", 0.0}}}});
  for (int i = 0; i < edges; ++i)
    es.push_back({{"edgeId", "E" + std::to_string(i)},
                  {"startNodeId", "N" + std::to_string(i)},
                  {"endNodeId", "N" + std::to_string(i + 1)}});
  return {{"layouts", {{{"layoutId", "long"}, {"nodes", nodes}, {"edges", es}}}}};
}

std::string error_of(const json& j) {
  try {
    imports::read_lif(j, "big.lif.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "(imported)";
}

TEST(ImportLimits, ALongChainOfEdgesIsOneRoute) {
  const auto l = imports::read_lif(chain(60'000), "long.lif.json");
  ASSERT_EQ(l.trajectories.size(), 1u);
  EXPECT_EQ(l.trajectories[0].waypoints.size(), 60'001u);
  EXPECT_DOUBLE_EQ(l.trajectories[0].waypoints.back().p.x(), 30'000.0);
}

TEST(ImportLimits, MoreEdgesThanTheLimitAreRefused) {
  json j = chain(1);
  json& es = j["layouts"][0]["edges"];
  for (size_t i = 1; i <= imports::lif_max_edges; ++i)
    es.push_back({{"edgeId", "X" + std::to_string(i)}, {"startNodeId", "N0"}, {"endNodeId", "N1"}});
  EXPECT_EQ(error_of(j), "big.lif.json: /layouts/0/edges: 100001 edges: a layout import reads at most 100000");
}

json curve(size_t control_points) {
  json j = chain(1);
  json cps = json::array(), knots = {0.0, 0.0, 0.0};
  for (size_t i = 0; i < control_points; ++i)
    cps.push_back({{"x", 0.5 * i / (control_points - 1)}, {"y", i % 2 * 0.1}});
  for (size_t i = 1; i + 2 < control_points; ++i) knots.push_back(static_cast<double>(i) / (control_points - 2));
  for (int i = 0; i < 3; ++i) knots.push_back(1.0);
  j["layouts"][0]["edges"][0]["vehicleTypeEdgeProperties"] = {
      {{"vehicleTypeId", "agv"}, {"trajectory", {{"degree", 2}, {"knotVector", knots}, {"controlPoints", cps}}}}};
  return j;
}

TEST(ImportLimits, NurbsAreSampledInLinearTimeUpToTheirLimit) {
  const auto l = imports::read_lif(curve(imports::lif_max_control_points), "curve.lif.json");
  ASSERT_EQ(l.trajectories.size(), 1u);
  EXPECT_GT(l.trajectories[0].waypoints.size(), imports::lif_max_control_points);
  EXPECT_EQ(error_of(curve(imports::lif_max_control_points + 1)),
            "big.lif.json: /layouts/0/edges/0/vehicleTypeEdgeProperties/0/trajectory/controlPoints: 10001 control "
            "points: a trajectory may have 10000");
}

TEST(ImportLimits, AWeightThatOverflowsIsRefused) {
  json j = curve(3);
  j["layouts"][0]["edges"][0]["vehicleTypeEdgeProperties"][0]["trajectory"]["controlPoints"][1]["weight"] = 1e308;
  EXPECT_EQ(error_of(j),
            "big.lif.json: /layouts/0/edges/0/vehicleTypeEdgeProperties/0/trajectory/controlPoints: a weight too "
            "large to evaluate the curve with");
}

TEST(ImportLimits, AMapOfScatteredCellsIsRefusedAtItsCap) {
  // A 1000 x 1000 checkerboard: two million boundary edges, a 100 MiB project before the cap.
  const auto dir = test_support::scratch_file("import_limits", "x").parent_path();
  std::string pgm = "P5\n1000 1000\n255\n";
  for (int r = 0; r < 1000; ++r)
    for (int c = 0; c < 1000; ++c) pgm += static_cast<char>((r + c) % 2 ? 0 : 254);
  std::ofstream(dir / "checker.pgm", std::ios::binary) << pgm;
  std::ofstream(dir / "checker.yaml") << "image: checker.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  try {
    imports::import_floorplan(dir / "checker.yaml", {});
    ADD_FAILURE() << "imported";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "checker.yaml").string() +
                                              ": the map's occupied cells give more than 400000 boundary edges (a "
                                              "1000 x 1000 map of scattered cells",
                                          0),
              0u)
        << e.what();
  }
}

}  // namespace
}  // namespace waymark
