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

// How far the driven corner passes from the drawn one, per metre of radius: the states of an arc of m steps
// are its chords' ends, so the waypoint's nearest driven point is the arc's middle when m is even, and the
// middle chord's midpoint, r cos(phi / 2m) from the centre, when m is odd.
double deviation_per_radius(double turn, long m) {
  const double half = 0.5 * std::abs(turn);
  return 1.0 / std::cos(half) - (m % 2 == 1 ? std::cos(half / static_cast<double>(m)) : 1.0);
}

}  // namespace

double RoutePlan::max_deviation() const {
  double worst = 0.0;
  for (const auto& c : corner) worst = std::max(worst, c.deviation);
  return worst;
}

long steps_for(double amount, double per_step) {
  const double n = std::ceil(amount / per_step - 1e-9);
  long m = n < 1.0 ? 1L : n < 1e15 ? static_cast<long>(n) : 1'000'000'000'000'000L;
  if (amount / static_cast<double>(m) > per_step) ++m;  // the slack above never passes the bound
  return m;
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
  const double step = plan.speed * profile.dt;
  const double r_spot = spot_radius_share * plan.speed / profile.max_turn_rate;
  const double tolerance = profile.path_tolerance;

  // Each corner's wish: the arc of ceil(|phi| / (max_turn_rate dt)) steps that are each a full cruise step
  // (its radius v dt / (2 sin(phi / 2m)) is v / max_turn_rate where the turn takes several steps), or the
  // smaller one that keeps the driven corner within the tolerance.
  std::vector<double> want(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    Corner& c = plan.corner[i];
    c.turn = wrap_angle(heading(plan.vertex[i], plan.vertex[i + 1]) - heading(plan.vertex[i - 1], plan.vertex[i]));
    c.steps = steps_for(std::abs(c.turn), profile.max_turn_rate * profile.dt);
    if (plan.dwell[i] > 0.0) {
      c.stop = true;
      continue;
    }
    if (std::abs(c.turn) < straight_turn) continue;
    const double per_step = std::abs(c.turn) / static_cast<double>(c.steps);
    const double r_full = step / (2.0 * std::sin(0.5 * per_step));
    const double r = std::min(r_full, tolerance / deviation_per_radius(c.turn, c.steps));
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
    c.deviation = r * deviation_per_radius(c.turn, c.steps);
  }
  return plan;
}

}  // namespace waymark::model
