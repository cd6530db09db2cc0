#pragma once
// Monte Carlo validation of a landmark plan (000 V-B; docs/model.md, Monte Carlo validation): p_MC of the true
// non-linear closed loop with its 95% interval over episodes, p_run (the share of episodes never outside
// d_max) and a verdict against p_min (docs/model.md, Confidence), per trajectory and over all, the per-step
// share of episodes outside d_max, and the worst stretch of each path. Deterministic for any thread count and batch
// size; streams cumulative results after every batch; cancellable.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/base/cancel.hpp"
#include "core/estimation/linearization.hpp"
#include "core/montecarlo/confidence.hpp"
#include "core/montecarlo/stretch.hpp"
#include "core/montecarlo/wilson.hpp"
#include "core/project/montecarlo_section.hpp"
#include "core/project/project.hpp"
#include "core/project/verdict.hpp"

namespace waymark::estimation {
struct ProjectAnalysis;
}  // namespace waymark::estimation

namespace waymark::montecarlo {

// A run's settings are the project's "montecarlo" section, parsed with the project.
using Settings = project::MonteCarloSettings;
using Guarantee = project::Guarantee;
using project::auto_batch;
using project::default_max_episodes;
using project::guarantee_from_string;
using project::max_episodes;
using project::validate;

// The immutable input of a run: the linearized trajectories (x*, u*, A, B, L, d_max, noise) and the landmarks.
struct Task {
  std::vector<estimation::Linearization> trajectories;
  std::vector<std::string> names;
  std::vector<Eigen::Vector2d> landmarks;
  std::vector<double> dz;  // each landmark's height above the sensor (empty: all at the default)
  double p_min = 0.99;
};

// What a run leaves for the next one (the editor's live run after an edit): per trajectory, a key of every
// input its episodes can depend on, and its tallies after every batch. A trajectory whose key is the same
// in the next run takes its tallies from here instead of running its episodes again, with the same result
// to the bit: the key covers its linearization, its index (the random stream), the settings, and the
// landmarks, in order, within its farthest reach (the widest view plus the largest deviation any of its
// episodes had, or the largest ellipse); a diverged episode makes it never reusable.
struct RunMemo {
  struct Route;
  std::vector<std::shared_ptr<const Route>> routes;
  std::shared_ptr<const Task> task;  // the landmarks the routes were run with
};

// Linearizes every trajectory of the project; throws waymark::Error on a bad trajectory.
std::shared_ptr<const Task> make_task(const project::Project& p);
// The same from an analysis of `p` (its linearizations, not computed again: the editor's Monte Carlo starts
// at once after an edit's analysis); routes the analysis could not analyse (`broken`) are left out, as
// make_task of the project without them would.
std::shared_ptr<const Task> make_task(const project::Project& p, const estimation::ProjectAnalysis& analysis);

struct TrajectoryResult {
  std::string name;
  int T = 0;
  std::int64_t episodes = 0;
  std::int64_t pairs = 0;      // episodes * (T + 1)
  std::int64_t inside = 0;     // (episode, t) pairs within d_max(x*_t)
  std::int64_t inside_sq = 0;  // sum over episodes of their inside count squared
  // The linearized loop beside each episode (docs/model.md, Control variate): its inside counts, their
  // squares, their products with the real loop's, and its known mean share gamma.
  bool control_variate = false;
  std::int64_t inside_linear = 0, inside_linear_sq = 0, inside_cross = 0;
  double gamma = 1.0;
  double p_mc = 0.0;        // mean(f) - beta (mean(g) - gamma); without the control variate inside / pairs
  Interval interval;        // 95%, over episodes: p_MC +- 1.96 s(r) / sqrt(n) (docs/model.md, Confidence)
  double episode_se = 0.0;  // s(r) / sqrt(n), the standard error of p_MC
  double p_mc_plain = 0.0;  // inside / pairs, the plain estimate
  Interval interval_plain;  // mean(f) +- 1.96 s(f) / sqrt(n)
  double beta = 0.0;
  double variance_reduction = 1.0;           // var(f) / var(r)
  std::int64_t clean = 0;                    // episodes inside d_max at every step
  double p_run = 0.0;                        // clean / episodes
  Interval p_run_interval;                   // 95% Wilson over episodes
  Verdict verdict = Verdict::undecided;      // of `interval` against p_min
  Verdict run_verdict = Verdict::undecided;  // of `p_run_interval` against p_min (the run guarantee)

  // The interval over episodes at another level (z99: when an automatic run may stop).
  Interval interval_at(double z) const { return control_variate_interval(sums(), z); }
  EpisodeSums sums() const;
  Interval p_run_interval_at(double z) const { return wilson_interval(clean, episodes, z); }
  std::vector<std::uint32_t> misses;  // per step t = 0..T: episodes outside d_max(x*_t)
  std::int64_t diverged = 0;          // episodes whose loop diverged (counted as misses from there on)
  std::int64_t first_diverged = -1;   // the lowest such episode index, for reproducing it
  Stretch worst;                      // the stretch of the path that most exceeds 1 - p_min

  // misses[t] / episodes
  std::vector<double> miss_share() const;
};

struct Result {
  std::vector<TrajectoryResult> trajectories;
  std::int64_t episodes_done = 0;   // per trajectory
  std::int64_t episodes_total = 0;  // per trajectory
  std::int64_t pairs = 0;
  std::int64_t inside = 0;
  double p_mc = 0.0;                // over all trajectories: their p_MC weighted by their steps
  Interval interval;                // 95%, from the trajectories' intervals over episodes, weighted by their steps
  double p_mc_plain = 0.0;          // inside / pairs
  Interval interval_plain;          // the same from the plain estimates
  double variance_reduction = 1.0;  // of the pooled estimate: its plain variance over its control-variate one
  std::int64_t clean = 0;           // (trajectory, episode) runs inside d_max at every step
  double p_run = 0.0;               // clean over all runs
  Interval p_run_interval;          // 95% Wilson over all runs
  // meets: every trajectory meets p_min; fails: some trajectory fails; otherwise undecided.
  Verdict verdict = Verdict::undecided;
  Verdict run_verdict = Verdict::undecided;  // the same rule on every trajectory's p_run_interval
  Guarantee guarantee = Guarantee::steps;    // the settings' choice: which of the two decides
  std::int64_t diverged = 0;
  double p_min = 0.99;
  double seconds = 0.0;
  int threads = 0;             // threads actually used
  bool stopped_early = false;  // an automatic run decided before its cap (episodes_total is then episodes_done)
  std::shared_ptr<const RunMemo> memo;  // for the next run's `reuse`
  int reused_trajectories = 0;          // trajectories whose episodes came from `reuse` (none ran again)
  bool complete() const { return episodes_done == episodes_total; }
  // The verdict with every trajectory's interval at level z (z95 gives `verdict`, or `run_verdict`).
  Verdict verdict_at(double z, Guarantee g = Guarantee::steps) const;
  // Whether every trajectory's own verdict at level z is decided (meets or fails).
  bool every_route_decided(double z, Guarantee g = Guarantee::steps) const;
  // The verdict of the chosen guarantee: `verdict` (p_MC) or `run_verdict` (p_run).
  Verdict decisive() const { return guarantee == Guarantee::run ? run_verdict : verdict; }
  // What every sink shows of the run (core/project/verdict.hpp).
  project::MonteCarloSummary summary() const;
  // p_MC's verdict is "meets": the lower end of every trajectory's interval is at least p_min.
  bool meets_p_min() const { return verdict == Verdict::meets; }
};

// Called after every batch with the cumulative result so far, from the thread that called run().
using BatchFn = std::function<void(const Result&)>;

// Runs settings.episodes episodes per trajectory. Throws base::Cancelled (within a few ms of the token
// being set), waymark::Error on bad settings. `reuse`: a previous run's memo; the trajectories whose inputs
// did not change take their batches from it.
Result run(std::shared_ptr<const Task> task, const Settings& settings, const BatchFn& on_batch = {},
           const base::CancelToken* cancel = nullptr, std::shared_ptr<const RunMemo> reuse = nullptr);

// make_task + run, for callers that hold a project.
Result validate(const project::Project& p, const Settings& settings, const BatchFn& on_batch = {},
                const base::CancelToken* cancel = nullptr);

}  // namespace waymark::montecarlo
