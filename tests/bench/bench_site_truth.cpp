// The real loop at site scale (issue 30), each figure with its baseline from the same run:
// - episodes an automatic run needs to decide, with the control variate against without it, on an aisle
//   loop, a perimeter and the bearing-only figure eight;
// - episodes per second on the 5.5 km distribution centre, with the control variate against without it;
// - `place --validate` on the distribution centre against the plain placement of 000 (no pilot, no repair).
#include <benchmark/benchmark.h>

#include <chrono>

#include "core/jobs/repair.hpp"
#include "core/montecarlo/montecarlo.hpp"
#include "support/examples.hpp"

using namespace waymark;

namespace {

// One route of an example as its own task.
std::shared_ptr<montecarlo::Task> route_task(const std::string& example, const std::string& route) {
  auto p = test_support::load_example(example);
  std::erase_if(p.trajectories, [&](const model::TrajectorySpec& t) { return t.name != route; });
  return std::const_pointer_cast<montecarlo::Task>(montecarlo::make_task(p));
}

// Episodes until decided at the 99% level, averaged over 5 seeds, with p_min set below the route's p_MC so
// that the plain estimate needs about 2000 episodes (batches of 100): the same decision with and without
// the control variate.
void BM_EpisodesToDecide(benchmark::State& state, const std::string& example, const std::string& route) {
  auto task = route_task(example, route);
  montecarlo::Settings probe;
  probe.episodes = 2000;
  probe.control_variate = false;
  probe.seed = 99;
  const auto first = montecarlo::run(task, probe);
  const double half_width_2000 = 0.5 * (first.interval.hi - first.interval.lo) * montecarlo::z99 / montecarlo::z95;
  task->p_min = first.p_mc - half_width_2000;
  double with = 0.0, without = 0.0, reduction = 0.0;
  constexpr int seeds = 5;
  for (auto _ : state) {
    with = without = reduction = 0.0;
    for (int k = 0; k < seeds; ++k) {
      montecarlo::Settings s;
      s.until_decided = true;
      s.episodes = 20'000;
      s.batch = 100;
      s.seed = 7 + k;
      const auto on = montecarlo::run(task, s);
      s.control_variate = false;
      const auto off = montecarlo::run(task, s);
      with += static_cast<double>(on.episodes_done) / seeds;
      without += static_cast<double>(off.episodes_done) / seeds;
      reduction += on.variance_reduction / seeds;
    }
  }
  state.counters["episodes_with_cv"] = with;
  state.counters["episodes_without_cv"] = without;
  state.counters["ratio_without_to_with"] = with > 0.0 ? without / with : 0.0;
  state.counters["variance_reduction"] = reduction;
}
BENCHMARK_CAPTURE(BM_EpisodesToDecide, aisle_loop, "distribution-centre-240x160", "block 1 aisles 1-2")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_EpisodesToDecide, perimeter, "warehouse-60x40", "perimeter")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_EpisodesToDecide, figure_eight_bearing, "t1-figure-eight-bearing", "figure eight")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// 1000 episodes of every route of the distribution centre (5.5 km, 110,000 steps an episode set).
void BM_DistributionCentre1000(benchmark::State& state) {
  const auto p = test_support::load_example("distribution-centre-240x160");
  const auto task = montecarlo::make_task(p);
  double with = 0.0, without = 0.0;
  for (auto _ : state) {
    montecarlo::Settings s;
    s.episodes = 1000;
    with = montecarlo::run(task, s).seconds;
    s.control_variate = false;
    without = montecarlo::run(task, s).seconds;
  }
  const double runs = 1000.0 * static_cast<double>(task->trajectories.size());
  state.counters["seconds_with_cv"] = with;
  state.counters["seconds_without_cv"] = without;
  state.counters["route_episodes_per_s"] = runs / with;
  state.counters["ratio_with_to_without"] = with / without;
}
BENCHMARK(BM_DistributionCentre1000)->Unit(benchmark::kSecond)->Iterations(1);

// place --validate (the pilot, the plan, automatic validation, repair if needed) against 000's plain placement.
void BM_PlaceValidateDistributionCentre(benchmark::State& state) {
  const auto p = test_support::load_example("distribution-centre-240x160");
  double plain_s = 0.0, validated_s = 0.0;
  int plain_n = 0, validated_n = 0, rounds = 0;
  for (auto _ : state) {
    placement::Options o;
    auto t0 = std::chrono::steady_clock::now();
    const auto plain = placement::place_landmarks(p, o);
    plain_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    plain_n = static_cast<int>(plain.landmarks.size());
    jobs::RepairOptions ro;
    ro.placement = o;
    ro.validation.until_decided = true;
    ro.validation.episodes = 100'000;
    t0 = std::chrono::steady_clock::now();
    const auto r = jobs::validate_and_repair(p, ro);
    validated_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    validated_n = static_cast<int>(r.landmarks.size());
    rounds = static_cast<int>(r.rounds.size());
  }
  state.counters["plain_seconds"] = plain_s;
  state.counters["plain_landmarks"] = plain_n;
  state.counters["validated_seconds"] = validated_s;
  state.counters["validated_landmarks"] = validated_n;
  state.counters["rounds"] = rounds;
  state.counters["ratio_validated_to_plain"] = validated_s / plain_s;
}
BENCHMARK(BM_PlaceValidateDistributionCentre)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
