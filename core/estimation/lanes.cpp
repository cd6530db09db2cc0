#include "core/estimation/lanes.hpp"

#include <cstdio>

namespace waymark::estimation {

std::string lane_name(const std::string& area, double heading_deg, int k) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " / heading %g deg / lane %d", heading_deg, k);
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
    int heading = -1, k = 0;
    for (const auto& lane : model::lane_lattice(area, obstacles, p.robot.radius)) {
      if (lane.heading_index != heading) heading = lane.heading_index, k = 0;
      LaneRoute r;
      r.spec.name = lane_name(area.name, lane.heading_deg, ++k);
      r.spec.waypoints = {{lane.a, 0.0}, {lane.b, 0.0}};
      r.spec.cruise_speed = p.area_speed(i);
      r.area = static_cast<int>(i);
      r.lane = lane;
      out.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace waymark::estimation
