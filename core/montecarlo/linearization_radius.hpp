#pragma once
// The linearization radius, measured in the real loop (docs/model.md, Linearization radius). A bearing or
// planar-range row is undefined at r = 0, and near it the EKF's update, linearized at its own estimate, is
// far from the truth: passed a few centimetres away, a landmark turns a consistent filter inconsistent in
// one update, the heading error it leaves steers the robot out of the corridor, and there the robot loses
// every landmark and drifts blind. The radius is the distance below which the pilot's updates break the
// filter measurably more often than the updates in the outer half of the field of view do.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/base/cancel.hpp"
#include "core/montecarlo/montecarlo.hpp"

namespace waymark::montecarlo {

struct LinearizationRadius {
  double radius = 0.0;                        // m; 0 when no distance stands out (or no row is undefined at r = 0)
  std::int64_t episodes = 0;                  // per trajectory in the pilot
  double bin = 0.05;                          // m, the width of the distance bins
  std::vector<std::int64_t> updates, breaks;  // per bin: updates, and those that broke a consistent filter
  double baseline_rate = 0.0;                 // the break rate in the outer half of the field of view
  double threshold = 0.0;                     // a bin is too near when its rate's lower 95% bound exceeds this
  double near_rate = 0.0;                     // the break rate of the updates nearer than `radius`
  double seconds = 0.0;
};

// Whether any landmark of the task has a row undefined straight overhead (else the radius is 0 by definition).
bool has_singular_rows(const Task& task);

// The pilot's size: about this many (episode, step) pairs in all, between these episodes per trajectory.
inline constexpr std::int64_t pilot_step_budget = 3'000'000, pilot_min_episodes = 30, pilot_max_episodes = 500;

// The pilot's episodes per trajectory for routes of `steps` (episode, step) pairs per episode in all: about
// `step_budget` pairs, between `min_episodes` and `max_episodes` per trajectory.
std::int64_t pilot_episodes(std::int64_t steps, std::int64_t step_budget = pilot_step_budget,
                            std::int64_t min_episodes = pilot_min_episodes,
                            std::int64_t max_episodes = pilot_max_episodes);

// Runs the pilot: enough episodes per trajectory for about `step_budget` (episode, step) pairs in all,
// between `min_episodes` and `max_episodes`, seeded by `seed`.
// `done` (may be empty) hears, from the calling thread, the share of the pilot run and whether the episodes so
// far, by the same rule, find a radius (so that a front end can tell whether a second plan will follow).
LinearizationRadius measure_linearization_radius(std::shared_ptr<const Task> task, std::uint64_t seed, int threads,
                                                 const base::CancelToken* cancel = nullptr,
                                                 const std::function<void(double, bool)>& done = {},
                                                 std::int64_t step_budget = pilot_step_budget,
                                                 std::int64_t min_episodes = pilot_min_episodes,
                                                 std::int64_t max_episodes = pilot_max_episodes);

}  // namespace waymark::montecarlo
