#pragma once
// What the placement stages share: the trajectories with their evaluators, the constraints, the
// options and the thread arena. Internal to core/placement.
#include <tbb/task_arena.h>

#include <optional>
#include <span>
#include <vector>

#include "core/base/parallel.hpp"
#include "core/placement/constraints.hpp"
#include "core/placement/evaluator.hpp"
#include "core/placement/placement.hpp"
#include "core/placement/search_forecast.hpp"
#include "core/placement/trajectory_index.hpp"

namespace waymark::placement {

struct Context {
  std::vector<TrajectoryEvaluator> trajectories;
  std::vector<std::string> names;  // of the trajectories
  Constraints constraints;
  const Options& options;
  tbb::task_arena arena;
  double fov = 2.0;
  int fixed_count = 0;
  double removal_seconds = 0.0, local_search_seconds = 0.0;  // prune's two stages, for Result
  SearchForecast forecast;                                   // the local search's time, as pruning measures it
  double analysis_step_s = -1.0;  // s per step of one analysis of the set (reset_all), as pruning timed it
  std::int64_t route_steps = 0;   // of the drawn routes (the lanes left out)
  int likely_failing = 0;         // the trajectory that failed holds_with's last trial (where the next one starts)
  TrajectoryIndex index;          // the trajectories' boxes
  // The stored set, as every trajectory holds it, and the trajectories where it fails (ascending).
  std::vector<Eigen::Vector2d> stored;
  std::vector<int> stored_failing;
  // The trajectories `change` can alter (ascending): those whose box holds a removed or added landmark.
  std::vector<int> affected(const Change& change) const;
  // The affected, and every other where the stored set fails: all that can fail with the change.
  std::vector<int> may_fail(const Change& change) const;

  Context(const project::Project& p, const Options& o);

  void reset_all(std::span<const Eigen::Vector2d> set);
  // The stored set plus l on every trajectory, each updated from the first step that can see l up to its new
  // first failure (TrajectoryEvaluator::add_to_failure: the greedy's next trials read no further).
  void add_all(const Eigen::Vector2d& l);
  // Whether the stored set with `change` keeps the guarantee on every trajectory (incremental).
  bool holds_with(const Change& change);
  // The same, one trajectory after the other from `first` (the one most likely to fail), stopping at the
  // first failure: for trials that run in parallel themselves.
  bool holds_with_from(const Change& change, int first) const;
  // The stored set with `change` made on every trajectory; `set` follows (the removed go, the added comes last).
  void apply(const Change& change, std::vector<Eigen::Vector2d>& set);
  // The first trajectory whose guarantee fails with the stored set, or -1.
  int first_failing() const;
  void note_stored();  // stored_failing after a change
  // On every trajectory; `stored` follows in the caller. `to_failure`: an addition, each updated up to its first
  // failure only.
  void apply_all(const Change& change, bool to_failure = false);
  // `local_search_s`: the local search's forecast of itself (Growth), negative where none is made.
  void report(const std::string& stage, std::span<const Eigen::Vector2d> set, double fraction,
              double local_search_s = -1.0) const;
  void check_cancel() const { base::check(options.cancel); }
  // Runs f(i) for i in [0, n) in the arena; f writes results by index, so they do not depend on threads.
  template <class F>
  void parallel(int n, const F& f) {
    base::parallel_for(arena, 0, n, [&](int i) {
      check_cancel();
      f(i);
    });
  }
};

// The greedy of 000 Algorithm 1 from `set` (fixed landmarks first). Returns the infeasibility, if any.
std::optional<Infeasibility> greedy(Context& ctx, std::vector<Eigen::Vector2d>& set);
// Removes placed landmarks (never the first ctx.fixed_count) while the guarantee holds, then moves
// single landmarks to allow further removals: remove_landmarks, then local_search.
void prune(Context& ctx, std::vector<Eigen::Vector2d>& set);
void remove_landmarks(Context& ctx, std::vector<Eigen::Vector2d>& set);
// Ends with a check from scratch; should a change have passed only within the incremental tolerance, the set
// goes back to `greedy_set`.
void local_search(Context& ctx, std::vector<Eigen::Vector2d>& set, std::span<const Eigen::Vector2d> greedy_set);
// Adds landmarks until the guarantee holds with any one landmark missing.
std::optional<Infeasibility> make_redundant(Context& ctx, std::vector<Eigen::Vector2d>& set);
// The comparison baselines of 000 VI-D; false when no valid set was found within the cap.
bool baseline(Context& ctx, Method method, std::vector<Eigen::Vector2d>& set);

// Whether the set satisfies what the options ask (guarantee, and redundancy when asked).
bool acceptable(const Context& ctx, std::span<const Eigen::Vector2d> set);

}  // namespace waymark::placement
