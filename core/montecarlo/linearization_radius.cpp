#include "core/montecarlo/linearization_radius.hpp"

#include <algorithm>
#include <chrono>

#include "core/montecarlo/diagnosis.hpp"
#include "core/montecarlo/episode.hpp"

namespace waymark::montecarlo {

bool has_singular_rows(const Task& task) {
  for (const auto& lin : task.trajectories)
    for (size_t j = 0; j < task.landmarks.size(); ++j)
      if (lin.view_at(task.dz.empty() ? lin.dz : task.dz[j]).exclude_inside) return true;
  return false;
}

namespace {

// The rule (docs/model.md, Linearization radius) on out.updates and out.breaks: the baseline rate of the outer
// half of the view, the threshold, and the radius: the outer edge of the farthest near bin that breaks the filter
// clearly more often. `z`: the intervals' normal quantile (95%; a guess from the episodes so far, tested again
// and again, asks for 99.9% so that a chance excess does not count).
void apply_rule(LinearizationRadius& out, double r_max, double z = 1.959963984540054) {
  // The baseline: the updates in the outer half of the view, where the measurement is as linear as it gets.
  const size_t half = static_cast<size_t>(0.5 * r_max / out.bin);
  std::int64_t far_updates = 0, far_breaks = 0;
  for (size_t b = half; b < out.updates.size(); ++b) far_updates += out.updates[b], far_breaks += out.breaks[b];
  out.baseline_rate = far_updates > 0 ? static_cast<double>(far_breaks) / static_cast<double>(far_updates) : 0.0;
  // Twice the baseline's own upper 95% bound: a near bin must break the filter clearly more often to count.
  out.threshold = 2.0 * wilson_interval(far_breaks, far_updates, z).hi;
  out.radius = 0.0;
  for (size_t b = 0; b < std::min(half, out.updates.size()); ++b)
    if (out.updates[b] > 0 && wilson_interval(out.breaks[b], out.updates[b], z).lo > out.threshold)
      out.radius = (static_cast<double>(b) + 1.0) * out.bin;
  std::int64_t near_updates = 0, near_breaks = 0;
  for (size_t b = 0; b < out.updates.size() && (static_cast<double>(b) + 0.5) * out.bin < out.radius; ++b)
    near_updates += out.updates[b], near_breaks += out.breaks[b];
  out.near_rate = near_updates > 0 ? static_cast<double>(near_breaks) / static_cast<double>(near_updates) : 0.0;
}

}  // namespace

std::int64_t pilot_episodes(std::int64_t steps, std::int64_t step_budget, std::int64_t min_episodes,
                            std::int64_t max_episodes) {
  return std::clamp((step_budget + steps - 1) / std::max<std::int64_t>(steps, 1), min_episodes, max_episodes);
}

LinearizationRadius measure_linearization_radius(std::shared_ptr<const Task> task, std::uint64_t seed, int threads,
                                                 const base::CancelToken* cancel,
                                                 const std::function<void(double, bool)>& done,
                                                 std::int64_t step_budget, std::int64_t min_episodes,
                                                 std::int64_t max_episodes) {
  LinearizationRadius out;
  out.bin = range_bin;
  if (!task || task->trajectories.empty() || task->landmarks.empty() || !has_singular_rows(*task)) return out;
  const auto start = std::chrono::steady_clock::now();
  std::int64_t steps = 0;
  double r_max = 0.0;
  for (const auto& lin : task->trajectories) steps += lin.T() + 1, r_max = std::max(r_max, lin.view.r_max);
  out.episodes = pilot_episodes(steps, step_budget, min_episodes, max_episodes);
  std::function<void(const RangeTally&)> partial;
  if (done)
    partial = [&](const RangeTally& t) {
      LinearizationRadius so_far;
      so_far.bin = out.bin;
      so_far.updates = t.updates, so_far.breaks = t.breaks;
      apply_rule(so_far, r_max, 3.290526731491926);
      done(t.fraction, so_far.radius > 0.0);
    };
  const Diagnosis d = diagnose(task, out.episodes, seed, threads, cancel, partial);
  for (const auto& t : d.trajectories) add_range_bins(out.updates, out.breaks, t.updates_by_range, t.breaks_by_range);
  apply_rule(out, r_max);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace waymark::montecarlo
