// 000 Algorithm 1: each step adds the landmark that maximises t_max; when none raises it, the one
// that minimises a_{t_max+1}. Search within the field of view around x*_{t_max+1}: a grid, then
// Powell's BOBYQA from the best grid points (000 VI-B).
#include <nlopt.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/placement/context.hpp"

namespace waymark::placement {
namespace {

struct Candidate {
  Eigen::Vector2d l = Eigen::Vector2d::Zero();
  Outcome outcome;
  bool ok = false;
};

bool better(const Candidate& a, const Candidate& b) { return a.ok && (!b.ok || a.outcome.score() > b.outcome.score()); }

// BOBYQA's first points: `start` and a step of half the box along each axis either way (its initial
// interpolation set, for the initial step polish sets).
std::array<Eigen::Vector2d, 4> first_steps(const Eigen::Vector2d& start, double h) {
  const double r = 0.5 * h;
  return {Eigen::Vector2d(start.x() + r, start.y()), Eigen::Vector2d(start.x(), start.y() + r),
          Eigen::Vector2d(start.x() - r, start.y()), Eigen::Vector2d(start.x(), start.y() - r)};
}

// Powell's BOBYQA on the score inside the box of half-width h around `start`; on mounting surfaces, the
// surface's points within h instead (a landmark cannot leave its face). `known`: points already scored (the
// start's first steps), taken where BOBYQA asks for exactly that point.
Candidate polish(const Context& ctx, const TrajectoryEvaluator& tr, const Candidate& start, double h,
                 std::span<const Eigen::Vector2d> set, std::span<const Candidate> known) {
  Candidate best = start;
  if (ctx.constraints.on_surfaces()) {
    for (const auto& q : ctx.constraints.surface_near(start.l, h, set, 10)) {
      const Outcome o = tr.with_candidate(q);
      if (o.score() > best.outcome.score()) best = {q, o, true};
    }
    return best;
  }
  struct Data {
    const Context* ctx;
    const TrajectoryEvaluator* tr;
    std::span<const Eigen::Vector2d> set;
    const Candidate* start;
    std::span<const Candidate> known;
    Candidate* best;
  } data{&ctx, &tr, set, &start, known, &best};
  auto objective = [](unsigned, const double* x, double*, void* d) -> double {
    auto& D = *static_cast<Data*>(d);
    const Eigen::Vector2d l(x[0], x[1]);
    if (!D.ctx->constraints.admissible(l, D.set)) return -1.0;  // below every real score
    const Candidate* seen = l == D.start->l ? D.start : nullptr;
    for (const auto& c : D.known) seen = !seen && c.ok && c.l == l ? &c : seen;
    const Outcome o = seen ? seen->outcome : D.tr->with_candidate(l);
    if (o.score() > D.best->outcome.score()) *D.best = {l, o, true};
    return o.score();
  };
  nlopt::opt opt(nlopt::LN_BOBYQA, 2);
  opt.set_lower_bounds({start.l.x() - h, start.l.y() - h});
  opt.set_upper_bounds({start.l.x() + h, start.l.y() + h});
  opt.set_max_objective(objective, &data);
  opt.set_maxeval(30);
  opt.set_xtol_abs(1e-3);
  opt.set_initial_step(0.5 * h);
  std::vector<double> x{start.l.x(), start.l.y()};
  double f = 0.0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
    // roundoff or a flat score: the best point seen so far stands
  }
  return best;
}

// The best landmark for trajectory k, searched around x*_{t_max+1}.
Candidate search(Context& ctx, int k, std::span<const Eigen::Vector2d> all) {
  const TrajectoryEvaluator& tr = ctx.trajectories[k];
  const Eigen::Vector2d centre = tr.lin().x[tr.t_max() + 1].head<2>();
  const double h = ctx.fov / 5.0;
  // Every point tried lies within fov of the centre plus a polish box's diagonal (h sqrt 2).
  const std::vector<Eigen::Vector2d> near = ctx.constraints.spacing_neighbours(centre, ctx.fov + 2.0 * h, all);
  const std::span<const Eigen::Vector2d> set = near;
  const auto grid = ctx.constraints.spots(centre, ctx.fov, h, set);
  std::vector<Candidate> scored(grid.size());
  ctx.parallel(static_cast<int>(grid.size()), [&](int i) { scored[i] = {grid[i], tr.with_candidate(grid[i]), true}; });
  std::vector<int> order(scored.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return scored[a].outcome.score() > scored[b].outcome.score(); });
  const int starts = std::min<int>(3, static_cast<int>(order.size()));
  // The polishes' first steps are scored together: three chains of BOBYQA on two threads leave one idle.
  std::vector<Candidate> first(ctx.constraints.on_surfaces() ? 0 : 4 * starts);
  ctx.parallel(static_cast<int>(first.size()), [&](int i) {
    const Eigen::Vector2d l = first_steps(scored[order[i / 4]].l, h)[i % 4];
    if (ctx.constraints.admissible(l, set)) first[i] = {l, tr.with_candidate(l), true};
  });
  std::vector<Candidate> polished(starts);
  ctx.parallel(starts, [&](int i) {
    const std::span<const Candidate> known =
        first.empty() ? std::span<const Candidate>{} : std::span<const Candidate>(first).subspan(4 * i, 4);
    polished[i] = polish(ctx, tr, scored[order[i]], h, set, known);
  });
  Candidate best;
  for (const auto& c : polished)
    if (better(c, best)) best = c;
  return best;
}

Infeasibility infeasible(const Context& ctx, int k, double best_a, const std::string& why) {
  const auto& tr = ctx.trajectories[k];
  const int t = tr.t_max() + 1;
  Infeasibility f;
  f.trajectory = ctx.names[k];
  f.t = t;
  f.where = tr.lin().x[t].head<2>();
  f.d_max = tr.lin().d_max[t];
  f.best_a = best_a;
  char buf[320];
  const Outcome now = tr.outcome();
  if (now.need > 0 && now.seen_fail < now.need && best_a <= f.d_max)
    // The bound is met: what fails is the count in view.
    std::snprintf(buf, sizeof buf,
                  " at step %d (%.2f, %.2f): %d landmarks in view, min_visible %d asked (a = %.3f m is within d_max "
                  "%.3f m)",
                  t, f.where.x(), f.where.y(), now.seen_fail, now.need, best_a, f.d_max);
  else
    std::snprintf(buf, sizeof buf, " at step %d (%.2f, %.2f): d_max %.3f m asked, the best landmark reaches a = %.3f m",
                  t, f.where.x(), f.where.y(), f.d_max, best_a);
  f.message = "trajectory \"" + f.trajectory + "\": " + why + buf;
  return f;
}

}  // namespace

std::optional<Infeasibility> greedy(Context& ctx, std::vector<Eigen::Vector2d>& set) {
  ctx.reset_all(set);
  int stalled = 0;
  while (true) {
    ctx.check_cancel();
    int k = ctx.first_failing();
    if (k < 0) {
      // The incremental states agree with a recursion from scratch to 1e-10; confirm with one anyway.
      ctx.reset_all(set);
      k = ctx.first_failing();
      if (k < 0) return std::nullopt;
    }
    const auto& tr = ctx.trajectories[k];
    if (tr.t_max() < 0)
      return infeasible(ctx, k, tr.a(0), "the initial uncertainty Sigma_0 already exceeds d_max; no landmark helps");
    if (ctx.options.max_landmarks > 0 && static_cast<int>(set.size()) - ctx.fixed_count >= ctx.options.max_landmarks)
      return infeasible(ctx, k, tr.a(tr.t_max() + 1),
                        "the landmark cap of " + std::to_string(ctx.options.max_landmarks) + " was reached");
    const Candidate best = search(ctx, k, set);
    const int t_fail = tr.t_max() + 1;
    if (!best.ok) return infeasible(ctx, k, tr.a(t_fail), "no admissible mounting position within the field of view");
    const bool raised = best.outcome.t_max > tr.t_max();
    // With a min_visible, one more landmark in view at the failing step is progress too.
    const Outcome now = tr.outcome();
    const bool lowered =
        now.need > 0 ? best.outcome.score() > now.score() + 1e-9 : best.outcome.a_fail < tr.a(t_fail) * (1.0 - 1e-6);
    stalled = raised ? 0 : stalled + 1;
    if (!raised && (!lowered || stalled > 8))
      return infeasible(ctx, k, best.outcome.a_fail, "the guarantee cannot be reached here");
    set.push_back(best.l);
    ctx.add_all(best.l);
    double done = 0.0, total = 0.0;
    for (const auto& t : ctx.trajectories) done += std::max(t.t_max(), 0), total += t.T();
    ctx.report("placing", set, total > 0 ? done / total : 1.0);
  }
}

}  // namespace waymark::placement
