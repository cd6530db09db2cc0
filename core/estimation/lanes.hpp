#pragma once
// The virtual routes of a project's free-navigation areas (docs/model.md, Free navigation): each lane of an
// area's lattice as a straight route at the area's speed, named "AREA / heading H deg / lane K", and each of
// its turns as a route of three waypoints, named "AREA / turn H1 to H2 deg / K".
#include <string>
#include <vector>

#include "core/model/area.hpp"
#include "core/project/project.hpp"

namespace waymark::estimation {

struct LaneRoute {
  model::TrajectorySpec spec;  // a lane's two waypoints or a turn's three, the area's speed
  int area = 0;                // index into the project's areas
  bool turn = false;
};

// "pick floor / heading 45 deg / lane 12": K counts the lanes of one heading from 1, in lattice order.
std::string lane_name(const std::string& area, double heading_deg, int k);
// "pick floor / turn 0 to 90 deg / 4": K counts the turns between one pair of headings from 1, in lattice order.
std::string turn_name(const std::string& area, double from_deg, double to_deg, int k);

// What the robot keeps clear of and cannot drive through: the floor plan's occluding outlines.
model::Obstacles project_obstacles(const project::Project& p);

// Every area's lanes, then its turns, area by area, in lattice order.
std::vector<LaneRoute> area_lanes(const project::Project& p);

}  // namespace waymark::estimation
