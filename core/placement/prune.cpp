// Beyond 000: remove landmarks while the guarantee holds (least useful first), then move single
// landmarks so that further removals keep it. Never worse than the greedy alone: every change is
// accepted only when the whole set still passes.
#include <algorithm>

#include "core/placement/context.hpp"

namespace waymark::placement {
namespace {

// How many (trajectory, step) pairs observe each landmark.
std::vector<long> usefulness(const Context& ctx, std::span<const Eigen::Vector2d> set) {
  std::vector<long> uses(set.size(), 0);
  for (const auto& tr : ctx.trajectories) {
    const auto r = estimation::apriori_covariances(tr.lin(), set, true);
    for (const auto& vis : r.visible)
      for (int i : vis) ++uses[i];
  }
  return uses;
}

// Placed landmarks ordered least useful first (ties: later placed first).
std::vector<Eigen::Vector2d> by_usefulness(const Context& ctx, std::span<const Eigen::Vector2d> set) {
  const auto uses = usefulness(ctx, set);
  std::vector<int> idx;
  for (int i = ctx.fixed_count; i < static_cast<int>(set.size()); ++i) idx.push_back(i);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return uses[a] != uses[b] ? uses[a] < uses[b] : a > b; });
  std::vector<Eigen::Vector2d> out;
  for (int i : idx) out.push_back(set[i]);
  return out;
}

std::vector<Eigen::Vector2d> without(std::span<const Eigen::Vector2d> set, const Eigen::Vector2d& l) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& q : set)
    if (q != l) out.push_back(q);
  return out;
}

// Where `set` fails first: (trajectory, step), or (-1, -1).
std::pair<int, int> first_failure(const Context& ctx, std::span<const Eigen::Vector2d> set) {
  for (size_t k = 0; k < ctx.trajectories.size(); ++k) {
    const auto o = ctx.trajectories[k].evaluate(set);
    if (o.t_max < ctx.trajectories[k].T()) return {static_cast<int>(k), o.t_max + 1};
  }
  return {-1, -1};
}

// Tries to make `trial` (one landmark short) valid by moving one placed landmark near the failure.
bool repair_by_move(Context& ctx, std::vector<Eigen::Vector2d>& trial) {
  const auto [k, t] = first_failure(ctx, trial);
  if (k < 0) return true;
  if (t <= 0) return false;
  const Eigen::Vector2d centre = ctx.trajectories[k].lin().x[t].head<2>();
  std::vector<int> movers;
  for (int i = ctx.fixed_count; i < static_cast<int>(trial.size()); ++i)
    if ((trial[i] - centre).norm() <= 2.0 * ctx.fov) movers.push_back(i);
  std::stable_sort(movers.begin(), movers.end(),
                   [&](int a, int b) { return (trial[a] - centre).norm() < (trial[b] - centre).norm(); });
  if (movers.size() > 3) movers.resize(3);
  const double h = ctx.fov / 4.0;
  for (int i : movers) {
    std::vector<Eigen::Vector2d> rest = trial;
    rest.erase(rest.begin() + i);
    std::vector<Eigen::Vector2d> spots;
    const int n = 4;
    for (int a = -n; a <= n; ++a)
      for (int b = -n; b <= n; ++b) {
        const Eigen::Vector2d q = centre + h * Eigen::Vector2d(a, b);
        if ((q - centre).norm() <= ctx.fov && ctx.constraints.admissible(q, rest)) spots.push_back(q);
      }
    std::vector<char> ok(spots.size(), 0);
    ctx.parallel(static_cast<int>(spots.size()), [&](int s) {
      std::vector<Eigen::Vector2d> moved = rest;
      moved.insert(moved.begin() + i, spots[s]);
      ok[s] = acceptable(ctx, moved);
    });
    for (size_t s = 0; s < spots.size(); ++s)
      if (ok[s]) {
        trial[i] = spots[s];
        return true;
      }
  }
  return false;
}

}  // namespace

void prune(Context& ctx, std::vector<Eigen::Vector2d>& set) {
  // Removal pass.
  for (const auto& l : by_usefulness(ctx, set)) {
    ctx.check_cancel();
    auto trial = without(set, l);
    if (acceptable(ctx, trial)) set = std::move(trial);
  }
  // Local search: a removal made possible by moving one other landmark.
  bool changed = true;
  for (int round = 0; changed && round < 3; ++round) {
    changed = false;
    for (const auto& l : by_usefulness(ctx, set)) {
      ctx.check_cancel();
      auto trial = without(set, l);
      if (trial.size() == set.size()) continue;
      if (repair_by_move(ctx, trial) && acceptable(ctx, trial)) {
        set = std::move(trial);
        changed = true;
        ctx.reset_all(set);
        ctx.report("pruning", set, -1.0);
        break;
      }
    }
  }
  ctx.reset_all(set);
}

std::optional<Infeasibility> make_redundant(Context& ctx, std::vector<Eigen::Vector2d>& set) {
  for (int round = 0; round < 4 * ctx.options.max_landmarks; ++round) {
    ctx.check_cancel();
    int weak = -1;
    for (size_t j = 0; j < set.size() && weak < 0; ++j)
      if (!guarantee_holds(ctx.trajectories, without(set, set[j]))) weak = static_cast<int>(j);
    if (weak < 0) return std::nullopt;
    // Cover for the weak landmark: place greedily as if it were missing, then put it back.
    const Eigen::Vector2d missing = set[weak];
    std::vector<Eigen::Vector2d> cover = without(set, missing);
    const int saved_fixed = ctx.fixed_count;
    ctx.fixed_count = static_cast<int>(cover.size());
    auto fail = greedy(ctx, cover);
    ctx.fixed_count = saved_fixed;
    if (fail) return fail;
    cover.insert(cover.begin() + weak, missing);
    set = std::move(cover);
    if (static_cast<int>(set.size()) - ctx.fixed_count > ctx.options.max_landmarks) {
      Infeasibility f;
      f.message = "redundancy needs more than the landmark cap of " + std::to_string(ctx.options.max_landmarks);
      return f;
    }
  }
  ctx.reset_all(set);
  return std::nullopt;
}

}  // namespace waymark::placement
