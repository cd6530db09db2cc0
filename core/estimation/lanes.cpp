#include "core/estimation/lanes.hpp"

#include <cstdio>
#include <map>

namespace waymark::estimation {

std::string lane_name(const std::string& area, double heading_deg, int k) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " / heading %g deg / lane %d", heading_deg, k);
  return area + buf;
}

std::string turn_name(const std::string& area, double from_deg, double to_deg, int k) {
  char buf[80];
  std::snprintf(buf, sizeof buf, " / turn %g to %g deg / %d", from_deg, to_deg, k);
  return area + buf;
}

model::Obstacles project_obstacles(const project::Project& p) {
  return p.floorplan ? model::obstacles_of(p.floorplan->occluders()) : model::Obstacles{};
}

std::vector<LaneRoute> area_lanes(const project::Project& p) {
  std::vector<LaneRoute> out;
  if (p.areas.empty()) return out;
  const model::Obstacles obstacles = project_obstacles(p);
  for (size_t i = 0; i < p.areas.size(); ++i) {
    const auto& area = p.areas[i];
    const model::Lattice lattice = model::lattice_with_turns(area, obstacles, p.robot.radius);
    auto route = [&](std::string name, std::vector<model::Waypoint> waypoints, bool turn) {
      LaneRoute r;
      r.spec.name = std::move(name);
      r.spec.waypoints = std::move(waypoints);
      r.spec.cruise_speed = p.area_speed(i);
      r.area = static_cast<int>(i);
      r.turn = turn;
      out.push_back(std::move(r));
    };
    int heading = -1, k = 0;
    for (const auto& lane : lattice.lanes) {
      if (lane.heading_index != heading) heading = lane.heading_index, k = 0;
      route(lane_name(area.name, lane.heading_deg, ++k), {{lane.a, 0.0}, {lane.b, 0.0}}, false);
    }
    std::map<std::pair<int, int>, int> turns;
    for (const auto& t : lattice.turns)
      route(turn_name(area.name, t.from_deg, t.to_deg, ++turns[{t.from_heading, t.to_heading}]),
            {{t.a, 0.0}, {t.c, 0.0}, {t.b, 0.0}}, true);
  }
  return out;
}

}  // namespace waymark::estimation
