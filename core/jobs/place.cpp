#include "core/jobs/place.hpp"

#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>

#include "core/jobs/place_clock.hpp"

namespace waymark::jobs {

namespace {

// Whether a pilot, and so likely a second plan, will follow the plain one: drawn routes, and a landmark row
// undefined straight overhead (montecarlo::has_singular_rows, from the profile before any plan exists).
bool pilot_expected(const project::Project& p) {
  return !p.trajectories.empty() && model::field_of_view(p.sensor, p.robot, p.default_dz()).exclude_inside;
}

}  // namespace

PlacedPlan place(const project::Project& p, const PlaceOptions& o) {
  PlacedPlan out;
  placement::Options po = o.placement;
  // Every report carries the whole job's fraction and time left (PlaceClock), not the stage's alone.
  const auto start = std::chrono::steady_clock::now();
  auto clock = std::make_shared<PlaceClock>(!o.linearization_radius && pilot_expected(p), !p.areas.empty());
  auto since_start = [start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const placement::GrowthFn user = po.progress;
  auto for_plan = [&](int plan) -> placement::GrowthFn {
    if (!user) return {};
    return [user, clock, since_start, plan](const placement::Growth& g) {
      placement::Growth h = g;
      using S = PlaceClock::Stage;
      const bool pruning = g.stage == "pruning", removing = pruning && g.fraction < 0.5;
      const S stage = !pruning ? S::greedy : removing ? S::removals : S::local_search;
      const double f = !pruning ? g.fraction : removing ? 2.0 * g.fraction : 2.0 * g.fraction - 1.0;
      clock->report(plan, stage, f, since_start(), h);
      user(h);
    };
  };
  po.progress = for_plan(0);
  if (o.linearization_radius) {
    po.linearization_radius = *o.linearization_radius;
    out.result = placement::place_landmarks(p, po);
    out.radius.radius = po.linearization_radius;
    out.radius.given = true;
    out.radius.plain_landmarks = out.result.placed_count;
    out.radius.plain_seconds = out.result.seconds;
    return out;
  }
  // The pilot runs on the plain plan after pruning's removal pass, before its local search (docs/model.md,
  // Linearization radius): the search is made only for the plan that is kept.
  po.linearization_radius = 0.0;
  placement::Planner plain(p, po);
  plain.remove_landmarks();
  out.radius.plain_seconds = plain.seconds();
  auto keep_plain = [&] {
    clock->second_plan_weight(0.0);
    out.result = plain.finish();
    out.radius.plain_landmarks = out.result.placed_count;
    return out;
  };
  if (!plain.found()) return keep_plain();
  if (p.trajectories.empty()) {
    out.radius.note = "no pilot: the project has no drawn route (an area's truth is its missions in validate)";
    return keep_plain();
  }

  project::Project pilot_plan = p;
  pilot_plan.landmarks = plain.landmarks();
  out.radius.plain_landmarks = static_cast<int>(pilot_plan.landmarks.size()) - plain.fixed_count();
  const auto task = montecarlo::make_task(pilot_plan);
  if (!montecarlo::has_singular_rows(*task)) {
    out.radius.applies = false;
    return keep_plain();
  }
  std::function<void(double, bool)> pilot_done;
  int looks = 0, radii = 0;  // the pilot's looks at its episodes so far, and those that found a radius
  if (user)
    pilot_done = [&](double f, bool radius) {
      placement::Growth g{{"real-loop pilot", f, "measuring where the filter's updates stay linear"}, {}};
      if (f > 0.0) ++looks, radii += radius;
      if (looks > 0) clock->second_plan_weight(static_cast<double>(radii) / looks);  // will the plan be made again?
      clock->report(0, PlaceClock::Stage::pilot, f, since_start(), g);
      user(g);
    };
  if (pilot_done) pilot_done(0.0, true);
  out.radius.pilot = montecarlo::measure_linearization_radius(task, o.pilot_seed, po.threads, po.cancel, pilot_done);
  out.radius.radius = out.radius.pilot->radius;
  if (out.radius.radius <= 0.0) return keep_plain();
  clock->second_plan_weight(1.0);
  po.progress = for_plan(1);

  po.linearization_radius = out.radius.radius;
  placement::Result again = placement::place_landmarks(p, po);
  const double seconds = out.radius.plain_seconds + out.radius.pilot->seconds + again.seconds;
  if (again.valid) {
    out.result = std::move(again);
  } else {
    // A narrow site may leave no room for landmarks that far from every route: keep 000's plan.
    char buf[160];
    std::snprintf(buf, sizeof buf, "no valid plan keeps landmarks %.2f m from the routes: 000's plain plan kept",
                  out.radius.radius);
    out.radius.note = buf;
    out.radius.radius = 0.0;
    out.result = plain.finish();
  }
  out.result.seconds = seconds;
  return out;
}

}  // namespace waymark::jobs
