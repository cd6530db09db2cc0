#include "core/jobs/place_clock.hpp"

#include <algorithm>
#include <vector>

namespace waymark::jobs {

namespace {
int index(PlaceClock::Stage s) { return static_cast<int>(s); }
}  // namespace

double PlaceClock::estimate(int plan, Stage stage) const {
  const double known = measured_[plan][index(stage)];
  if (known >= 0.0) return known;
  const bool current = plan == plan_ && stage == stage_;
  const double elapsed = current ? now_ - stage_start_ : 0.0;
  if (stage == Stage::local_search && forecast_[plan] >= 0.0) return std::max(forecast_[plan], elapsed);
  // The local search's fraction counts three rounds, a third each, but a later round only retries the landmarks
  // near the changes of the one before: the first round is taken as 1 - later_rounds_share of its time.
  const double first = std::min(1.0, 3.0 * fraction_), later = std::clamp((3.0 * fraction_ - 1.0) / 2.0, 0.0, 1.0);
  const double done =
      stage == Stage::local_search ? (1.0 - later_rounds_share) * first + later_rounds_share * later : fraction_;
  const double own = current && done >= 0.05 && elapsed >= 0.3 ? elapsed / done : -1.0;
  double prior = -1.0;
  switch (stage) {
    case Stage::greedy:
      if (plan == 1) prior = estimate(0, Stage::greedy);  // the second plan redoes the first's work, near enough
      break;
    case Stage::removals:
    case Stage::local_search: {
      // The second plan's from the first's, scaled by their greedies; the first's from its greedy.
      // Where plan 0's local search has forecast itself but not ended, its forecast stands for its time.
      const double known0 = measured_[0][index(stage)];
      const double g = estimate(plan, Stage::greedy),
                   first = known0 >= 0.0 || stage != Stage::local_search ? known0 : forecast_[0];
      const double g0 = estimate(0, Stage::greedy);
      if (plan == 1 && first >= 0.0 && g0 > 0.0 && g >= 0.0)
        prior = first * g / g0;
      else if (g >= 0.0)
        prior = (stage == Stage::local_search ? local_search_share
                 : areas_                     ? removals_share_areas
                                              : removals_share) *
                g;
      break;
    }
    case Stage::pilot: {
      const double g = estimate(0, Stage::greedy), r = estimate(0, Stage::removals),
                   l = estimate(0, Stage::local_search);
      if (pilot_s_ >= 0.0)
        prior = pilot_s_;
      else if (g >= 0.0 && r >= 0.0 && l >= 0.0)
        prior = pilot_share * (g + r + l);
      break;
    }
  }
  if (own >= 0.0) return own;
  return prior >= 0.0 ? std::max(prior, elapsed) : -1.0;
}

void PlaceClock::report(int plan, Stage stage, double fraction, double now_s, base::Progress& out) {
  if (plan != plan_ || stage != stage_) {
    if (plan_ >= 0) measured_[plan_][index(stage_)] = now_s - stage_start_;
    stage_start_ = plan_ >= 0 ? now_s : 0.0;  // the first stage began with the job, before its first report
    plan_ = plan, stage_ = stage;
  }
  fraction_ = std::clamp(fraction, 0.0, 1.0);
  now_ = now_s;
  // What is left: the rest of this stage, then every stage after it.
  struct Step {
    int plan;
    Stage stage;
    double weight = 1.0;
  };
  // With a pilot (jobs::place): the first plan's greedy and removals, the pilot on that set, then either that
  // plan's local search or the second plan, as the pilot's looks so far weigh them.
  std::vector<Step> order{{0, Stage::greedy}, {0, Stage::removals}};
  if (two_plans_ || stage == Stage::pilot) order.push_back({0, Stage::pilot});
  order.push_back({0, Stage::local_search, two_plans_ ? 1.0 - second_weight_ : 1.0});
  if (two_plans_)
    order.insert(order.end(), {{1, Stage::greedy, second_weight_},
                               {1, Stage::removals, second_weight_},
                               {1, Stage::local_search, second_weight_}});
  double left = 0.0;
  bool after = false, known = true;
  for (const auto& s : order) {
    if (s.plan == plan && s.stage == stage) {
      const double total = estimate(plan, stage);
      known = known && total >= 0.0;
      left += std::max(0.0, total - (now_s - stage_start_));
      after = true;
    } else if (after) {
      const double total = estimate(s.plan, s.stage);
      known = known && total >= 0.0;
      left += s.weight * std::max(0.0, total);
    }
  }
  out.timed = true;
  out.left_s = known && after ? left : -1.0;
  out.fraction = out.left_s >= 0.0 && now_s + left > 0.0 ? now_s / (now_s + left) : -1.0;
}

}  // namespace waymark::jobs
