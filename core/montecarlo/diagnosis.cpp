#include "core/montecarlo/diagnosis.hpp"

#include "core/base/format.hpp"

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/base/error.hpp"
#include "core/base/parallel.hpp"
#include "core/estimation/apriori.hpp"
#include "core/montecarlo/episode.hpp"

namespace waymark::montecarlo {
namespace {

// One episode's tallies; summed in episode order, so the result is the same for any thread count.
struct EpisodeTally {
  std::int64_t steps = 0, outside = 0, outside_blind = 0, outside_inconsistent = 0, outside_planned_blind = 0;
  std::int64_t inside_blind = 0, inside_inconsistent = 0, exits = 0, recovered = 0, excursion_steps = 0;
  double nees_first = 0.0, nees_last = 0.0, heading_in_sq = 0.0, heading_out_sq = 0.0;
  std::int64_t n_first = 0, n_last = 0;
  std::vector<std::int64_t> updates, breaks;
};

EpisodeTally tally(const EpisodeProbe& pr, const std::vector<double>& d_max, const std::vector<char>& planned, int T) {
  EpisodeTally e;
  bool out_before = false;
  for (int t = 0; t < pr.steps; ++t) {
    const bool out = !(pr.deviation[t] <= d_max[t]);
    const bool blind = pr.in_view[t] == 0;
    const bool inconsistent = !(pr.nees[t] <= nees_q999_3dof);
    const double h2 = static_cast<double>(pr.heading_error[t]) * pr.heading_error[t];
    ++e.steps;
    if (out) {
      ++e.outside;
      e.outside_blind += blind;
      e.outside_inconsistent += inconsistent;
      e.outside_planned_blind += blind && planned[t];
      e.heading_out_sq += h2;
      ++e.excursion_steps;
      if (!out_before) ++e.exits;
    } else {
      e.inside_blind += blind;
      e.inside_inconsistent += inconsistent;
      e.heading_in_sq += h2;
      if (out_before) ++e.recovered;
    }
    if (4 * t < T + 1) e.nees_first += pr.nees[t], ++e.n_first;
    if (4 * t >= 3 * (T + 1)) e.nees_last += pr.nees[t], ++e.n_last;
    out_before = out;
  }
  for (const auto& u : pr.updates) {
    const size_t bin = static_cast<size_t>(std::max(0.0f, u.range) / range_bin);
    if (bin >= e.updates.size()) e.updates.resize(bin + 1, 0), e.breaks.resize(bin + 1, 0);
    ++e.updates[bin];
    e.breaks[bin] += u.broke;
  }
  // A diverged episode stays out to the end.
  if (pr.steps < T + 1) {
    if (!out_before) ++e.exits;
    e.excursion_steps += T + 1 - pr.steps;
  }
  return e;
}

double share(std::int64_t a, std::int64_t b) { return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 0.0; }

}  // namespace

void check_diagnose_work(const Task& task, std::int64_t episodes) {
  double pairs = 0.0;
  for (const auto& lin : task.trajectories) pairs += static_cast<double>(episodes) * (lin.T() + 1);
  if (pairs <= max_diagnose_steps) return;
  const double per_episode = pairs / static_cast<double>(episodes);
  throw Error(base::format(
      "--diagnose %lld: that many episodes of each of the %zu routes are %.3g steps, more than the %.3g a diagnosis "
      "drives (some minutes on two cores); give at most %lld",
      static_cast<long long>(episodes), task.trajectories.size(), pairs, max_diagnose_steps,
      std::max(1LL, static_cast<long long>(max_diagnose_steps / per_episode))));
}

namespace {

// The plan's counted landmarks and the slack of the best one at each step.
struct PlannedSight {
  std::vector<char> planned;  // a landmark counted at step t
  std::vector<double> slack;  // at the steps with one: r_max less the best one's distance
  std::int64_t tight = 0;     // steps whose slack is under d_max
};

PlannedSight planned_sight(const Task& task, const estimation::Linearization& lin, const EpisodeModel& model) {
  const int T = lin.T();
  const auto apriori = estimation::apriori_covariances(lin, task.landmarks, true, task.dz);
  PlannedSight s;
  s.planned.assign(T + 1, 0);
  for (int t = 0; t <= T; ++t) {
    if (apriori.visible[t].empty()) continue;
    s.planned[t] = 1;
    double best = -1e300;
    for (int j : apriori.visible[t]) {
      const double r_max = model.views[j].r_max;
      best = std::max(best, r_max - (task.landmarks[j] - lin.x[t].head<2>()).norm());
    }
    s.slack.push_back(best);
    s.tight += best < lin.d_max[t];
  }
  return s;
}

EpisodeTally sum(const std::vector<EpisodeTally>& per) {
  EpisodeTally s;
  for (const auto& e : per) {
    s.steps += e.steps, s.outside += e.outside, s.outside_blind += e.outside_blind;
    s.outside_inconsistent += e.outside_inconsistent, s.outside_planned_blind += e.outside_planned_blind;
    s.inside_blind += e.inside_blind, s.inside_inconsistent += e.inside_inconsistent;
    s.exits += e.exits, s.recovered += e.recovered, s.excursion_steps += e.excursion_steps;
    s.nees_first += e.nees_first, s.nees_last += e.nees_last, s.n_first += e.n_first, s.n_last += e.n_last;
    s.heading_in_sq += e.heading_in_sq, s.heading_out_sq += e.heading_out_sq;
    add_range_bins(s.updates, s.breaks, e.updates, e.breaks);
  }
  return s;
}

// One route's shares and means from the sum of its episodes' tallies.
TrajectoryDiagnosis summarize(const EpisodeTally& s, PlannedSight sight, int T, std::int64_t episodes) {
  TrajectoryDiagnosis d;
  d.T = T;
  d.episodes = episodes;
  d.steps = s.steps;
  d.outside = s.outside;
  const std::int64_t inside = s.steps - s.outside;
  d.outside_blind = share(s.outside_blind, s.outside);
  d.outside_inconsistent = share(s.outside_inconsistent, s.outside);
  d.outside_planned_blind = share(s.outside_planned_blind, s.outside);
  d.inside_blind = share(s.inside_blind, inside);
  d.inside_inconsistent = share(s.inside_inconsistent, inside);
  d.mean_nees_first_quarter = s.n_first > 0 ? s.nees_first / static_cast<double>(s.n_first) : 0.0;
  d.mean_nees_last_quarter = s.n_last > 0 ? s.nees_last / static_cast<double>(s.n_last) : 0.0;
  const double deg = 180.0 / std::numbers::pi;
  d.rms_heading_inside_deg = inside > 0 ? deg * std::sqrt(s.heading_in_sq / static_cast<double>(inside)) : 0.0;
  d.rms_heading_outside_deg = s.outside > 0 ? deg * std::sqrt(s.heading_out_sq / static_cast<double>(s.outside)) : 0.0;
  d.exits = s.exits;
  d.recovered = s.recovered;
  d.mean_excursion_steps = s.exits > 0 ? static_cast<double>(s.excursion_steps) / static_cast<double>(s.exits) : 0.0;
  if (!sight.slack.empty()) {
    std::nth_element(sight.slack.begin(), sight.slack.begin() + sight.slack.size() / 2, sight.slack.end());
    d.slack_median = sight.slack[sight.slack.size() / 2];
  }
  d.steps_slack_below_d_max = share(sight.tight, T + 1);
  d.updates_by_range = s.updates;
  d.breaks_by_range = s.breaks;
  return d;
}

}  // namespace

Diagnosis diagnose(std::shared_ptr<const Task> task_ptr, std::int64_t episodes, std::uint64_t seed, int threads,
                   const base::CancelToken* cancel, const std::function<void(const RangeTally&)>& done) {
  if (!task_ptr) throw Error("montecarlo: no task");
  if (episodes < 1) throw Error("diagnose: at least one episode is needed");
  const Task& task = *task_ptr;
  tbb::task_arena arena(threads > 0 ? threads : tbb::info::default_concurrency());
  Diagnosis out;
  out.episodes = episodes;
  out.seed = seed;
  std::int64_t pairs = 0, pairs_done = 0;
  RangeTally so_far;
  for (const auto& lin : task.trajectories) pairs += episodes * (lin.T() + 1);
  check_diagnose_work(task, episodes);
  for (size_t i = 0; i < task.trajectories.size(); ++i) {
    const auto& lin = task.trajectories[i];
    const int T = lin.T();
    const EpisodeModel model = make_episode_model(lin, task.landmarks, task.dz);
    PlannedSight sight = planned_sight(task, lin, model);
    std::vector<EpisodeTally> per(static_cast<size_t>(episodes));
    // In batches, so that progress can be told between them; each episode keeps its own seed and slot.
    const std::int64_t batch = done ? std::max<std::int64_t>(1, (episodes + 19) / 20) : episodes;
    for (std::int64_t b0 = 0; b0 < episodes; b0 += batch) {
      const std::int64_t b1 = std::min(episodes, b0 + batch);
      base::parallel_for(arena, b0, b1, [&](std::int64_t k) {
        Rng rng(seed, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(k));
        std::vector<std::uint32_t> misses(T + 1, 0);
        EpisodeProbe probe;
        run_episode(model, rng, misses, cancel, &probe);
        per[static_cast<size_t>(k)] = tally(probe, lin.d_max, sight.planned, T);
      });
      pairs_done += (b1 - b0) * (T + 1);
      if (done) {
        for (std::int64_t k = b0; k < b1; ++k)
          add_range_bins(so_far.updates, so_far.breaks, per[static_cast<size_t>(k)].updates,
                         per[static_cast<size_t>(k)].breaks);
        so_far.fraction = static_cast<double>(pairs_done) / static_cast<double>(std::max<std::int64_t>(pairs, 1));
        done(so_far);
      }
    }
    TrajectoryDiagnosis d = summarize(sum(per), std::move(sight), T, episodes);
    d.name = i < task.names.size() ? task.names[i] : std::string();
    out.trajectories.push_back(std::move(d));
  }
  return out;
}

}  // namespace waymark::montecarlo
