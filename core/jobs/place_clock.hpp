#pragma once
// The time left of a whole placement (jobs::place), not of its current stage alone: the plain plan's greedy and
// removals, the real-loop pilot on its set, then that plan's local search or the plan again with the pilot's
// radius. A stage that has run a while is
// timed by its own rate; one to come is estimated from those measured (docs/performance.md: the bar's time
// left). The fraction it reports is the whole job's: elapsed over elapsed plus left.
#include <array>

#include "core/base/progress.hpp"

namespace waymark::jobs {

class PlaceClock {
 public:
  // Pruning reports its removal pass as the first half of its fraction and the local search as the second: each
  // is a stage here.
  enum class Stage { greedy, removals, local_search, pilot };
  // `two_plans`: a pilot and a second plan are expected (drawn routes, a sensor with rows undefined straight
  // overhead, no radius given).
  // `areas`: the project has free-navigation areas, whose lanes overlap so that each removal trial runs many.
  explicit PlaceClock(bool two_plans, bool areas = false)
      : two_plans_(two_plans), areas_(areas), second_weight_(two_plans ? prior_second_plan : 0.0) {}
  // A report of plan 0 or 1 (the pilot: plan 0) at `now_s`, seconds since the job began, with the stage's own
  // fraction: sets out.fraction to the whole job's and out.left_s (negative while nothing can tell).
  void report(int plan, Stage stage, double fraction, double now_s, base::Progress& out);
  // What the pilot's episodes so far say: the share of its looks at them that found a radius, the weight the
  // second plan's time gets in the time left (a chance excess in a few looks weighs little).
  void second_plan_weight(double w) { second_weight_ = w; }
  // Plan 0 or 1's local search's forecast of its whole time (placement::Growth::local_search_s): once it is made,
  // it replaces the prior share and the search's own rate.
  void local_search_forecast(int plan, double s) { forecast_[plan] = s; }
  // The pilot's (episode, step) pairs and the seconds per step of the plan's a-priori analysis: from then on the
  // pilot is estimated as that many pairs, each pilot_pair_cost analysis steps, in place of its share of the plan.
  void pilot_forecast(double pairs, double analysis_step_s) { pilot_s_ = pairs * analysis_step_s * pilot_pair_cost; }
  // A pair of the real loop costs 1.0 to 2.6 steps of the a-priori analysis of the same plan on the shipped
  // sites (T1 and T4 1.0, the NAV350 racks 1.0, the warehouse 1.4, the centre 2.0-2.6): this, within 1.6 x of each.
  static constexpr double pilot_pair_cost = 1.6;

  // A stage whose own rate is not yet told (below 5% of it, or 0.3 s) is estimated: the removals and the local
  // search as these shares of their plan's greedy, the pilot as this share of the first plan. From the shipped
  // sites (docs/performance.md).
  // Before the pilot has looked at its episodes a second plan is as likely as not (the shipped sites: the centre
  // and the warehouse make one, the NAV350 racks do not).
  static constexpr double prior_second_plan = 0.5;
  // The local search's rounds after its first, as a share of its time (the NAV350 racks: 1.0 of 2.5 s).
  static constexpr double later_rounds_share = 0.4;
  static constexpr double removals_share = 0.3, removals_share_areas = 0.9, local_search_share = 0.4, pilot_share = 0.4;

 private:
  double estimate(int plan, Stage stage) const;  // total seconds of a stage, from what is known; < 0: unknown
  bool two_plans_, areas_;
  double second_weight_;
  std::array<double, 2> forecast_{-1.0, -1.0};
  double pilot_s_ = -1.0;
  static constexpr int stages = 4;
  std::array<std::array<double, stages>, 2> measured_{{{-1, -1, -1, -1}, {-1, -1, -1, -1}}};  // of ended stages, s
  int plan_ = -1;
  Stage stage_ = Stage::greedy;
  double stage_start_ = 0.0, fraction_ = 0.0, now_ = 0.0;
};

}  // namespace waymark::jobs
