// Facility scale: placement time and peak memory against route length on the generated warehouse
// family (tools/make_warehouse.py: about 150 m, 500 m, 1.7 km and 5.5 km of routes), the fitted growth
// exponent, and analyze of the largest site. Baseline from the same run: placement of T1 (33 m).
//   build/tests/bench_facility            (needs python3 for the generator)
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <map>

#include "core/estimation/analysis.hpp"
#include "core/jobs/place.hpp"
#include "core/placement/placement.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;

namespace {

struct Site {
  const char* args;
};
// The generator's arguments per size, smallest first (peak memory is read as the process's maximum).
const Site sites[] = {{"--size 30x20 --aisles 4"},
                      {"--size 60x40 --aisles 8"},
                      {"--size 120x80 --aisles 16 --docks 6"},
                      {"--size 240x160 --aisles 28 --blocks 2 --docks 12"},
                      // The distribution centre with 10 m racks and full-height walls that block the view.
                      {"--size 240x160 --aisles 28 --blocks 2 --docks 12 --racks 10"},
                      // The two smaller sites with racks too: the growth exponent with line of sight.
                      {"--size 60x40 --aisles 8 --racks 10"},
                      {"--size 120x80 --aisles 16 --docks 6 --racks 10"}};

project::Project site(int i) {
  static std::map<int, project::Project> made;
  if (auto it = made.find(i); it != made.end()) return it->second;
  const auto path = std::filesystem::temp_directory_path() / ("waymark-bench-site-" + std::to_string(i) + ".json");
  const std::string cmd = std::string("python3 ") + WAYMARK_SOURCE_DIR + "/tools/make_warehouse.py " + sites[i].args +
                          " -o " + path.string() + " 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("tools/make_warehouse.py failed (python3 missing?)");
  return made[i] = project::load_project(path.string()).project;
}

double route_length(const project::Project& p) {
  double len = 0.0;
  std::vector<model::Trajectory> trajs;
  estimation::linearize_project(p, &trajs);
  for (const auto& t : trajs) len += t.length;
  return len;
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

double seconds_t1 = 0.0;
std::map<int, std::pair<double, double>> measured;  // site -> (route m, s)

double place_seconds(const project::Project& p, int* count) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = placement::place_landmarks(p, {});
  *count = r.placed_count;
  if (!r.valid) throw std::runtime_error("placement found no valid set");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_PlaceT1Baseline(benchmark::State& state) {
  const auto p =
      project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t1-figure-eight-range-bearing.json").project;
  int count = 0;
  for (auto _ : state) seconds_t1 = place_seconds(p, &count);
  state.counters["landmarks"] = count;
}

void BM_PlaceSite(benchmark::State& state) {
  const int i = static_cast<int>(state.range(0));
  const auto p = site(i);
  const double len = route_length(p);
  int count = 0;
  double s = 0.0;
  for (auto _ : state) s = place_seconds(p, &count);
  measured[i] = {len, s};
  state.counters["route_m"] = len;
  state.counters["landmarks"] = count;
  state.counters["peak_MiB"] = peak_rss_mib();
  state.counters["over_T1"] = seconds_t1 > 0 ? s / seconds_t1 : 0.0;
  // The fitted exponent of time against length from the 500 m site on (log-log least squares).
  if (measured.size() >= 3) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (const auto& [k, m] : measured) {
      if (k < 1) continue;
      const double x = std::log(m.first), y = std::log(m.second);
      sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
    }
    if (n >= 2) state.counters["growth_exponent"] = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  }
}

// The fitted exponent of time against length (log-log least squares) over the given sites.
double growth_exponent(std::initializer_list<int> which) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int k : which) {
    if (!measured.count(k)) continue;
    const double x = std::log(measured[k].first), y = std::log(measured[k].second);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  return n >= 2 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : 0.0;
}

// The smaller sites with racks (for the growth exponent with line of sight).
void BM_PlaceRackedSite(benchmark::State& state) {
  const int i = static_cast<int>(state.range(0));
  const auto p = site(i);
  int count = 0;
  double s = 0.0;
  for (auto _ : state) s = place_seconds(p, &count);
  measured[i] = {route_length(p), s};
  state.counters["route_m"] = measured[i].first;
  state.counters["landmarks"] = count;
}

// Line of sight (docs/model.md): the same site with its racks and walls as occluders, against the site
// without them placed in this run (BM_PlaceSite/3); the target is at most 2x, and the growth exponent over
// the racked sites (500 m, 1.7 km, 5.5 km) at most 1.2.
void BM_PlaceSiteWithRacks(benchmark::State& state) {
  const auto p = site(4);
  int count = 0;
  double s = 0.0;
  for (auto _ : state) s = place_seconds(p, &count);
  measured[4] = {route_length(p), s};
  state.counters["landmarks"] = count;
  state.counters["occluders"] = static_cast<double>(p.floorplan ? p.floorplan->occluders().size() : 0);
  if (measured.count(3)) state.counters["over_open"] = s / measured[3].second;
  state.counters["growth_exponent_racked"] = growth_exponent({5, 6, 4});
}

void BM_AnalyzeLargest(benchmark::State& state) {
  auto p = site(3);
  p.landmarks = placement::place_landmarks(p, {}).landmarks;
  for (auto _ : state) benchmark::DoNotOptimize(estimation::analyze(p));
  state.counters["landmarks"] = static_cast<double>(p.landmarks.size());
}

// An edit in the editor: one landmark of an example moved 0.25 m along x, the analysis recomputed from the
// last one (what the worker does), against the full analysis of the same project in the same run.
void edit_to_ellipses(benchmark::State& state, const std::string& example, int landmark) {
  const auto before = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/" + example + ".json").project;
  const auto previous = estimation::analyze(before);
  auto after = before;
  after.landmarks[landmark].x += 0.25;
  double incremental = 0.0, full = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(estimation::analyze(after, before, previous));
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(estimation::analyze(after));
    const auto t2 = std::chrono::steady_clock::now();
    incremental = std::chrono::duration<double, std::milli>(t1 - t0).count();
    full = std::chrono::duration<double, std::milli>(t2 - t1).count();
  }
  state.counters["incremental_ms"] = incremental;
  state.counters["full_ms"] = full;
  state.counters["full_over_incremental"] = full / incremental;
}

// The 476 m warehouse.
void BM_EditToEllipses(benchmark::State& state) { edit_to_ellipses(state, "warehouse-60x40", 40); }

// The NAV350 warehouse with its 10 m racks (line of sight in every step's test); the reflector moves along
// its wall.
void BM_EditToEllipsesWithRacks(benchmark::State& state) {
  edit_to_ellipses(state, "warehouse-60x40-nav350-racks", 20);
}

}  // namespace

// What `waymark place` does by default (jobs::place: the plain plan, the real-loop pilot, the plan again with its
// radius where it finds one) on the shipped sites, against T1 range-and-bearing placed the same way in this run
// (issue 44: the distribution centre within 30x, the NAV350 racks within 100x).
double seconds_t1_job = 0.0;
double place_job_seconds(const char* example, int* count) {
  const auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/" + example + ".json").project;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = jobs::place(p, {});
  *count = r.result.placed_count;
  if (!r.result.valid) throw std::runtime_error(std::string(example) + ": placement found no valid set");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
void BM_PlaceJobT1(benchmark::State& state) {
  int count = 0;
  for (auto _ : state) seconds_t1_job = place_job_seconds("t1-figure-eight-range-bearing", &count);
  state.counters["landmarks"] = count;
}
const char* const job_sites[] = {"distribution-centre-240x160", "warehouse-60x40-nav350-racks", "warehouse-60x40"};
void BM_PlaceJob(benchmark::State& state) {
  int count = 0;
  double s = 0.0;
  for (auto _ : state) s = place_job_seconds(job_sites[state.range(0)], &count);
  state.SetLabel(job_sites[state.range(0)]);
  state.counters["landmarks"] = count;
  state.counters["over_T1"] = seconds_t1_job > 0 ? s / seconds_t1_job : 0.0;
}
BENCHMARK(BM_PlaceJobT1)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaceJob)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EditToEllipsesWithRacks)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EditToEllipses)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaceT1Baseline)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaceSite)->DenseRange(0, 3)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaceRackedSite)->DenseRange(5, 6)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaceSiteWithRacks)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnalyzeLargest)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
