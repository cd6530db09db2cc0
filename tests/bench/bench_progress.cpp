// Issue 44 point 6: how honest the placement's time left is. Each shipped site is placed through jobs::place
// (the plain plan, the real-loop pilot, the plan again) with every progress report kept; afterwards each report's
// time left is compared with the time that was really left. The counters: the worst ratio either way among the
// reports after the first 10% of the job where more than a second was left (a bar shows whole seconds), and the
// share of those reports that could not tell. The goal: never off by more than 2x.
//   build/tests/bench_progress
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/jobs/place.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;

namespace {

const char* const sites[] = {"t1-figure-eight-range-bearing",    "warehouse-60x40",
                             "two-halls-60x40-camera",           "warehouse-60x40-nav350-racks",
                             "distribution-centre-240x160",      "warehouse-60x40-amr",
                             "warehouse-60x40-nav350-amr"};

void BM_TimeLeft(benchmark::State& state) {
  const std::string name = sites[state.range(0)];
  const auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/" + name + ".json").project;
  struct Report {
    double t, left;
    std::string stage;
  };
  std::vector<Report> reports;
  double total = 0.0;
  for (auto _ : state) {
    reports.clear();
    const auto start = std::chrono::steady_clock::now();
    auto now = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    jobs::PlaceOptions o;
    o.placement.threads = 2;
    o.placement.progress = [&](const placement::Growth& g) { reports.push_back({now(), g.timed ? g.left_s : -1.0, g.stage}); };
    jobs::place(p, o);
    total = now();
  }
  double worst = 1.0;
  std::string where;
  int counted = 0, unknown = 0;
  for (const auto& r : reports) {
    const double actual = total - r.t;
    if (r.t < 0.1 * total || actual < 1.0) continue;
    ++counted;
    if (r.left < 0.0) {
      ++unknown;
      continue;
    }
    const double ratio = std::max(r.left / actual, actual / std::max(r.left, 1e-9));
    if (ratio > worst) {
      worst = ratio;
      char buf[160];
      std::snprintf(buf, sizeof buf, " (worst at %.1f s of %.1f, %s: %.1f s left said, %.1f s left)", r.t, total,
                    r.stage.c_str(), r.left, actual);
      where = buf;
    }
  }
  state.counters["seconds"] = total;
  state.counters["reports"] = counted;
  state.counters["worst_ratio"] = counted > unknown ? worst : 0.0;
  state.counters["unknown_share"] = counted > 0 ? static_cast<double>(unknown) / counted : 0.0;
  state.SetLabel(name + where);
}

}  // namespace

BENCHMARK(BM_TimeLeft)->DenseRange(0, 6)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
