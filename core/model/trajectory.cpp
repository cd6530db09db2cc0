#include "core/model/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/error.hpp"
#include "core/model/route_plan.hpp"

namespace waymark::model {
namespace {

constexpr double min_segment = 1e-6;  // m; shorter segments are zero-length

// One step of the drive: it travels `distance` along `heading`, the heading the step starts with
// (docs/model.md's motion model moves along theta_{t-1}).
struct Move {
  double heading, distance;
};

// `count` moves; the j-th has heading + j turn.
struct Run {
  double heading = 0.0, turn = 0.0, distance = 0.0;
  long count = 0;
  bool dwell = false;
};

// The moves of a planned route, as runs, in driving order; returns the heading it ends with.
// A straight stretch is cut into equal steps no longer than a cruise step. An arc of m steps turns
// phi / m per step, and each step travels the chord of its m-th of the arc along the chord's own
// direction, so that every state lies on the arc exactly: the turn by half a step before the arc and
// after it does that. A turn on the spot is m steps without travel.
template <class Emit>
double walk(const RoutePlan& plan, const RobotProfile& profile, Emit&& emit) {
  const auto& v = plan.vertex;
  const double step = plan.speed * profile.dt;
  auto dwell = [&](size_t i, double h) {
    const long n = std::lround(plan.dwell[i] / profile.dt);
    if (n > 0) emit(Run{h, 0.0, 0.0, n, true});
    return n > 0;
  };
  double h = std::atan2(v[1].y() - v[0].y(), v[1].x() - v[0].x());
  dwell(0, h);
  for (size_t k = 0; k + 1 < v.size(); ++k) {
    const double length = (v[k + 1] - v[k]).norm() - plan.corner[k].tangent - plan.corner[k + 1].tangent;
    if (length > 1e-12) {
      const long n = steps_for(length, step);
      emit(Run{h, 0.0, length / static_cast<double>(n), n, false});
    }
    if (k + 2 == v.size()) {
      dwell(k + 1, h);
      break;
    }
    const Corner& c = plan.corner[k + 1];
    const long m = c.steps;
    const double per = c.turn / static_cast<double>(m);
    if (c.stop) {
      // After a dwell the turn takes steps of its own, so that the dwell's are still; else it begins in
      // the step that arrives.
      if (dwell(k + 1, h)) {
        if (c.turn != 0.0) emit(Run{h, per, 0.0, m, false});
      } else if (m > 1) {
        emit(Run{h + per, per, 0.0, m - 1, false});
      }
    } else if (c.radius > 0.0) {
      emit(Run{h + 0.5 * per, per, 2.0 * c.radius * std::sin(0.5 * std::abs(per)), m, false});
    }
    h += c.turn;
  }
  return h;
}

// Controls that drive the moves: u_k = (distance_k / dt, (heading_{k+1} - heading_k) / dt), the last
// turning to the final heading. A turn of more than the turn-rate limit in one step (where an arc's last
// half step meets a turn on the spot) is spread over added steps without travel.
Trajectory to_controls(const std::string& name, const Point& start, const std::vector<Move>& moves,
                       double final_heading, const RobotProfile& profile) {
  const double dt = profile.dt;
  const double turn_step = profile.max_turn_rate * dt;
  const double h0 = moves.empty() ? final_heading : moves.front().heading;
  std::vector<Control> u;
  u.reserve(moves.size() + 16);
  for (size_t k = 0; k < moves.size(); ++k) {
    const double next = k + 1 < moves.size() ? moves[k + 1].heading : final_heading;
    double turn = next - moves[k].heading;
    const long extra = steps_for(std::abs(turn), turn_step) - 1;
    const double per = turn / static_cast<double>(extra + 1);
    u.emplace_back(moves[k].distance / dt, per / dt);
    for (long j = 0; j < extra; ++j) u.emplace_back(0.0, per / dt);
  }
  return integrate_controls(name, State(start.x(), start.y(), h0), u, dt);
}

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
  StepBound b;
  // Beyond the limit, or with input the generator refuses anyway, a rough count says enough (and keeps
  // the step counts below within range of an integer).
  for (size_t i = 0; i < spec.waypoints.size(); ++i)
    b.dwell += spec.waypoints[i].dwell / profile.dt * (spec.closed && i == 0 ? 2.0 : 1.0);
  b.drive = route_length(spec) / (spec.cruise_speed.value_or(profile.cruise_speed) * profile.dt);
  if (!(b.total() <= max_trajectory_steps)) return b;
  try {
    check_spec(spec);
  } catch (const Error&) {
    return b;
  }
  const RoutePlan plan = plan_route(spec, profile);
  b = {};
  walk(plan, profile, [&](const Run& run) { (run.dwell ? b.dwell : b.drive) += static_cast<double>(run.count); });
  // A turn spread where an arc meets a turn on the spot (to_controls) adds at most one step per corner.
  b.drive += 2.0 * static_cast<double>(plan.corner.size());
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
  check_step_bound(spec, profile);
  const RoutePlan plan = plan_route(spec, profile);
  std::vector<Move> moves;
  const double final_heading = walk(plan, profile, [&](const Run& run) {
    for (long j = 0; j < run.count; ++j)
      moves.push_back({run.heading + static_cast<double>(j) * run.turn, run.distance});
  });
  Trajectory tr = to_controls(spec.name, plan.vertex.front(), moves, final_heading, profile);
  tr.max_deviation = plan.max_deviation();
  tr.tolerance = profile.path_tolerance;
  return tr;
}

}  // namespace waymark::model
