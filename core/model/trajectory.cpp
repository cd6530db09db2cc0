#include "core/model/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/error.hpp"
#include "core/model/angles.hpp"

namespace waymark::model {
namespace {

constexpr double min_segment = 1e-6;  // m; shorter segments are zero-length

struct Polyline {
  std::vector<Point> p;
  std::vector<double> s;  // arc length at each vertex
  double total() const { return s.back(); }

  Point at(double arc) const {
    arc = std::clamp(arc, 0.0, total());
    const auto it = std::upper_bound(s.begin(), s.end(), arc);
    const size_t i = std::min<size_t>(std::max<ptrdiff_t>(it - s.begin() - 1, 0), p.size() - 2);
    const double len = s[i + 1] - s[i];
    return p[i] + (p[i + 1] - p[i]) * ((arc - s[i]) / len);
  }

  // Arc length of the nearest point within [lo, hi].
  double project(const Point& q, double lo, double hi) const {
    double best_d = INFINITY, best_s = lo;
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      if (s[i + 1] < lo || s[i] > hi) continue;
      const Point ab = p[i + 1] - p[i];
      const double len = s[i + 1] - s[i];
      double t = std::clamp((q - p[i]).dot(ab) / (len * len), 0.0, 1.0);
      double arc = std::clamp(s[i] + t * len, lo, hi);
      const double d = (at(arc) - q).squaredNorm();
      if (d < best_d) best_d = d, best_s = arc;
    }
    return best_s;
  }
};

void check_spec(const TrajectorySpec& spec) {
  const std::string who = "trajectory \"" + spec.name + "\"";
  const auto& w = spec.waypoints;
  if (w.size() < 2) throw Error(who + ": needs at least two waypoints, has " + std::to_string(w.size()));
  for (size_t i = 0; i < w.size(); ++i) {
    if (!std::isfinite(w[i].p.x()) || !std::isfinite(w[i].p.y()))
      throw Error(who + ": waypoint " + std::to_string(i) + " is not finite");
    if (!std::isfinite(w[i].dwell) || w[i].dwell < 0.0)
      throw Error(who + ": waypoint " + std::to_string(i) + " has a negative or non-finite dwell time");
    if (i > 0 && (w[i].p - w[i - 1].p).norm() < min_segment)
      throw Error(who + ": waypoint " + std::to_string(i) + " repeats waypoint " + std::to_string(i - 1) +
                  " (zero-length segment)");
  }
  if (spec.closed && (w.front().p - w.back().p).norm() < min_segment)
    throw Error(who + ": the last waypoint repeats the first; a closed trajectory closes by itself");
  if (spec.cruise_speed && !(std::isfinite(*spec.cruise_speed) && *spec.cruise_speed > 0.0))
    throw Error(who + ": cruise_speed must be a positive number");
}

}  // namespace

double route_length(const TrajectorySpec& spec) {
  const auto& w = spec.waypoints;
  double total = 0.0;
  for (size_t i = 1; i < w.size(); ++i) total += (w[i].p - w[i - 1].p).norm();
  if (spec.closed && w.size() > 1) total += (w.front().p - w.back().p).norm();
  return total;
}

StepBound step_bound(const TrajectorySpec& spec, const RobotProfile& profile) {
  const double dt = profile.dt;
  const double step = spec.cruise_speed.value_or(profile.cruise_speed) * dt;
  StepBound b;
  // Four steps per cruise step of length covers slowing in corners; the 1000 the approach to the end.
  b.drive = 4.0 * route_length(spec) / step + 1000.0;
  // A closed loop stops at its first waypoint twice (leaving and arriving).
  for (size_t i = 0; i < spec.waypoints.size(); ++i)
    b.dwell += spec.waypoints[i].dwell / dt * (spec.closed && i == 0 ? 2.0 : 1.0);
  return b;
}

void check_step_bound(const TrajectorySpec& spec, const RobotProfile& profile) {
  const StepBound b = step_bound(spec, profile);
  if (!(b.total() > max_trajectory_steps)) return;
  char buf[320];
  if (b.dwell > b.drive)
    std::snprintf(buf, sizeof buf,
                  "its dwell times need %.3g steps at dt %g s, more than the %d a trajectory may have: shorten "
                  "the dwells (waypoints' \"dwell\") or lengthen robot.dt",
                  b.dwell, profile.dt, max_trajectory_steps);
  else
    std::snprintf(buf, sizeof buf,
                  "%.0f m of route needs %.3g steps at %g m/s and dt %g s, more than the %d a trajectory may "
                  "have: split it into shorter trajectories",
                  route_length(spec), b.drive, spec.cruise_speed.value_or(profile.cruise_speed), profile.dt,
                  max_trajectory_steps);
  throw Error("trajectory \"" + spec.name + "\": " + buf);
}

void check_project_steps(const std::vector<TrajectorySpec>& specs, const RobotProfile& profile) {
  double steps = 0.0;
  for (const auto& spec : specs) steps += step_bound(spec, profile).total();
  if (!(steps > max_project_steps)) return;
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "the trajectories need up to %.3g steps in all, more than the %.3g a project may have: split the "
                "site into several projects, or lengthen robot.dt",
                steps, max_project_steps);
  throw Error(buf);
}

Trajectory integrate_controls(std::string name, const State& x0, const std::vector<Control>& u1_to_T, double dt) {
  Trajectory tr;
  tr.name = std::move(name);
  tr.x.reserve(u1_to_T.size() + 1);
  tr.u.reserve(u1_to_T.size() + 1);
  tr.x.push_back(x0);
  tr.u.push_back(Control::Zero());
  for (const auto& u : u1_to_T) {
    tr.x.push_back(motion(tr.x.back(), u, dt));
    tr.u.push_back(u);
    tr.length += std::abs(u[0]) * dt;
  }
  return tr;
}

Trajectory generate_trajectory(const TrajectorySpec& spec, const RobotProfile& profile) {
  check_spec(spec);
  const double dt = profile.dt;
  const double v = spec.cruise_speed.value_or(profile.cruise_speed);
  const double omega_max = profile.max_turn_rate;
  const double step = v * dt;
  const double lookahead = std::max(profile.lookahead, 2.0 * step);

  Polyline line;
  for (const auto& w : spec.waypoints) line.p.push_back(w.p);
  if (spec.closed) line.p.push_back(spec.waypoints.front().p);
  line.s.assign(1, 0.0);
  for (size_t i = 1; i < line.p.size(); ++i) line.s.push_back(line.s.back() + (line.p[i] - line.p[i - 1]).norm());

  const Point start = line.p.front();
  const Point first_dir = line.p[1] - line.p[0];
  State x0(start.x(), start.y(), std::atan2(first_dir.y(), first_dir.x()));

  std::vector<Control> controls;
  const double total = line.total();
  // A follower that looks past the end from the start cuts the whole route (issue 19: a 40 m lookahead
  // made a 33 m path T = 0 and "guarantee holds").
  if (!(2.0 * lookahead < total)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the route is %.2f m long, not more than twice the lookahead of %.2f m", total,
                  lookahead);
    throw Error("trajectory \"" + spec.name + "\": " + buf + ", so the follower would cut it: shorten robot.lookahead");
  }
  check_step_bound(spec, profile);
  const double cap = step_bound(spec, profile).total();

  auto dwell = [&](double seconds) {
    const int n = static_cast<int>(std::lround(seconds / dt));
    for (int k = 0; k < n; ++k) controls.push_back(Control::Zero());
  };

  // Dwell stops in the order they are passed: waypoint index -> its arc length.
  std::vector<std::pair<double, double>> stops;  // (arc, seconds)
  for (size_t i = 0; i < spec.waypoints.size(); ++i)
    if (spec.waypoints[i].dwell > 0.0) stops.emplace_back(line.s[i], spec.waypoints[i].dwell);
  if (spec.closed && !spec.waypoints.empty() && spec.waypoints.front().dwell > 0.0)
    stops.emplace_back(total, spec.waypoints.front().dwell);  // a closed loop stops again where it started
  size_t next_stop = 0;

  State x = x0;
  double s = 0.0;
  const Point end = line.p.back();
  double prev_end_distance = INFINITY;
  while (true) {
    while (next_stop < stops.size() && s >= stops[next_stop].first - 0.5 * step &&
           stops[next_stop].first < total - 0.5 * step) {
      dwell(stops[next_stop].second);
      ++next_stop;
    }
    const double end_distance = (end - x.head<2>()).norm();
    if (s > total - lookahead && (end_distance <= 0.5 * step || end_distance > prev_end_distance)) break;
    prev_end_distance = s > total - lookahead ? end_distance : INFINITY;
    if (static_cast<double>(controls.size()) > cap)
      throw Error("trajectory \"" + spec.name +
                  "\": the follower cannot reach the end of the waypoints; "
                  "raise max_turn_rate or space the waypoints further apart");

    const Point target = line.at(s + lookahead);
    const Point d = target - x.head<2>();
    const double dist = d.norm();
    double omega = 0.0;
    if (dist > 1e-9) {
      const double alpha = wrap_angle(std::atan2(d.y(), d.x()) - x[2]);
      omega = std::clamp(v * 2.0 * std::sin(alpha) / dist, -omega_max, omega_max);  // pure pursuit curvature
    }
    const Control u(v, omega);
    controls.push_back(u);
    x = motion(x, u, dt);
    s = std::max(s, line.project(x.head<2>(), s - step, s + lookahead + 2.0 * step));
  }
  while (next_stop < stops.size()) dwell(stops[next_stop++].second);
  return integrate_controls(spec.name, x0, controls, dt);
}

}  // namespace waymark::model
