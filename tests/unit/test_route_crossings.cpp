// Imports checked against each other (issue 33 point 8): a route that crosses a wall or an occupied cell
// is flagged where it crosses, no marker is placed in occupied material, and a ROS map's walls around a
// room (an outer boundary with a boundary inside it) leave the room free and block sight out of it.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

#include "core/estimation/analysis.hpp"
#include "core/jobs/verdict.hpp"
#include "core/model/occluders.hpp"
#include "core/placement/constraints.hpp"
#include "core/project/project_file.hpp"
#include "core/scene/build.hpp"

namespace waymark {
namespace {

// A hall 20 m x 10 m, a route along y = 5, and a floor-plan layer of the given outlines.
project::Project hall_with(const std::string& layer, const nlohmann::json& outlines, bool surface_mounted = false) {
  auto j = nlohmann::json::parse(R"({"format": "waymark-project", "version": 2, "name": "hall",
    "bounds": [0, 0, 20, 10], "sensor": "range-bearing", "p_min": 0.99, "d_max": 0.5,
    "robot": {"fov": 3.0},
    "trajectories": [{"name": "aisle", "waypoints": [{"x": 1, "y": 5}, {"x": 19, "y": 5}]}],
    "landmarks": []})");
  j["floorplan"] = {{"path", "plan.dxf"},
                    {"layers", {{{"name", layer}, {"occludes", true}, {"height", "full"}, {"outlines", outlines}}}}};
  auto p = project::from_json(j, "hall.json").project;
  p.robot.surface_mounted = surface_mounted;
  return p;
}

TEST(RouteCrossings, AWallAcrossTheRouteIsFlaggedWhereItCrosses) {
  const auto p = hall_with("WALLS", {{{8, 0}, {8, 10}}});
  const auto a = estimation::analyze(p);
  const auto& c = a.trajectories[0].crossings;
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].at.x(), 8.0, 1e-9);
  EXPECT_NEAR(c[0].at.y(), 5.0, 0.05);
  const auto& x = a.trajectories[0].trajectory.x;
  EXPECT_LE(x[c[0].t].x(), 8.0);
  EXPECT_GE(x[c[0].t + 1].x(), 8.0);
  const auto w = estimation::route_occluder_warnings(p);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("route \"aisle\" (/trajectories/0) crosses layer \"WALLS\""), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("x 8.00"), std::string::npos) << w[0];
  // The verdict panel's row for the route says so, with where to look.
  const auto rows = jobs::verdict_rows(p, &a, nullptr);
  const auto row = std::find_if(rows.begin(), rows.end(), [](const auto& r) { return r.scope == "aisle"; });
  ASSERT_NE(row, rows.end());
  EXPECT_EQ(row->crossing.rfind("crosses WALLS at t " + std::to_string(c[0].t) + " (x 8.00, y 5.0", 0), 0u)
      << row->crossing;
  ASSERT_TRUE(row->crossing_at);
  EXPECT_NEAR(row->crossing_at->x(), 8.0, 1e-9);

  // On the canvas: a ring at the crossing and its label in the failures layer.
  auto in = scene::input_from_project(p, &a);
  scene::LayerSet layers = scene::LayerSet::none();
  layers.set(scene::LayerId::failures);
  scene::View v;
  v.width = 800, v.height = 400, v.px_per_m = 40, v.centre = {10, 5};
  const auto s = scene::build_scene(in, v, layers);
  bool ring = false, label = false;
  for (const auto& layer : s.layers)
    for (const auto& it : layer.items) {
      if (const auto* m = std::get_if<scene::Marker>(&it))
        ring |= m->shape == scene::MarkerShape::circle && (m->position - c[0].at).norm() < 1e-9;
      if (const auto* t = std::get_if<scene::Text>(&it)) label |= t->text.rfind("crosses WALLS at t ", 0) == 0;
    }
  EXPECT_TRUE(ring);
  EXPECT_TRUE(label);
}

TEST(RouteCrossings, ARouteBesideTheWallIsNotFlagged) {
  const auto p = hall_with("WALLS", {{{0, 7}, {20, 7}}});
  EXPECT_TRUE(estimation::analyze(p).trajectories[0].crossings.empty());
  EXPECT_TRUE(estimation::route_occluder_warnings(p).empty());
}

// A ROS map's walls around a room: the outer boundary and the room's boundary inside it, one layer.
nlohmann::json ring_walls() {
  return {{{0, 0}, {20, 0}, {20, 10}, {0, 10}, {0, 0}}, {{0.5, 0.5}, {19.5, 0.5}, {19.5, 9.5}, {0.5, 9.5}, {0.5, 0.5}}};
}

TEST(RouteCrossings, ARoomInsideWallsIsFreeAndItsWallsBlockSightOut) {
  const auto p = hall_with("occupied", ring_walls());
  const model::Occluders occ(p.floorplan->occluders());
  EXPECT_FALSE(occ.in_material({10, 5})) << "the room";
  EXPECT_TRUE(occ.in_material({0.25, 5})) << "the wall";
  EXPECT_FALSE(occ.in_material({25, 5})) << "outside";
  // From inside the room, a landmark outside is behind the wall (inside both boundaries is not inside the
  // wall, whose edges would otherwise be ignored).
  EXPECT_TRUE(occ.blocks({10, 5}, 0.0, {22, 5}, 0.0));
  EXPECT_FALSE(occ.blocks({10, 5}, 0.0, {15, 5}, 0.0));
  // The route inside the room crosses nothing.
  EXPECT_TRUE(estimation::analyze(p).trajectories[0].crossings.empty());
}

TEST(RouteCrossings, NoMarkerIsPlacedInOccupiedMaterial) {
  // A rack footprint beside the route, and the room's walls.
  auto p = hall_with("racks", {{{6, 6}, {14, 6}, {14, 8}, {6, 8}, {6, 6}}});
  const auto c = placement::Constraints::of(p);
  EXPECT_FALSE(c.mountable({10, 7}));
  EXPECT_NE(c.why_not({10, 7}).find("occupied area of the floor plan"), std::string::npos) << c.why_not({10, 7});
  EXPECT_TRUE(c.mountable({10, 9}));
  // A surface-mounted profile's candidates stand 2 cm in front of the faces; inside the rack nothing goes,
  // whichever method places (issue 45: the baselines put reflectors inside racks).
  const auto surface = placement::Constraints::of(hall_with("racks", {{{6, 6}, {14, 6}, {14, 8}, {6, 8}, {6, 6}}}, true));
  EXPECT_FALSE(surface.mountable({10, 7}));
  EXPECT_TRUE(surface.mountable({10, 8.02}));
  const auto room = placement::Constraints::of(hall_with("occupied", ring_walls()));
  EXPECT_TRUE(room.mountable({10, 7}));
  EXPECT_FALSE(room.mountable({0.25, 7}));
}

}  // namespace
}  // namespace waymark
