#include "core/placement/context.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iterator>

#include "core/estimation/analysis.hpp"

namespace waymark::placement {

namespace {
int arena_threads(int requested) { return requested > 0 ? requested : tbb::task_arena::automatic; }
}  // namespace

Context::Context(const project::Project& p, const Options& o)
    : constraints(Constraints::of(p)), options(o), arena(arena_threads(o.threads)), fov(p.robot.fov) {
  project::Project target = p;
  if (o.p_min) target.p_min = *o.p_min;
  std::vector<model::Trajectory> desired;
  auto lins = estimation::linearize_project(target, &desired);
  for (const auto& t : desired) names.push_back(t.name);  // the drawn routes', then the lanes'
  for (auto& lin : lins) {
    for (double& d : lin.d_max) d *= o.target_scale;
    lin.view.margin = o.install_tolerance;
    if (lin.view.exclude_inside) lin.view.r_min = std::max(lin.view.r_min, o.linearization_radius);
    fov = std::max(estimation::reach(lin), 1e-3);  // the default height's outer radius (all share it)
    if (lin.area < 0) route_steps += lin.T() + 1;
    trajectories.emplace_back(std::move(lin));
  }
  {
    std::vector<Eigen::Vector4d> boxes;
    for (const auto& tr : trajectories) boxes.push_back(tr.box());
    index = TrajectoryIndex(boxes);
  }
  {
    std::vector<Eigen::Vector2d> states;
    for (const auto& tr : trajectories)
      for (const auto& x : tr.lin().x) states.push_back(x.head<2>());
    // The linearizations share the project's occluders, indexed once.
    const auto* occluders = trajectories.empty() ? nullptr : trajectories.front().lin().occluders.get();
    constraints.add_surfaces(p, states, fov, occluders);
  }
  if (o.linearization_radius > 0.0) {
    std::vector<Eigen::Vector2d> states;
    bool singular = false;
    for (const auto& tr : trajectories) {
      singular = singular || tr.lin().view.exclude_inside;
      for (const auto& x : tr.lin().x) states.push_back(x.head<2>());
    }
    if (singular) {
      constraints.path = estimation::PointGrid(states, o.linearization_radius);
      constraints.path_clearance = o.linearization_radius;
    }
  }
}

void Context::note_stored() {
  stored_failing.clear();
  for (int k = 0; k < static_cast<int>(trajectories.size()); ++k)
    if (trajectories[k].t_max() < trajectories[k].T()) stored_failing.push_back(k);
}

void Context::reset_all(std::span<const Eigen::Vector2d> set) {
  parallel(static_cast<int>(trajectories.size()), [&](int i) { trajectories[i].reset(set); });
  stored.assign(set.begin(), set.end());
  note_stored();
}

void Context::add_all(const Eigen::Vector2d& l) {
  apply_all({{-1, -1}, &l}, true);
  stored.push_back(l);
  note_stored();
}

std::vector<int> Context::affected(const Change& change) const {
  std::vector<int> out;
  for (int j : change.removed)
    if (j >= 0) index.near(stored[j], out);
  if (change.added) index.near(*change.added, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> Context::may_fail(const Change& change) const {
  std::vector<int> out = affected(change), both;
  std::set_union(out.begin(), out.end(), stored_failing.begin(), stored_failing.end(), std::back_inserter(both));
  return both;
}

bool Context::holds_with(const Change& change) {
  // A trajectory the change cannot reach keeps its stored outcome.
  const std::vector<int> ks = may_fail(change);
  // Most trials fail: once one trajectory fails the others need not run (the answer is the same). They are
  // taken from the one that failed last, the likeliest to fail again; that order changes only the work.
  std::atomic<bool> failed{false};
  std::atomic<int> failing{likely_failing};
  const int n = static_cast<int>(ks.size());
  const int first = static_cast<int>(std::lower_bound(ks.begin(), ks.end(), likely_failing) - ks.begin());
  parallel(n, [&](int i) {
    if (failed.load(std::memory_order_relaxed)) return;
    const int k = ks[(first + i) % n];
    if (trajectories[k].with_change(change).t_max != trajectories[k].T()) {
      failing.store(k, std::memory_order_relaxed);
      failed.store(true, std::memory_order_relaxed);
    }
  });
  likely_failing = failing.load();
  return !failed.load();
}

bool Context::holds_with_from(const Change& change, int first) const {
  const std::vector<int> ks = may_fail(change);
  const int n = static_cast<int>(ks.size());
  const int start = static_cast<int>(std::lower_bound(ks.begin(), ks.end(), first) - ks.begin());
  for (int i = 0; i < n; ++i) {
    const auto& tr = trajectories[ks[(start + i) % n]];
    if (tr.with_change(change).t_max != tr.T()) return false;
  }
  return true;
}

void Context::apply_all(const Change& change, bool to_failure) {
  const std::vector<int> near = affected(change);
  parallel(static_cast<int>(trajectories.size()), [&](int i) {
    if (!std::binary_search(near.begin(), near.end(), i))
      trajectories[i].apply_far(change);
    else if (to_failure)
      trajectories[i].add_to_failure(*change.added);
    else
      trajectories[i].apply(change);
  });
}

void Context::apply(const Change& change, std::vector<Eigen::Vector2d>& set) {
  apply_all(change);
  set = changed_set(set, change);
  stored = set;
  note_stored();
}

int Context::first_failing() const {
  for (size_t k = 0; k < trajectories.size(); ++k)
    if (trajectories[k].t_max() < trajectories[k].T()) return static_cast<int>(k);
  return -1;
}

void Context::report(const std::string& stage, std::span<const Eigen::Vector2d> set, double fraction,
                     double local_search_s) const {
  if (!options.progress) return;
  long done = 0, total = 0;
  for (const auto& tr : trajectories) done += std::max(tr.t_max(), 0), total += tr.T();
  char covered[64];
  std::snprintf(covered, sizeof covered, ", %.1f%% of the routes covered", total > 0 ? 100.0 * done / total : 100.0);
  const std::string detail = std::to_string(set.size() - fixed_count) + " placed" + covered;
  options.progress({{stage, fraction, detail}, {set.begin(), set.end()}, local_search_s, analysis_step_s, route_steps});
}

bool acceptable(const Context& ctx, std::span<const Eigen::Vector2d> set) {
  if (!guarantee_holds(ctx.trajectories, set)) return false;
  if (!ctx.options.redundancy) return true;
  std::vector<Eigen::Vector2d> without;
  for (size_t j = 0; j < set.size(); ++j) {
    without.assign(set.begin(), set.end());
    without.erase(without.begin() + static_cast<long>(j));
    if (!guarantee_holds(ctx.trajectories, without)) return false;
  }
  return true;
}

}  // namespace waymark::placement
