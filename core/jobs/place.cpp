#include "core/jobs/place.hpp"

#include <cstdio>

namespace waymark::jobs {

PlacedPlan place(const project::Project& p, const PlaceOptions& o) {
  PlacedPlan out;
  placement::Options po = o.placement;
  if (o.linearization_radius) {
    po.linearization_radius = *o.linearization_radius;
    out.result = placement::place_landmarks(p, po);
    out.radius.radius = po.linearization_radius;
    out.radius.given = true;
    out.radius.plain_landmarks = out.result.placed_count;
    out.radius.plain_seconds = out.result.seconds;
    return out;
  }
  po.linearization_radius = 0.0;
  out.result = placement::place_landmarks(p, po);
  out.radius.plain_landmarks = out.result.placed_count;
  out.radius.plain_seconds = out.result.seconds;
  if (!out.result.valid) return out;
  if (p.trajectories.empty()) {
    out.radius.note = "no pilot: the project has no drawn route (an area's truth is its missions in validate)";
    return out;
  }

  project::Project plain = p;
  plain.landmarks = out.result.landmarks;
  const auto task = montecarlo::make_task(plain);
  if (!montecarlo::has_singular_rows(*task)) {
    out.radius.applies = false;
    return out;
  }
  if (po.progress) po.progress({{"real-loop pilot", -1.0, "measuring where the filter's updates stay linear"}, {}});
  out.radius.pilot = montecarlo::measure_linearization_radius(task, o.pilot_seed, po.threads, po.cancel);
  out.radius.radius = out.radius.pilot->radius;
  if (out.radius.radius <= 0.0) return out;

  po.linearization_radius = out.radius.radius;
  const double first = out.result.seconds;
  placement::Result again = placement::place_landmarks(p, po);
  const double seconds = first + out.radius.pilot->seconds + again.seconds;
  if (again.valid) {
    out.result = std::move(again);
  } else {
    // A narrow site may leave no room for landmarks that far from every route: keep 000's plan.
    char buf[160];
    std::snprintf(buf, sizeof buf, "no valid plan keeps landmarks %.2f m from the routes: 000's plain plan kept",
                  out.radius.radius);
    out.radius.note = buf;
    out.radius.radius = 0.0;
  }
  out.result.seconds = seconds;
  return out;
}

}  // namespace waymark::jobs
