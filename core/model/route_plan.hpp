#pragma once
// The driven geometry of a drawn route (docs/model.md, Trajectories): straight stretches along the
// waypoint polyline, joined inside each corner by an arc at the turn-rate limit, kept within the profile's
// path_tolerance of the corner; where even that is too sharp, and at every dwell, the robot stops on the
// waypoint and turns on the spot.
#include <vector>

#include "core/model/geometry.hpp"
#include "core/model/robot_profile.hpp"

namespace waymark::model {

struct TrajectorySpec;

struct Corner {
  double turn = 0.0;       // signed deflection at the waypoint, rad (wrapped, left positive)
  double tangent = 0.0;    // m of each adjacent segment the arc replaces; 0 on a stop
  double radius = 0.0;     // of the arc, m; 0 on a stop or a straight pass
  double deviation = 0.0;  // distance of the driven path (the arc's chords) from the drawn corner, m
  long steps = 0;          // of the arc or the turn on the spot: ceil(|turn| / (max_turn_rate dt))
  bool stop = false;       // the robot stops on the waypoint (a dwell, or a turn on the spot)
};

struct RoutePlan {
  std::vector<Point> vertex;     // the drawn polyline; a closed route repeats its first waypoint at the end
  std::vector<double> dwell;     // s at each vertex (a closed loop dwells at its start twice)
  std::vector<Corner> corner;    // one per vertex; the two ends have none
  double speed = 0.0;            // cruise speed, m/s
  double max_deviation() const;  // of the whole driven path from the drawn polyline, m
};

// The fewest steps of at most `per_step` each that cover `amount` (at least one; capped at 1e15).
long steps_for(double amount, double per_step);

// Throws nothing: the spec is checked by the caller (at least two waypoints, no zero-length segment).
RoutePlan plan_route(const TrajectorySpec& spec, const RobotProfile& profile);

}  // namespace waymark::model
