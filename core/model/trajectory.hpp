#pragma once
// Trajectories from waypoints: desired states x*_0..x*_T and controls u*_1..u*_T with
// x*_t = f(x*_{t-1}, u*_t, 0) exactly (docs/model.md), at a cruise speed and a bounded turn rate.
#include <optional>
#include <string>
#include <vector>

#include "core/model/geometry.hpp"
#include "core/model/motion.hpp"
#include "core/model/robot_profile.hpp"

namespace waymark::model {

struct Waypoint {
  Point p = Point::Zero();
  double dwell = 0.0;  // s the robot stops at this waypoint
  bool operator==(const Waypoint&) const = default;
};

struct TrajectorySpec {
  std::string name;
  std::vector<Waypoint> waypoints;
  bool closed = false;
  std::optional<double> cruise_speed;  // m/s; the profile's when empty
  bool operator==(const TrajectorySpec&) const = default;
};

struct Trajectory {
  std::string name;
  std::vector<State> x;    // x*_0 .. x*_T
  std::vector<Control> u;  // u[t] = u*_t for t = 1..T; u[0] is unused (zero)
  double length = 0.0;     // m driven
  // The largest distance of the driven path from the drawn polyline, and the profile's bound on it (m).
  double max_deviation = 0.0;
  double tolerance = 0.0;
  int T() const { return static_cast<int>(x.size()) - 1; }
};

// Hard limits on generated steps (bounded resources): per trajectory, and over all of a project's
// trajectories (about 250 km of routes at the reference profile; a large warehouse has 5 km).
inline constexpr int max_trajectory_steps = 2'000'000;
inline constexpr double max_project_steps = 5'000'000;

// An upper bound on the steps generate_trajectory makes, found without generating them: the drive
// along the route plan (arcs and turns on the spot included) and the dwells.
struct StepBound {
  double drive = 0.0;
  double dwell = 0.0;
  double total() const { return drive + dwell; }
};
StepBound step_bound(const TrajectorySpec& spec, const RobotProfile& profile);
// The length of the waypoint polyline, the closing segment of a closed route included.
double route_length(const TrajectorySpec& spec);

// Throws waymark::Error, saying which of length or dwell to change, when spec needs more than
// max_trajectory_steps.
void check_step_bound(const TrajectorySpec& spec, const RobotProfile& profile);
// Throws waymark::Error when all of them together need more than max_project_steps.
void check_project_steps(const std::vector<TrajectorySpec>& specs, const RobotProfile& profile);

// Generates the desired states by integrating the controls that drive the route plan (route_plan.hpp):
// straight along the drawn segments, corners rounded inside at |omega| <= max_turn_rate within
// path_tolerance of the drawing, stops on dwell waypoints and turns on the spot where a corner is sharper.
// Throws waymark::Error on fewer than two waypoints, a zero-length segment or non-finite input.
Trajectory generate_trajectory(const TrajectorySpec& spec, const RobotProfile& profile);

// A trajectory from given controls (x*_0 and u*_1..u*_T), integrated with the motion model.
Trajectory integrate_controls(std::string name, const State& x0, const std::vector<Control>& u1_to_T, double dt);

}  // namespace waymark::model
