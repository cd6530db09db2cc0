// Beyond 000: remove landmarks while the guarantee holds (least useful first), then move single
// landmarks so that further removals keep it. Never worse than the greedy alone: every change is
// accepted only when the whole set still passes.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <optional>

#include "core/placement/context.hpp"
#include "core/placement/search_forecast.hpp"

namespace waymark::placement {
namespace {

// How many (trajectory, step) pairs observe each landmark.
std::vector<long> usefulness(Context& ctx, std::span<const Eigen::Vector2d> set) {
  // Integer counts: their sum does not depend on the order the threads add them in.
  std::vector<std::atomic<long>> uses(set.size());
  ctx.parallel(static_cast<int>(ctx.trajectories.size()), [&](int k) {
    const auto r = estimation::apriori_covariances(ctx.trajectories[k].lin(), set, true);
    for (const auto& vis : r.visible)
      for (int i : vis) uses[i].fetch_add(1, std::memory_order_relaxed);
  });
  return {uses.begin(), uses.end()};
}

// Placed landmarks ordered least useful first (ties: later placed first).
std::vector<Eigen::Vector2d> by_usefulness(Context& ctx, std::span<const Eigen::Vector2d> set) {
  const auto uses = usefulness(ctx, set);
  std::vector<int> idx;
  for (int i = ctx.fixed_count; i < static_cast<int>(set.size()); ++i) idx.push_back(i);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](int a, int b) { return uses[a] != uses[b] ? uses[a] < uses[b] : a > b; });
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

int index_of(std::span<const Eigen::Vector2d> set, const Eigen::Vector2d& l) {
  for (size_t i = 0; i < set.size(); ++i)
    if (set[i] == l) return static_cast<int>(i);
  return -1;
}

// With landmark j removed from the stored set: (trajectory, step) of the first failure, or (-1, -1).
std::pair<int, int> first_failure_without(const Context& ctx, int j) {
  for (int k : ctx.may_fail({{j, -1}, nullptr})) {
    const auto o = ctx.trajectories[k].with_change({{j, -1}, nullptr});
    if (o.t_max < ctx.trajectories[k].T()) return {k, o.t_max + 1};
  }
  return {-1, -1};
}

// A removal made possible by a move: landmark j goes, and (unless i is -1) landmark i moves to `to`.
struct Move {
  int j = -1, i = -1;
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  Change change() const { return {{j, i}, i >= 0 ? &to : nullptr}; }
};

// Tries to make the stored set less landmark j valid by moving one other placed landmark near the
// failure. Every trial is incremental, from the stored states, and tries the failing trajectory first.
// Two bounds spare most trials, each one trial on one trajectory: a spot is tried for mover i only where
// the set less j plus the spot holds where the set less j fails, and the set less i plus the spot holds
// where the set less i fails (the spot has to fill both gaps; with the mover still in place, or j, a spot
// that fails is taken to fail without them). Where the guarantee is not monotone in the set, the bounds
// can only leave a removal untried, since every accepted move is a full trial.
// `without`: first_failure_without for the stored set, per landmark index, filled as asked (-2: not yet);
// valid until the set changes.
std::optional<Move> removal_by_move(Context& ctx, std::span<const Eigen::Vector2d> set, int j,
                                    std::vector<std::pair<int, int>>& without) {
  auto failure_without = [&](int m) {
    if (without[m].first == -2) without[m] = first_failure_without(ctx, m);
    return without[m];
  };
  const auto failing = failure_without(j);
  const int k = failing.first, t = failing.second;  // plain names: clang 14 captures no structured binding
  if (k < 0) return Move{j, -1, {}};
  if (t <= 0) return std::nullopt;
  const Eigen::Vector2d centre = ctx.trajectories[k].lin().x[t].head<2>();
  std::vector<int> movers;
  for (int i = ctx.fixed_count; i < static_cast<int>(set.size()); ++i)
    if (i != j && (set[i] - centre).norm() <= 2.0 * ctx.fov) movers.push_back(i);
  std::stable_sort(movers.begin(), movers.end(),
                   [&](int a, int b) { return (set[a] - centre).norm() < (set[b] - centre).norm(); });
  if (movers.size() > 3) movers.resize(3);
  // On surfaces the spots are the surface points, one per cell: larger cells keep their number near the grid's.
  const double h = ctx.fov / (ctx.constraints.on_surfaces() ? 3.0 : 4.0);
  std::map<std::pair<double, double>, bool> bound;  // spot -> the set less j plus the spot holds
  // The spots' spacing is to the set less i and j, and only its landmarks near the spots can be too near.
  std::vector<int> near;
  const double reach = ctx.fov + ctx.constraints.spacing();
  for (int m = 0; m < static_cast<int>(set.size()); ++m)
    if (m != j && (set[m] - centre).squaredNorm() <= reach * reach) near.push_back(m);
  for (int i : movers) {
    std::vector<Eigen::Vector2d> rest;
    for (int m : near)
      if (m != i) rest.push_back(set[m]);
    const std::vector<Eigen::Vector2d> spots = ctx.constraints.spots(centre, ctx.fov, h, rest);
    std::vector<Eigen::Vector2d> unknown;
    for (const auto& q : spots)
      if (!bound.count({q.x(), q.y()})) unknown.push_back(q);
    std::vector<char> holds(unknown.size(), 0);
    const TrajectoryEvaluator& failing = ctx.trajectories[k];
    ctx.parallel(static_cast<int>(unknown.size()), [&](int s) {
      holds[s] = failing.with_change({{j, -1}, &unknown[s]}).t_max == failing.T();
    });
    for (size_t s = 0; s < unknown.size(); ++s) bound[{unknown[s].x(), unknown[s].y()}] = holds[s] != 0;
    // The same bound for the mover's side: the set less i plus the spot must hold where the set less i fails.
    const auto [k_i, t_i] = failure_without(i);
    std::vector<Eigen::Vector2d> hopeful;
    for (const auto& q : spots)
      if (bound[{q.x(), q.y()}]) hopeful.push_back(q);
    if (k_i >= 0) {
      const TrajectoryEvaluator& bare = ctx.trajectories[k_i];
      std::vector<char> covers(hopeful.size(), 0);
      ctx.parallel(static_cast<int>(hopeful.size()), [&](int s) {
        covers[s] = bare.with_change({{i, -1}, &hopeful[s]}).t_max == bare.T();
      });
      std::vector<Eigen::Vector2d> both;
      for (size_t s = 0; s < hopeful.size(); ++s)
        if (covers[s]) both.push_back(hopeful[s]);
      hopeful = std::move(both);
    }
    std::vector<char> ok(hopeful.size(), 0);
    ctx.parallel(static_cast<int>(hopeful.size()), [&](int s) {
      ok[s] = ctx.holds_with_from({{j, i}, &hopeful[s]}, k);
    });
    for (size_t s = 0; s < hopeful.size(); ++s)
      if (ok[s]) return Move{j, i, hopeful[s]};
  }
  return std::nullopt;
}

}  // namespace

namespace {
using steady = std::chrono::steady_clock;
double since(steady::time_point t) { return std::chrono::duration<double>(steady::now() - t).count(); }
// Progress of both passes: the removal pass is the first half, the (at most three) local-search rounds the
// second; reported about every 1% of `n` so that the bar moves and the time left can be told.
size_t report_every(size_t n) { return std::max<size_t>(std::max<size_t>(n, 1) / 100, 1); }
void report_pruning(const Context& ctx, std::span<const Eigen::Vector2d> set, double fraction,
                    double local_search_s = -1.0) {
  ctx.report("pruning", set, std::clamp(fraction, 0.0, 0.999), local_search_s);
}
}  // namespace

void remove_landmarks(Context& ctx, std::vector<Eigen::Vector2d>& set) {
  const auto t0 = steady::now();
  ctx.reset_all(set);
  {
    std::int64_t steps = 0;
    for (const auto& tr : ctx.trajectories) steps += tr.T() + 1;
    ctx.analysis_step_s = since(t0) / static_cast<double>(std::max<std::int64_t>(steps, 1));
  }
  const auto order = by_usefulness(ctx, set);
  const size_t n = std::max<size_t>(order.size(), 1), every = report_every(n);
  auto report = [&](double fraction) { report_pruning(ctx, set, fraction); };
  // Removal pass: each trial from the stored states of the current set.
  size_t k = 0;
  for (const auto& l : order) {
    ctx.check_cancel();
    // Below one half, always: a half is the local search's (and jobs::place runs its pilot in between).
    if (k % every == 0) report(0.5 * static_cast<double>(k) / static_cast<double>(n));
    ++k;
    const int j = index_of(set, l);
    if (!ctx.holds_with({{j, -1}, nullptr})) continue;
    if (ctx.options.redundancy && !acceptable(ctx, without(set, l))) continue;
    ctx.apply({{j, -1}, nullptr}, set);
  }
  ctx.removal_seconds = std::chrono::duration<double>(steady::now() - t0).count();
}

void local_search(Context& ctx, std::vector<Eigen::Vector2d>& set, std::span<const Eigen::Vector2d> greedy_set) {
  const auto t1 = steady::now();
  const size_t every = report_every(set.size() - ctx.fixed_count);
  // The forecast of the whole search: the time so far and what its trials so far say is left.
  int first_left = 0, later_left = 0, analyses_left = 0;
  auto report = [&](double fraction) {
    const double left =
        ctx.forecast.left(static_cast<int>(set.size()) - ctx.fixed_count, first_left, later_left, analyses_left);
    report_pruning(ctx, set, fraction, left >= 0.0 ? since(t1) + left : -1.0);
  };
  // Local search: a removal made possible by moving one other landmark. The first round tries every
  // landmark, least useful first, and goes on from each success with the changed set (its states updated in
  // place, not recomputed). A later round tries again only the landmarks within reach of a change since
  // their last trial (twice the field of view, the movers' radius, plus the field of view): elsewhere the
  // states their trial reads are the ones it failed on (a heuristic: it only leaves removals untried, since
  // every accepted move is a full trial). A round without a success ends the search.
  std::vector<Eigen::Vector2d> changed_at;  // where landmarks went or left in the last round
  bool changed = true;
  for (int round = 0; changed && round < 3; ++round) {
    changed = false;
    const auto ordered = steady::now();
    const auto candidates = by_usefulness(ctx, set);
    ctx.forecast.analysis(since(ordered), static_cast<int>(set.size()) - ctx.fixed_count);
    // Which candidates this round tries: in the first, all; later, those near a change of the round before.
    std::vector<char> tried(candidates.size(), 1);
    if (round > 0)
      for (size_t c = 0; c < candidates.size(); ++c)
        tried[c] = std::any_of(changed_at.begin(), changed_at.end(),
                               [&](const Eigen::Vector2d& q) { return (q - candidates[c]).norm() <= 3.0 * ctx.fov; });
    int to_try = static_cast<int>(std::count(tried.begin(), tried.end(), 1));
    std::vector<Eigen::Vector2d> changes;
    std::vector<std::pair<int, int>> without(set.size(), {-2, -2});
    for (size_t c = 0; c < candidates.size(); ++c) {
      ctx.check_cancel();
      // Left: this round's candidates; after the first, the later rounds the moves so far call for; the analyses.
      first_left = round == 0 ? to_try : 0;
      later_left = round == 0 ? -1 : to_try;
      analyses_left = 1 + (round == 0 && changed ? 2 : round == 1 && changed ? 1 : 0);
      if (c % every == 0) report(0.5 + (round + static_cast<double>(c) / static_cast<double>(candidates.size())) / 6.0);
      to_try -= tried[c];
      const int j = index_of(set, candidates[c]);
      // Moved or removed by an earlier success of this round, or not near a change of the round before.
      if (j < ctx.fixed_count || !tried[c]) continue;
      const auto trial = steady::now();
      const auto move = removal_by_move(ctx, set, j, without);
      ctx.forecast.candidate(since(trial), move.has_value());
      if (!move || (ctx.options.redundancy && !acceptable(ctx, changed_set(set, move->change())))) continue;
      const Move m = *move;
      changes.push_back(set[m.j]);
      if (m.i >= 0) changes.push_back(set[m.i]), changes.push_back(m.to);
      ctx.apply(m.change(), set);
      without.assign(set.size(), {-2, -2});
      changed = true;
    }
    changed_at = std::move(changes);
  }
  // The incremental trials agree with a recursion from scratch to 1e-10; confirm with one, and keep
  // the greedy's set should a change have passed only within that tolerance.
  ctx.reset_all(set);
  if (ctx.first_failing() >= 0) {
    set.assign(greedy_set.begin(), greedy_set.end());
    ctx.reset_all(set);
  }
  ctx.local_search_seconds = std::chrono::duration<double>(steady::now() - t1).count();
}

void prune(Context& ctx, std::vector<Eigen::Vector2d>& set) {
  const std::vector<Eigen::Vector2d> greedy_set = set;
  remove_landmarks(ctx, set);
  local_search(ctx, set, greedy_set);
}

std::optional<Infeasibility> make_redundant(Context& ctx, std::vector<Eigen::Vector2d>& set) {
  const int cap = ctx.options.max_landmarks > 0 ? ctx.options.max_landmarks : 10'000;  // the project limit
  for (int round = 0; round < 4 * cap; ++round) {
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
    if (static_cast<int>(set.size()) - ctx.fixed_count > cap) {
      Infeasibility f;
      f.message = "redundancy needs more than the landmark cap of " + std::to_string(cap);
      return f;
    }
  }
  ctx.reset_all(set);
  return std::nullopt;
}

}  // namespace waymark::placement
