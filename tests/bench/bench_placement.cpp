// Placement of T1 (range-and-bearing) and the ratio of incremental to naive candidate evaluation
// (the naive one recomputes the whole recursion for every candidate), in one run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <random>

#include "core/estimation/analysis.hpp"
#include "core/placement/evaluator.hpp"
#include "core/placement/placement.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;

namespace {

project::Project load(const char* name) {
  return project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/" + name).project;
}

void BM_PlaceT1(benchmark::State& state) {
  const auto p = load("t1-figure-eight-range-bearing.json");
  placement::Options o;
  o.threads = static_cast<int>(state.range(0));
  int count = 0;
  for (auto _ : state) count = placement::place_landmarks(p, o).placed_count;
  state.counters["landmarks"] = count;
}

void BM_PlaceAllExamples(benchmark::State& state) {
  std::vector<project::Project> ps;
  for (const char* t : {"t1-figure-eight", "t2-square", "t3-curve", "t4-sweep", "t5-pick-place"})
    for (const char* s : {"range", "bearing", "range-bearing"})
      ps.push_back(load((std::string(t) + "-" + s + ".json").c_str()));
  for (auto _ : state)
    for (const auto& p : ps) benchmark::DoNotOptimize(placement::place_landmarks(p, {}));
  state.counters["projects"] = static_cast<double>(ps.size());
}

// Half of T1's landmarks as the current set; candidates on the grid around the first failure.
void BM_IncrementalOverNaive(benchmark::State& state) {
  auto p = load("t1-figure-eight-range-bearing.json");
  p.landmarks.resize(p.landmarks.size() / 2);
  auto lins = estimation::linearize_project(p);
  placement::TrajectoryEvaluator ev(std::move(lins[0]));
  const auto set = p.landmark_positions();
  ev.reset(set);
  const Eigen::Vector2d c = ev.lin().x[ev.t_max() + 1].head<2>();
  std::vector<Eigen::Vector2d> grid;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j)
      if (std::hypot(i, j) <= 5) grid.push_back(c + 0.4 * Eigen::Vector2d(i, j));
  double inc = 0, naive = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    for (const auto& l : grid) benchmark::DoNotOptimize(ev.with_candidate(l));
    auto t1 = std::chrono::steady_clock::now();
    std::vector<Eigen::Vector2d> with = set;
    with.emplace_back();
    for (const auto& l : grid) {
      with.back() = l;
      benchmark::DoNotOptimize(ev.evaluate(with));
    }
    auto t2 = std::chrono::steady_clock::now();
    inc = std::chrono::duration<double>(t1 - t0).count();
    naive = std::chrono::duration<double>(t2 - t1).count();
  }
  state.counters["candidates"] = static_cast<double>(grid.size());
  state.counters["incremental_us_per_candidate"] = inc / grid.size() * 1e6;
  state.counters["naive_us_per_candidate"] = naive / grid.size() * 1e6;
  state.counters["naive_over_incremental"] = naive / inc;
}

// Occluders at their worst (issue 44 point 4): a hall with a 10 m x 4 m rack that a loop drives around, the
// rack drawn as 4 pieces or as 1,000 collinear ones; then 25 or 25,000 short wall pieces scattered over the
// floor beside the loop. Each against its small version placed in the same run: the targets are 1.5x and 3x.
project::Project rack_hall(int pieces_per_side, int clutter) {
  nlohmann::json outlines = nlohmann::json::array();
  const Eigen::Vector2d corner[4] = {{10, 8}, {20, 8}, {20, 12}, {10, 12}};
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < pieces_per_side; ++k) {
      const Eigen::Vector2d a = corner[s] + (corner[(s + 1) % 4] - corner[s]) * (double(k) / pieces_per_side);
      const Eigen::Vector2d b = corner[s] + (corner[(s + 1) % 4] - corner[s]) * (double(k + 1) / pieces_per_side);
      outlines.push_back({{a.x(), a.y()}, {b.x(), b.y()}});
    }
  nlohmann::json scattered = nlohmann::json::array();
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> x(0.5, 29.5), y(0.5, 3.5), d(-0.1, 0.1);
  for (int k = 0; k < clutter; ++k) {
    const double px = x(rng), py = k % 2 ? y(rng) : 20.0 - y(rng);  // below and above the loop
    scattered.push_back({{px, py}, {px + d(rng), py + d(rng)}});
  }
  auto j = nlohmann::json::parse(R"({"format": "waymark-project", "version": 2, "name": "rack hall",
    "bounds": [0, 0, 30, 20], "sensor": "range-bearing", "p_min": 0.99, "d_max": 0.3,
    "robot": {"fov": 6.0},
    "trajectories": [{"name": "around the rack", "closed": true, "waypoints": [{"x": 7, "y": 6}, {"x": 23, "y": 6},
      {"x": 23, "y": 14}, {"x": 7, "y": 14}]}],
    "landmarks": []})");
  j["floorplan"] = {{"path", "rack.dxf"},
                    {"layers",
                     {{{"name", "RACKS"}, {"occludes", true}, {"height", "full"}, {"outlines", outlines}},
                      {{"name", "CLUTTER"}, {"occludes", true}, {"height", "full"}, {"outlines", scattered}}}}};
  return project::from_json(j, "rack-hall.json").project;
}

void occluder_ratio(benchmark::State& state, const project::Project& small, const project::Project& large) {
  placement::Options o;
  o.threads = 1;
  double s_small = 0, s_large = 0;
  int n_small = 0, n_large = 0;
  for (auto _ : state) {
    const auto a = placement::place_landmarks(small, o);
    const auto b = placement::place_landmarks(large, o);
    s_small = a.seconds, s_large = b.seconds, n_small = a.placed_count, n_large = b.placed_count;
    if (!a.valid || !b.valid) state.SkipWithError("no valid plan");
  }
  state.counters["small_s"] = s_small;
  state.counters["large_s"] = s_large;
  state.counters["large_over_small"] = s_large / s_small;
  state.counters["landmarks_small"] = n_small;
  state.counters["landmarks_large"] = n_large;
}

void BM_RackAs1000PiecesOver4(benchmark::State& state) { occluder_ratio(state, rack_hall(1, 0), rack_hall(250, 0)); }
void BM_Clutter25000Over25(benchmark::State& state) { occluder_ratio(state, rack_hall(1, 25), rack_hall(1, 25000)); }

}  // namespace

BENCHMARK(BM_RackAs1000PiecesOver4)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Clutter25000Over25)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaceT1)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaceAllExamples)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IncrementalOverNaive)->Iterations(20)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
