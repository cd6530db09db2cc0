#include "core/montecarlo/montecarlo.hpp"

#include "core/base/parallel.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/estimation/analysis.hpp"
#include "core/montecarlo/episode.hpp"

namespace waymark::montecarlo {
namespace detail {

// Integer tallies only: their sums do not depend on the order the episodes finish in, which makes every
// number of the result bit-identical for any thread count and batch size.
struct Tally {
  std::vector<std::uint32_t> misses;
  std::int64_t inside = 0;
  std::int64_t inside_sq = 0;                         // sum over episodes of inside_k^2, for the interval over episodes
  std::int64_t linear = 0, linear_sq = 0, cross = 0;  // the linearized loop's counts (control variate)
  std::int64_t clean = 0;                             // episodes inside at every step
  std::int64_t diverged = 0;
  std::int64_t first_diverged = -1;
  double max_deviation = 0.0;  // over the episodes' steps (a maximum: the same in any order)
};

}  // namespace detail

struct RunMemo::Route {
  std::uint64_t key = 0;                     // the linearization, the route's index and the settings
  double reach = 0.0;                        // m beyond its view within which a landmark can have touched an episode
  double gamma = 1.0, widest_ellipse = 0.0;  // of its linear loop
  std::vector<std::shared_ptr<const detail::Tally>> after_batch;  // cumulative, one per batch
  std::vector<std::int64_t> batch_end;                            // the episodes after each batch
};

namespace {

using detail::Tally;
constexpr std::uint64_t fresh_stream = 1ull << 63;

// FNV-1a over raw bytes: a key of inputs, compared for equality only.
struct Hasher {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
  template <class M>
  void matrices(const std::vector<M>& v) {
    for (const auto& m : v) bytes(m.data(), sizeof(typename M::Scalar) * static_cast<std::size_t>(m.size()));
  }
};

std::uint64_t route_key(const Task& task, std::size_t i, const Settings& s, std::int64_t batch) {
  const auto& lin = task.trajectories[i];
  const auto& pr = lin.profile;
  Hasher h;
  // Not the episode count: batch b holds episodes b * batch .. in every run, so a longer run of the same
  // batches takes a shorter one's as they are (each batch's end is checked where it is reused).
  h.value(i), h.value(s.seed), h.value(s.control_variate), h.value(batch);
  h.value(lin.sensor), h.value(lin.c), h.value(lin.dz), h.value(pr.dt);
  h.value(pr.sigma_r), h.value(pr.sigma_b), h.value(pr.sigma_p), h.value(pr.sigma_psi), h.value(pr.marker_yaw);
  h.value(pr.paper_visibility), h.value(pr.p_detect), h.value(pr.min_visible), h.value(pr.sensor_height);
  h.value(lin.occluders ? lin.occluders->fingerprint() : std::uint64_t{0});
  h.value(lin.view.r_min), h.value(lin.view.r_max), h.value(lin.view.exclude_inside), h.value(lin.view.margin);
  h.matrices(lin.x), h.matrices(lin.u), h.matrices(lin.A), h.matrices(lin.B), h.matrices(lin.L);
  h.bytes(lin.d_max.data(), lin.d_max.size() * sizeof(double));
  h.bytes(lin.Q.data(), sizeof(double) * 4), h.bytes(lin.Sigma0.data(), sizeof(double) * 9);
  return h.h;
}

// A landmark as an episode sees it: position, height and field of view.
struct SeenLandmark {
  double x, y, dz, r_min, r_max;
  bool exclude_inside;
  bool operator==(const SeenLandmark&) const = default;
};

// The landmarks whose field of view comes within `slack` of the route's path, in index order: all an episode
// that never strayed farther than `slack` can have measured, in the order it measured them.
std::vector<SeenLandmark> landmarks_within(const Task& task, std::size_t i, double slack) {
  const auto& lin = task.trajectories[i];
  std::vector<Eigen::Vector2d> path;
  path.reserve(lin.x.size());
  for (const auto& x : lin.x) path.push_back(x.head<2>());
  std::vector<SeenLandmark> all;
  double widest = 0.0;
  for (std::size_t j = 0; j < task.landmarks.size(); ++j) {
    const double dz = task.dz.empty() ? lin.dz : task.dz[j];
    const auto v = lin.view_at(dz);
    all.push_back({task.landmarks[j].x(), task.landmarks[j].y(), dz, v.r_min, v.r_max, v.exclude_inside});
    widest = std::max(widest, v.r_max);
  }
  const estimation::PointGrid grid(path, std::max(widest + slack, 1e-3));
  std::vector<SeenLandmark> out;
  std::vector<int> near;
  for (std::size_t j = 0; j < all.size(); ++j) {
    grid.near(task.landmarks[j], near);
    const double reach = all[j].r_max + slack;
    for (int k : near)
      if ((path[k] - task.landmarks[j]).squaredNorm() <= reach * reach) {
        out.push_back(all[j]);
        break;
      }
  }
  return out;
}

void merge(Tally& into, const Tally& from) {
  for (size_t t = 0; t < into.misses.size(); ++t) into.misses[t] += from.misses[t];
  into.inside += from.inside;
  into.inside_sq += from.inside_sq;
  into.linear += from.linear;
  into.linear_sq += from.linear_sq;
  into.cross += from.cross;
  into.clean += from.clean;
  into.max_deviation = std::max(into.max_deviation, from.max_deviation);
  into.diverged += from.diverged;
  if (from.first_diverged >= 0 && (into.first_diverged < 0 || from.first_diverged < into.first_diverged))
    into.first_diverged = from.first_diverged;
}

std::vector<Tally> empty_tallies(const Task& task) {
  std::vector<Tally> v(task.trajectories.size());
  for (size_t i = 0; i < v.size(); ++i) v[i].misses.assign(task.trajectories[i].x.size(), 0);
  return v;
}

// The trajectories' estimates are independent (their episodes are seeded apart), so the variance of the
// pooled p_MC = sum w_i p_i, w_i = pairs_i / pairs, is sum w_i^2 se_i^2; with no spread anywhere, the
// Wilson interval of that many episodes all inside (or all outside).
// `plain`: from the plain estimates and their standard errors instead.
Interval overall_interval(const Result& r, double z, bool plain = false) {
  if (r.pairs <= 0) return {0.0, 1.0};
  double var = 0.0;
  for (const auto& t : r.trajectories) {
    const double w = static_cast<double>(t.pairs) / static_cast<double>(r.pairs);
    const double se = plain ? control_variate(t.sums()).plain_se : t.episode_se;
    var += w * w * se * se;
  }
  const double p = plain ? r.p_mc_plain : r.p_mc;
  if (var <= 0.0) {
    const std::int64_t runs = r.episodes_done * static_cast<std::int64_t>(r.trajectories.size());
    if (r.inside == r.pairs) return wilson_interval(runs, runs, z);
    if (r.inside == 0) return wilson_interval(0, runs, z);
    return {p, p};
  }
  const double half = z * std::sqrt(var);
  return {std::max(0.0, p - half), std::min(1.0, p + half)};
}

Result summarise(const Task& task, const std::vector<Tally>& tallies, const std::vector<double>& gamma,
                 std::int64_t done, std::int64_t total) {
  Result r;
  r.episodes_done = done;
  r.episodes_total = total;
  r.p_min = task.p_min;
  for (size_t i = 0; i < tallies.size(); ++i) {
    const auto& lin = task.trajectories[i];
    const Tally& ta = tallies[i];
    TrajectoryResult tr;
    tr.name = i < task.names.size() ? task.names[i] : std::string();
    tr.T = lin.T();
    tr.episodes = done;
    tr.pairs = done * (lin.T() + 1);
    tr.inside = ta.inside;
    tr.inside_sq = ta.inside_sq;
    tr.control_variate = !gamma.empty();
    tr.inside_linear = ta.linear;
    tr.inside_linear_sq = ta.linear_sq;
    tr.inside_cross = ta.cross;
    tr.gamma = gamma.empty() ? 1.0 : gamma[i];
    const ControlVariateEstimate cv = control_variate(tr.sums());
    tr.p_mc = cv.p;
    tr.p_mc_plain = cv.plain;
    tr.episode_se = cv.se;
    tr.beta = cv.beta;
    tr.variance_reduction = cv.variance_reduction;
    tr.interval = tr.interval_at(z95);
    tr.interval_plain = episode_interval(done, lin.T() + 1, ta.inside, ta.inside_sq, z95);
    tr.clean = ta.clean;
    tr.p_run = done > 0 ? static_cast<double>(ta.clean) / static_cast<double>(done) : 0.0;
    tr.p_run_interval = wilson_interval(ta.clean, done);
    tr.verdict = done > 0 ? verdict(tr.interval, task.p_min) : Verdict::undecided;
    tr.run_verdict = done > 0 ? verdict(tr.p_run_interval, task.p_min) : Verdict::undecided;
    tr.misses = ta.misses;
    tr.diverged = ta.diverged;
    tr.first_diverged = ta.first_diverged;
    if (done > 0) tr.worst = worst_stretch(tr.miss_share(), task.p_min, lin.x);
    r.pairs += tr.pairs;
    r.inside += tr.inside;
    r.diverged += tr.diverged;
    r.clean += tr.clean;
    r.trajectories.push_back(std::move(tr));
  }
  r.p_mc_plain = r.pairs > 0 ? static_cast<double>(r.inside) / static_cast<double>(r.pairs) : 0.0;
  double var = 0.0, var_plain = 0.0;
  for (const auto& t : r.trajectories) {
    const double w = r.pairs > 0 ? static_cast<double>(t.pairs) / static_cast<double>(r.pairs) : 0.0;
    r.p_mc += w * t.p_mc;
    const double se_plain = control_variate(t.sums()).plain_se;
    var += w * w * t.episode_se * t.episode_se;
    var_plain += w * w * se_plain * se_plain;
  }
  r.variance_reduction = var > 0.0 ? var_plain / var : 1.0;
  r.interval = overall_interval(r, z95);
  r.interval_plain = overall_interval(r, z95, true);
  const std::int64_t runs = done * static_cast<std::int64_t>(r.trajectories.size());
  r.p_run = runs > 0 ? static_cast<double>(r.clean) / static_cast<double>(runs) : 0.0;
  r.p_run_interval = wilson_interval(r.clean, runs);
  r.verdict = r.verdict_at(z95, Guarantee::steps);
  r.run_verdict = r.verdict_at(z95, Guarantee::run);
  return r;
}

}  // namespace

EpisodeSums TrajectoryResult::sums() const {
  EpisodeSums s;
  s.n = episodes;
  s.steps = T + 1;
  s.inside = inside;
  s.inside_sq = inside_sq;
  s.linear = inside_linear;
  s.linear_sq = inside_linear_sq;
  s.cross = inside_cross;
  s.gamma = gamma;
  s.has_linear = control_variate;
  return s;
}

std::vector<double> TrajectoryResult::miss_share() const {
  std::vector<double> s(misses.size(), 0.0);
  if (episodes > 0)
    for (size_t t = 0; t < misses.size(); ++t) s[t] = static_cast<double>(misses[t]) / static_cast<double>(episodes);
  return s;
}

project::MonteCarloSummary Result::summary() const {
  project::MonteCarloSummary m;
  m.p_mc = p_mc;
  m.interval = Eigen::Vector2d(interval.lo, interval.hi);
  m.episodes = episodes_done;
  m.p_run = p_run;
  m.p_run_interval = Eigen::Vector2d(p_run_interval.lo, p_run_interval.hi);
  m.verdict = decisive();
  m.run_guarantee = guarantee == Guarantee::run;
  return m;
}

Verdict Result::verdict_at(double z, Guarantee g) const {
  if (episodes_done <= 0 || trajectories.empty()) return Verdict::undecided;
  bool all_meet = true;
  for (const auto& t : trajectories) {
    const Verdict v = montecarlo::verdict(g == Guarantee::run ? t.p_run_interval_at(z) : t.interval_at(z), p_min);
    if (v == Verdict::fails) return Verdict::fails;
    all_meet = all_meet && v == Verdict::meets;
  }
  return all_meet ? Verdict::meets : Verdict::undecided;
}

bool Result::every_route_decided(double z, Guarantee g) const {
  if (episodes_done <= 0) return false;
  return std::all_of(trajectories.begin(), trajectories.end(), [&](const TrajectoryResult& t) {
    return montecarlo::verdict(g == Guarantee::run ? t.p_run_interval_at(z) : t.interval_at(z), p_min) !=
           Verdict::undecided;
  });
}

std::shared_ptr<const Task> make_task(const project::Project& p, const estimation::ProjectAnalysis& analysis) {
  auto task = std::make_shared<Task>();
  for (size_t i = 0; i < analysis.trajectories.size() && i < p.trajectories.size(); ++i) {
    if (!analysis.trajectories[i].broken.empty()) continue;
    task->trajectories.push_back(analysis.trajectories[i].lin);
    task->names.push_back(p.trajectories[i].name);
  }
  task->landmarks = p.landmark_positions();
  task->dz = p.landmark_dz();
  task->p_min = p.p_min;
  return task;
}

std::shared_ptr<const Task> make_task(const project::Project& p) {
  auto task = std::make_shared<Task>();
  // The drawn routes; an area's truth is its missions, not its lanes.
  for (auto& lin : estimation::linearize_project(p))
    if (lin.area < 0) task->trajectories.push_back(std::move(lin));
  for (const auto& spec : p.trajectories) task->names.push_back(spec.name);
  task->landmarks = p.landmark_positions();
  task->dz = p.landmark_dz();
  task->p_min = p.p_min;
  return task;
}

namespace {

// A run in batches (docs/model.md, Monte Carlo validation): the routes whose batches an earlier run's memo holds,
// the episode models of the others, then batch after batch of every route's episodes until the count, or with
// until_decided the verdict, is reached. Each batch's tallies go into the memo for the next run.
class BatchedRun {
 public:
  BatchedRun(std::shared_ptr<const Task> task_ptr, const Settings& settings, const base::CancelToken* cancel,
             const std::shared_ptr<const RunMemo>& reuse)
      : task_ptr_(std::move(task_ptr)), task_(*task_ptr_), settings_(settings), cancel_(cancel),
        start_(std::chrono::steady_clock::now()),
        threads_(settings.threads > 0 ? settings.threads : tbb::info::default_concurrency()),
        total_(settings.episodes),
        batch_(settings.batch > 0       ? settings.batch
               : settings.until_decided ? auto_batch
                                        : std::max<std::int64_t>(64, (total_ + 19) / 20)),
        arena_(threads_), keys_(task_.trajectories.size()), reused_(task_.trajectories.size()),
        models_(task_.trajectories.size()), made_(task_.trajectories.size(), 0),
        widest_(task_.trajectories.size(), 0.0), totals_(empty_tallies(task_)),
        after_batch_(task_.trajectories.size()) {
    find_reusable(reuse);
    make_models(0);
    linear_figures();
  }

  Result run(const BatchFn& on_batch) {
    for (std::int64_t k0 = 0, b = 0; k0 < total_; k0 += batch_, ++b) {
      base::check(cancel_);
      const std::int64_t k1 = std::min(total_, k0 + batch_);
      run_batch(static_cast<std::size_t>(b), k0, k1);
      if (k1 < total_ && settings_.until_decided) {
        Result so_far = summary(k1);
        const bool decided = settings_.every_route ? so_far.every_route_decided(z99, settings_.guarantee)
                                                   : so_far.verdict_at(z99, settings_.guarantee) != Verdict::undecided;
        if (decided) {
          so_far.episodes_total = k1;
          so_far.stopped_early = true;
          if (on_batch) on_batch(so_far);
          return so_far;
        }
        if (on_batch) on_batch(so_far);
        continue;
      }
      if (on_batch && k1 < total_) on_batch(summary(k1));
    }
    Result r = summary(total_);
    if (on_batch) on_batch(r);
    return r;
  }

 private:
  // A route whose inputs are those of the previous run takes its batches from the memo.
  void find_reusable(const std::shared_ptr<const RunMemo>& reuse) {
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      keys_[i] = route_key(task_, i, settings_, batch_);
      if (!reuse || !reuse->task || i >= reuse->routes.size() || !reuse->routes[i]) continue;
      const auto& old = reuse->routes[i];
      if (old->key != keys_[i] || !std::isfinite(old->reach)) continue;
      if (landmarks_within(task_, i, old->reach) == landmarks_within(*reuse->task, i, old->reach)) reused_[i] = old;
    }
    for (const auto& r : reused_) reused_count_ += r != nullptr;
  }

  // A batch is reused where the earlier run ended it where this one does (its last may have been cut short).
  bool cached(std::size_t i, std::size_t b) const {
    return reused_[i] && b < reused_[i]->after_batch.size() && b < reused_[i]->batch_end.size() &&
           reused_[i]->batch_end[b] == std::min(total_, static_cast<std::int64_t>(b + 1) * batch_);
  }

  // The episode models of the routes batch b runs that have none yet.
  void make_models(std::size_t b) {
    std::vector<std::size_t> need;
    for (std::size_t i = 0; i < models_.size(); ++i)
      if (!made_[i] && !cached(i, b)) need.push_back(i);
    base::parallel_for(arena_, std::size_t{0}, need.size(), [&](std::size_t n) {
      base::check(cancel_);  // a site's 30 routes take a while: an edit's cancel is not kept waiting
      const std::size_t i = need[n];
      models_[i] = make_episode_model(task_.trajectories[i], task_.landmarks, task_.dz, settings_.control_variate);
      made_[i] = 1;
    });
  }

  // A reused route brings its linear loop's figures; the others have them from their models.
  void linear_figures() {
    for (std::size_t i = 0; i < models_.size(); ++i) {
      const bool from_memo = !made_[i] && reused_[i];
      if (settings_.control_variate) gamma_.push_back(from_memo ? reused_[i]->gamma : models_[i].linear.gamma);
      widest_[i] = from_memo ? reused_[i]->widest_ellipse : models_[i].linear.widest_ellipse;
    }
  }

  // Episodes k0..k1-1 of every route the memo does not hold, into the totals; then every route's totals after it.
  void run_batch(std::size_t b, std::int64_t k0, std::int64_t k1) {
    const std::int64_t per_traj = k1 - k0;
    make_models(b);
    std::vector<std::int64_t> active;
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(task_.trajectories.size()); ++i)
      if (!cached(static_cast<std::size_t>(i), b)) active.push_back(i);
    const std::int64_t n_active = static_cast<std::int64_t>(active.size());
    // Every batch runs every trajectory; a trajectory's episodes are neighbours, so a thread keeps its path data in
    // cache.
    tbb::enumerable_thread_specific<std::vector<Tally>> local([&] { return empty_tallies(task_); });
    base::parallel_chunks(arena_, std::int64_t{0}, per_traj * n_active, std::int64_t{1},
                          [&](const tbb::blocked_range<std::int64_t>& range) {
                            auto& mine = local.local();
                            for (std::int64_t i = range.begin(); i != range.end(); ++i)
                              run_one(active[i / per_traj], k0 + i % per_traj, mine);
                          });
    for (const auto& v : local)
      for (std::int64_t i : active) merge(totals_[i], v[i]);
    for (std::size_t i = 0; i < totals_.size(); ++i) {
      if (cached(i, b)) totals_[i] = *reused_[i]->after_batch[b];
      after_batch_[i].push_back(std::make_shared<const Tally>(totals_[i]));
    }
    batch_ends_.push_back(k1);
  }

  // Episode k of trajectory `traj`, its seeds fixed by (seed, traj, k) so that no thread count changes it.
  void run_one(std::int64_t traj, std::int64_t k, std::vector<Tally>& mine) const {
    Rng rng(settings_.seed, static_cast<std::uint64_t>(traj), static_cast<std::uint64_t>(k));
    // The linear loop's own draws come from a stream of their own, so the real loop's draws are the same with and
    // without the control variate.
    Rng fresh(settings_.seed, static_cast<std::uint64_t>(traj) | fresh_stream, static_cast<std::uint64_t>(k));
    Tally& ta = mine[traj];
    const EpisodeOutcome o = run_episode(models_[traj], rng, ta.misses, cancel_, nullptr, &fresh);
    ta.inside += o.inside;
    ta.inside_sq += static_cast<std::int64_t>(o.inside) * o.inside;
    ta.linear += o.inside_linear;
    ta.linear_sq += static_cast<std::int64_t>(o.inside_linear) * o.inside_linear;
    ta.cross += static_cast<std::int64_t>(o.inside) * o.inside_linear;
    if (o.inside == static_cast<std::int64_t>(ta.misses.size())) ++ta.clean;
    ta.max_deviation = std::max(ta.max_deviation, o.max_deviation);
    if (o.diverged_at >= 0) {
      ++ta.diverged;
      if (ta.first_diverged < 0 || k < ta.first_diverged) ta.first_diverged = k;
    }
  }

  // The result after `done` episodes per route, with the memo of every batch so far.
  Result summary(std::int64_t done) const {
    Result r = summarise(task_, totals_, gamma_, done, total_);
    r.guarantee = settings_.guarantee;
    r.threads = threads_;
    r.reused_trajectories = reused_count_;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    auto memo = std::make_shared<RunMemo>();
    memo->task = task_ptr_;
    for (std::size_t i = 0; i < after_batch_.size(); ++i) {
      auto route = std::make_shared<RunMemo::Route>();
      route->key = keys_[i];
      route->reach = std::max(totals_[i].max_deviation, widest_[i]) + 1e-6;
      route->gamma = settings_.control_variate ? gamma_[i] : 1.0;
      route->widest_ellipse = widest_[i];
      route->after_batch = after_batch_[i];
      route->batch_end = batch_ends_;
      memo->routes.push_back(std::move(route));
    }
    r.memo = std::move(memo);
    return r;
  }

  std::shared_ptr<const Task> task_ptr_;
  const Task& task_;
  const Settings& settings_;
  const base::CancelToken* cancel_;
  const std::chrono::steady_clock::time_point start_;
  const int threads_;
  const std::int64_t total_, batch_;
  tbb::task_arena arena_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::shared_ptr<const RunMemo::Route>> reused_;
  int reused_count_ = 0;
  std::vector<EpisodeModel> models_;
  std::vector<char> made_;
  std::vector<double> gamma_, widest_;
  std::vector<Tally> totals_;
  std::vector<std::vector<std::shared_ptr<const Tally>>> after_batch_;
  std::vector<std::int64_t> batch_ends_;  // the episodes done after each batch
};

}  // namespace

Result run(std::shared_ptr<const Task> task_ptr, const Settings& settings, const BatchFn& on_batch,
           const base::CancelToken* cancel, std::shared_ptr<const RunMemo> reuse) {
  validate(settings);
  if (!task_ptr) throw Error("montecarlo: no task");
  return BatchedRun(std::move(task_ptr), settings, cancel, reuse).run(on_batch);
}

Result validate(const project::Project& p, const Settings& settings, const BatchFn& on_batch,
                const base::CancelToken* cancel) {
  return run(make_task(p), settings, on_batch, cancel);
}

}  // namespace waymark::montecarlo
