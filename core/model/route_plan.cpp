#include "core/model/route_plan.hpp"

#include <algorithm>
#include <cmath>

#include "core/model/angles.hpp"
#include "core/model/trajectory.hpp"

namespace waymark::model {
namespace {

// Below a tenth of the cruise turn radius the arc is a crawl: a differential drive turns on the spot.
constexpr double spot_radius_share = 0.1;
constexpr double straight_turn = 1e-12;  // rad; a smaller deflection is driven straight through

double heading(const Point& from, const Point& to) {
  const Point d = to - from;
  return std::atan2(d.y(), d.x());
}

// The largest distance of an arc of radius r from the corner it rounds: r (1 / cos(phi / 2) - 1).
double corner_deviation(double r, double turn) { return r * (1.0 / std::cos(0.5 * std::abs(turn)) - 1.0); }

}  // namespace

double RoutePlan::max_deviation() const {
  double worst = 0.0;
  for (const auto& c : corner) worst = std::max(worst, c.deviation);
  return worst;
}

RoutePlan plan_route(const TrajectorySpec& spec, const RobotProfile& profile) {
  RoutePlan plan;
  for (const auto& w : spec.waypoints) {
    plan.vertex.push_back(w.p);
    plan.dwell.push_back(w.dwell);
  }
  if (spec.closed) {
    plan.vertex.push_back(spec.waypoints.front().p);
    plan.dwell.push_back(spec.waypoints.front().dwell);
  }
  const size_t n = plan.vertex.size();
  plan.corner.assign(n, Corner{});
  plan.speed = spec.cruise_speed.value_or(profile.cruise_speed);
  const double r_cruise = plan.speed / profile.max_turn_rate;  // the turn radius at the turn-rate limit
  const double r_spot = spot_radius_share * r_cruise;
  const double tolerance = profile.path_tolerance;

  // Each corner's wish: the cruise radius, or the radius that keeps the arc within the tolerance.
  std::vector<double> want(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    Corner& c = plan.corner[i];
    c.turn = wrap_angle(heading(plan.vertex[i], plan.vertex[i + 1]) - heading(plan.vertex[i - 1], plan.vertex[i]));
    if (plan.dwell[i] > 0.0) {
      c.stop = true;
      continue;
    }
    if (std::abs(c.turn) < straight_turn) continue;
    const double excess = 1.0 / std::cos(0.5 * std::abs(c.turn)) - 1.0;
    const double r = std::min(r_cruise, tolerance / excess);
    if (!(r >= r_spot)) {
      c.stop = true;
      continue;
    }
    want[i] = r * std::tan(0.5 * std::abs(c.turn));
  }
  // A segment shared by two arcs gives each what it asks while both fit, else at least half.
  auto cap = [&](size_t i, size_t other) {
    const double length = (plan.vertex[i] - plan.vertex[other]).norm();
    return want[other] > 0.0 ? std::max(0.5 * length, length - want[other]) : length;
  };
  for (size_t i = 1; i + 1 < n; ++i) {
    if (!(want[i] > 0.0)) continue;
    Corner& c = plan.corner[i];
    const double t = std::min({want[i], cap(i, i - 1), cap(i, i + 1)});
    const double r = t / std::tan(0.5 * std::abs(c.turn));
    if (!(r >= r_spot)) {  // squeezed between its neighbours into a crawl
      c.stop = true;
      continue;
    }
    c.tangent = t;
    c.radius = r;
    c.deviation = corner_deviation(r, c.turn);
  }
  return plan;
}

}  // namespace waymark::model
