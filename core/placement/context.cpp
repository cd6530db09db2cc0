#include "core/placement/context.hpp"

#include "core/estimation/analysis.hpp"

namespace waymark::placement {

namespace {
int arena_threads(int requested) { return requested > 0 ? requested : tbb::task_arena::automatic; }
}  // namespace

Context::Context(const project::Project& p, const Options& o)
    : constraints(Constraints::of(p)), options(o), arena(arena_threads(o.threads)), fov(p.robot.fov) {
  project::Project target = p;
  if (o.p_min) target.p_min = *o.p_min;
  for (const auto& t : p.trajectories) names.push_back(t.name);
  for (auto& lin : estimation::linearize_project(target)) {
    for (double& d : lin.d_max) d *= o.target_scale;
    trajectories.emplace_back(std::move(lin));
  }
}

void Context::reset_all(std::span<const Eigen::Vector2d> set) {
  parallel(static_cast<int>(trajectories.size()), [&](int i) { trajectories[i].reset(set); });
}

int Context::first_failing() const {
  for (size_t k = 0; k < trajectories.size(); ++k)
    if (trajectories[k].t_max() < trajectories[k].T()) return static_cast<int>(k);
  return -1;
}

void Context::report(const std::string& stage, std::span<const Eigen::Vector2d> set, double fraction) const {
  if (!options.progress) return;
  std::string detail = std::to_string(set.size() - fixed_count) + " placed";
  for (const auto& tr : trajectories)
    detail += ", t_max " + std::to_string(tr.t_max()) + "/" + std::to_string(tr.T());
  options.progress({stage, fraction, detail, {set.begin(), set.end()}});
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
