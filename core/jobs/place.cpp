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

// The whole job's progress: every report of either plan and of the pilot carries the job's fraction and time
// left (PlaceClock), not its stage's alone.
class JobProgress {
 public:
  JobProgress(const project::Project& p, const PlaceOptions& o)
      : user_(o.placement.progress),
        clock_(std::make_shared<PlaceClock>(!o.linearization_radius && pilot_expected(p), !p.areas.empty())),
        start_(std::chrono::steady_clock::now()) {}
  // The reports of plan k (0: the plain plan): the greedy's, then pruning's two passes as two stages.
  placement::GrowthFn plan(int k) const {
    if (!user_) return {};
    return [user = user_, clock = clock_, start = start_, k](const placement::Growth& g) {
      placement::Growth h = g;
      using S = PlaceClock::Stage;
      const bool pruning = g.stage == "pruning", removing = pruning && g.fraction < 0.5;
      const S stage = !pruning ? S::greedy : removing ? S::removals : S::local_search;
      const double f = !pruning ? g.fraction : removing ? 2.0 * g.fraction : 2.0 * g.fraction - 1.0;
      if (g.local_search_s >= 0.0) clock->local_search_forecast(k, g.local_search_s);
      if (k == 0 && g.analysis_step_s >= 0.0 && g.route_steps > 0)
        clock->pilot_forecast(static_cast<double>(montecarlo::pilot_episodes(g.route_steps) * g.route_steps),
                              g.analysis_step_s);
      clock->report(k, stage, f, since(start), h);
      user(h);
    };
  }
  // The pilot's batches, each saying whether its episodes so far find a radius: the weight of a second plan.
  std::function<void(double, bool)> pilot() {
    if (!user_) return {};
    return [this](double f, bool radius) {
      placement::Growth g{{"real-loop pilot", f, "measuring where the filter's updates stay linear"}, {}};
      if (f > 0.0) ++looks_, radii_ += radius;
      if (looks_ > 0) clock_->second_plan_weight(static_cast<double>(radii_) / looks_);
      clock_->report(0, PlaceClock::Stage::pilot, f, since(start_), g);
      user_(g);
    };
  }
  void second_plan(bool made) { clock_->second_plan_weight(made ? 1.0 : 0.0); }

 private:
  static double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }
  placement::GrowthFn user_;
  std::shared_ptr<PlaceClock> clock_;
  std::chrono::steady_clock::time_point start_;
  int looks_ = 0, radii_ = 0;  // the pilot's looks at its episodes so far, and those that found a radius
};

// The pilot of the real loop on the plain plan's set, where one applies; else the report says why none ran.
void run_pilot(const project::Project& p, placement::Planner& plain, const PlaceOptions& o, JobProgress& progress,
               RadiusReport& report) {
  if (p.trajectories.empty()) {
    report.note = "no pilot: the project has no drawn route (an area's truth is its missions in validate)";
    return;
  }
  project::Project pilot_plan = p;
  pilot_plan.landmarks = plain.landmarks();
  report.plain_landmarks = static_cast<int>(pilot_plan.landmarks.size()) - plain.fixed_count();
  const auto task = montecarlo::make_task(pilot_plan);
  if (!montecarlo::has_singular_rows(*task)) {
    report.applies = false;
    return;
  }
  const auto done = progress.pilot();
  if (done) done(0.0, true);
  report.pilot =
      montecarlo::measure_linearization_radius(task, o.pilot_seed, o.placement.threads, o.placement.cancel, done);
  report.radius = report.pilot->radius;
}

}  // namespace

PlacedPlan place(const project::Project& p, const PlaceOptions& o) {
  PlacedPlan out;
  JobProgress progress(p, o);
  placement::Options po = o.placement;
  po.progress = progress.plan(0);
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
  if (plain.found()) run_pilot(p, plain, o, progress, out.radius);
  if (out.radius.radius <= 0.0) {
    progress.second_plan(false);
    out.result = plain.finish();
    out.radius.plain_landmarks = out.result.placed_count;
    return out;
  }
  progress.second_plan(true);
  po.progress = progress.plan(1);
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
