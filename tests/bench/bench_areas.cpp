// Free navigation (docs/model.md, Free navigation), issue 43 point 8, each with its baseline in the same run:
// placing the 60x40 AMR hall as one area against placing its five drawn loops for the same robot; the
// editor's edit-to-coverage (one marker moved: the analysis and the coverage map the canvas draws); and
// validate's 50 random missions against the five loops' Monte Carlo run.
#include <benchmark/benchmark.h>

#include <chrono>

#include "core/estimation/analysis.hpp"
#include "core/estimation/coverage.hpp"
#include "core/jobs/missions.hpp"
#include "core/placement/placement.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;

namespace {

project::Project load(const char* name) {
  return project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/" + name).project;
}

// The AMR hall with the five aisle loops of the NAV350 racks site in place of its area.
project::Project loops_of(project::Project p) {
  p.areas.clear();
  p.trajectories = load("warehouse-60x40-nav350-racks.json").trajectories;
  return p;
}

double seconds(const auto& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_PlaceAreaOverLoops(benchmark::State& state) {
  const auto area = load(state.range(0) == 0 ? "warehouse-60x40-amr.json" : "warehouse-60x40-nav350-amr.json");
  const auto loops = loops_of(area);
  double a = 0, l = 0;
  int na = 0, nl = 0;
  for (auto _ : state) {
    l = seconds([&] { nl = placement::place_landmarks(loops, {}).placed_count; });
    a = seconds([&] { na = placement::place_landmarks(area, {}).placed_count; });
  }
  state.counters["area_s"] = a;
  state.counters["loops_s"] = l;
  state.counters["ratio"] = a / l;
  state.counters["area_landmarks"] = na;
  state.counters["loops_landmarks"] = nl;
}

// One marker moved by 0.5 m, as a drag's step: the worker's analysis and the scene's coverage maps.
void BM_EditToCoverage(benchmark::State& state) {
  auto p = load("warehouse-60x40-amr.json");
  const auto before = p;
  const auto previous = estimation::analyze(before);
  for (auto _ : state) {
    p.landmarks[40].x += 0.5;
    const auto a = estimation::analyze(p, before, previous);
    benchmark::DoNotOptimize(estimation::coverage_maps(p, a));
    p.landmarks[40].x -= 0.5;
  }
}

void BM_ValidateMissionsOverLoops(benchmark::State& state) {
  const auto area = load("warehouse-60x40-amr.json");
  auto loops = loops_of(area);
  loops.landmarks = area.landmarks;
  montecarlo::Settings s;
  s.until_decided = true;
  s.episodes = 100000;
  double m = 0, l = 0;
  for (auto _ : state) {
    l = seconds([&] { benchmark::DoNotOptimize(montecarlo::validate(loops, s)); });
    m = seconds([&] { benchmark::DoNotOptimize(jobs::validate_areas(area, s, jobs::default_missions)); });
  }
  state.counters["missions_s"] = m;
  state.counters["loops_s"] = l;
  state.counters["ratio"] = m / l;
}

}  // namespace

BENCHMARK(BM_PlaceAreaOverLoops)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_EditToCoverage)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValidateMissionsOverLoops)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_MAIN();
