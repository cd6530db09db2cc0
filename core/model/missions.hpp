#pragma once
// Random missions through a free-navigation area (docs/model.md, Free navigation, Missions): two points drawn
// uniformly from the drivable part at least min_mission_distance apart, joined by the shortest path on a grid
// of the drivable part, the path pulled straight where the straight line stays drivable. The real loop drives
// them; generate_trajectory rounds their corners at the robot's turn rate.
#include <cstdint>
#include <string>
#include <vector>

#include "core/model/area.hpp"
#include "core/model/trajectory.hpp"

namespace waymark::model {

inline constexpr double mission_cell = 0.25;           // m, the planning grid
// m between a mission's ends; in an area whose free cells' box has a diagonal under twice this, half that diagonal
inline constexpr double min_mission_distance = 10.0;
inline constexpr int mission_draws_per_mission = 200;  // draws of an end pair before the area is given up

// n missions named "AREA / mission K" (K from 1) at `speed`, drawn with the seed (and the area's index, so
// that two areas draw apart). Fewer when the drivable part has no two connected points that far apart.
std::vector<TrajectorySpec> random_missions(const Area& area, int area_index, const Obstacles& obstacles, double radius,
                                            double speed, int n, std::uint64_t seed);

}  // namespace waymark::model
