#pragma once
// Why episodes leave d_max (validate --diagnose): the real loop instrumented at every step against the
// plan's own view of it. It separates the causes a long route can fail for: the filter going inconsistent
// (NEES), heading errors growing past the linearization, the robot losing every landmark from its true field
// of view while the plan counts some, and plans whose landmarks sit at the edge of the view.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/base/cancel.hpp"
#include "core/montecarlo/montecarlo.hpp"

namespace waymark::montecarlo {

struct TrajectoryDiagnosis {
  std::string name;
  int T = 0;
  std::int64_t episodes = 0;
  std::int64_t steps = 0;    // (episode, t) pairs recorded
  std::int64_t outside = 0;  // of them outside d_max
  // Shares of the outside steps (and, for comparison, of the inside ones):
  double outside_blind = 0.0;          // no landmark in the true field of view
  double outside_inconsistent = 0.0;   // NEES above the 99.9% quantile
  double outside_planned_blind = 0.0;  // blind although the plan counts a landmark at that step
  double inside_blind = 0.0;
  double inside_inconsistent = 0.0;
  double mean_nees_first_quarter = 0.0, mean_nees_last_quarter = 0.0;  // 3 for a consistent filter
  double rms_heading_inside_deg = 0.0, rms_heading_outside_deg = 0.0;
  std::int64_t exits = 0;             // inside -> outside transitions
  std::int64_t recovered = 0;         // exits after which the episode came back inside d_max
  double mean_excursion_steps = 0.0;  // length of an excursion, the unfinished ones counted to T
  // Of the plan, a priori: at each step, the slack of its best counted landmark, r_max - |l - x*_t|, the
  // deviation away from it the robot may have before it loses the last landmark it counts.
  double slack_median = 0.0;
  double steps_slack_below_d_max = 0.0;  // share of steps with a counted landmark whose slack is under d_max
  // Landmark updates by the landmark's true distance, in bins of range_bin m: how many, and how many of
  // them turned a consistent filter inconsistent.
  std::vector<std::int64_t> updates_by_range, breaks_by_range;
};

inline constexpr double range_bin = 0.05;  // m

struct Diagnosis {
  std::vector<TrajectoryDiagnosis> trajectories;
  std::int64_t episodes = 0;
  std::uint64_t seed = 1;
};

// Runs `episodes` episodes per trajectory with the run's seeds (the same episodes as validate's first ones).
// What a run has tallied so far: the share of its (episode, step) pairs, and the filter's updates and breaks by
// the landmark's range bin, summed over the episodes done.
struct RangeTally {
  double fraction = 0.0;
  std::vector<std::int64_t> updates, breaks;
};
// Adds updates and breaks by range bin to a running sum (bins past its end are appended).
inline void add_range_bins(std::vector<std::int64_t>& updates, std::vector<std::int64_t>& breaks,
                           const std::vector<std::int64_t>& more_updates, const std::vector<std::int64_t>& more_breaks) {
  if (more_updates.size() > updates.size()) updates.resize(more_updates.size(), 0), breaks.resize(more_updates.size(), 0);
  for (size_t b = 0; b < more_updates.size(); ++b) updates[b] += more_updates[b], breaks[b] += more_breaks[b];
}
// The most episode steps (episodes x every route's steps) one diagnosis drives: some minutes on two cores.
inline constexpr double max_diagnose_steps = 1e9;
// Throws waymark::Error, naming --diagnose and the most episodes that fit, when `episodes` would drive more.
void check_diagnose_work(const Task& task, std::int64_t episodes);
// `done` (may be empty) hears the tally so far, from the calling thread, about twenty times a trajectory.
Diagnosis diagnose(std::shared_ptr<const Task> task, std::int64_t episodes, std::uint64_t seed, int threads,
                   const base::CancelToken* cancel = nullptr,
                   const std::function<void(const RangeTally&)>& done = {});

}  // namespace waymark::montecarlo
