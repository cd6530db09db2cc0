// The comparison baselines of 000 VI-D. Each starts with few landmarks and increases their number
// (or density) until the guarantee holds in the linearized system, under the same constraints.
#include <cmath>
#include <random>

#include "core/placement/context.hpp"

namespace waymark::placement {
namespace {

bool observable(const Context& ctx, const Eigen::Vector2d& l) {
  const double fov2 = ctx.fov * ctx.fov;
  for (const auto& tr : ctx.trajectories)
    for (const auto& x : tr.lin().x)
      if ((x.head<2>() - l).squaredNorm() <= fov2) return true;
  return false;
}

// Points equidistant along every trajectory, n in all, shared out by path length.
std::vector<Eigen::Vector2d> along_paths(const Context& ctx, int n) {
  std::vector<double> lengths;
  double total = 0.0;
  for (const auto& tr : ctx.trajectories) {
    double len = 0.0;
    for (int t = 1; t <= tr.T(); ++t) len += (tr.lin().x[t].head<2>() - tr.lin().x[t - 1].head<2>()).norm();
    lengths.push_back(len);
    total += len;
  }
  std::vector<Eigen::Vector2d> pts;
  for (size_t k = 0; k < ctx.trajectories.size(); ++k) {
    const int m = std::max(1, static_cast<int>(std::lround(n * lengths[k] / std::max(total, 1e-9))));
    const auto& x = ctx.trajectories[k].lin().x;
    const double spacing = lengths[k] / m;
    double next = 0.5 * spacing, s = 0.0;
    for (size_t t = 1; t < x.size() && static_cast<int>(pts.size()) < n; ++t) {
      const double step = (x[t].head<2>() - x[t - 1].head<2>()).norm();
      while (step > 0.0 && s + step >= next) {
        const double f = (next - s) / step;
        pts.push_back(x[t - 1].head<2>() + f * (x[t].head<2>() - x[t - 1].head<2>()));
        next += spacing;
      }
      s += step;
    }
  }
  return pts;
}

std::vector<Eigen::Vector2d> admissible_subset(const Context& ctx, std::span<const Eigen::Vector2d> fixed,
                                               const std::vector<Eigen::Vector2d>& pts) {
  std::vector<Eigen::Vector2d> set(fixed.begin(), fixed.end());
  for (const auto& q : pts)
    if (ctx.constraints.admissible(q, set)) set.push_back(q);
  return set;
}

}  // namespace

bool baseline(Context& ctx, Method method, std::vector<Eigen::Vector2d>& set) {
  const std::vector<Eigen::Vector2d> fixed(set.begin(), set.begin() + ctx.fixed_count);
  // The baselines grow denser until a set passes; without a cap of the user's they stop at 300.
  const int cap = ctx.options.max_landmarks > 0 ? ctx.options.max_landmarks : 300;
  const auto& b = ctx.constraints.bounds;
  auto done = [&](std::vector<Eigen::Vector2d> candidate) {
    ctx.check_cancel();
    if (static_cast<int>(candidate.size()) - ctx.fixed_count > cap) return false;
    if (!acceptable(ctx, candidate)) return false;
    set = std::move(candidate);
    return true;
  };
  switch (method) {
    case Method::on_trajectory:
      for (int n = 1; n <= cap; ++n)
        if (done(admissible_subset(ctx, fixed, along_paths(ctx, n)))) return true;
      return false;
    case Method::on_grid:
      // Cells of the hall, n x n, shrinking every iteration; only cells observable from some path.
      for (int n = 1; n <= 400; ++n) {
        const double w = (b[2] - b[0]) / n, hgt = (b[3] - b[1]) / n;
        std::vector<Eigen::Vector2d> pts;
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) {
            const Eigen::Vector2d c(b[0] + (i + 0.5) * w, b[1] + (j + 0.5) * hgt);
            if (observable(ctx, c)) pts.push_back(c);
          }
        if (static_cast<int>(pts.size()) > cap) return false;
        if (done(admissible_subset(ctx, fixed, pts))) return true;
      }
      return false;
    case Method::random: {
      std::mt19937_64 rng(ctx.options.seed);
      std::uniform_real_distribution<double> ux(b[0], b[2]), uy(b[1], b[3]);
      std::vector<Eigen::Vector2d> cur = fixed;
      for (int tries = 0; static_cast<int>(cur.size()) - ctx.fixed_count < cap && tries < 1'000'000; ++tries) {
        const Eigen::Vector2d q(ux(rng), uy(rng));
        if (!observable(ctx, q) || !ctx.constraints.admissible(q, cur)) continue;
        cur.push_back(q);
        if (done(cur)) return true;
      }
      return false;
    }
    case Method::greedy: break;
  }
  return false;
}

}  // namespace waymark::placement
