// Editor benchmarks (issue 7), offscreen over EGL (the software renderer here), 1920x1080:
//  - the frame with T4 loaded and a Monte Carlo run going (target < 16 ms), against two baselines
//    measured in the same run: the editor with an empty project, and an empty GL frame;
//  - the delay from an edit to its new ellipses on screen for T1 (target < 50 ms), frames included.
// A frame is drawn and glFinish'ed but not read back: what a window pays before its swap.
#include <benchmark/benchmark.h>

#include <chrono>
#include <iostream>
#include <memory>

#include "tests/editor/ui_harness.hpp"
#include "ui/document/edits.hpp"

using waymark::testing::UiHarness;

namespace {

const std::string dir = std::string(WAYMARK_SOURCE_DIR) + "/projects/";

UiHarness* harness() {
  static std::unique_ptr<UiHarness> h = [] {
    auto u = std::make_unique<UiHarness>();
    if (!u->start()) return std::unique_ptr<UiHarness>();
    std::cerr << "renderer: " << u->renderer->description() << "\n";
    u->width = 1920;
    u->height = 1080;
    return u;
  }();
  return h.get();
}

// Opens an example and draws until its analysis is on screen and the Monte Carlo run has begun.
void open_example(UiHarness& h, const std::string& name) {
  auto& s = h.app->state();
  h.app->open(dir + name);
  h.draw();
  s.live.worker().wait_for(s.doc.revision(), waymark::session::Stage::montecarlo, 60.0);
}

void BM_EmptyGlFrame(benchmark::State& state) {
  auto* h = harness();
  if (!h) return state.SkipWithError("no GL context");
  for (auto _ : state)
    h->renderer->draw_frame(
        h->width, h->height, [] {}, waymark::editor::window_background);
}
BENCHMARK(BM_EmptyGlFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.5);

void BM_EditorFrameEmptyProject(benchmark::State& state) {
  auto* h = harness();
  if (!h) return state.SkipWithError("no GL context");
  h->draw();  // registered before the T4 cases: the new, empty document (panels and grid only)
  for (auto _ : state) h->draw();
}
BENCHMARK(BM_EditorFrameEmptyProject)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

void BM_EditorFrameT4MonteCarlo(benchmark::State& state) {
  auto* h = harness();
  if (!h) return state.SkipWithError("no GL context");
  auto& s = h->app->state();
  // Batches of 1000 episodes stream in through the measurement (T4: about one every half second here).
  s.settings.montecarlo_episodes = 20'000;
  open_example(*h, "t4-sweep-range-bearing.json");
  const long long before = s.live.results() && s.live.results()->montecarlo ? s.live.results()->montecarlo->episodes_done : 0;
  for (auto _ : state) h->draw();
  const auto st = s.live.worker().status();
  state.counters["episodes_during"] =
      static_cast<double>((s.live.results() && s.live.results()->montecarlo ? s.live.results()->montecarlo->episodes_done : 0) - before);
  state.counters["mc_running"] = st.busy && st.stage == waymark::session::Stage::montecarlo ? 1 : 0;
  state.counters["episodes"] = s.live.results() && s.live.results()->montecarlo ? s.live.results()->montecarlo->episodes_done : 0;
  s.settings.montecarlo_episodes = 1000;
}
BENCHMARK(BM_EditorFrameT4MonteCarlo)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_EditorFrameT4Panning(benchmark::State& state) {
  auto* h = harness();
  if (!h) return state.SkipWithError("no GL context");
  auto& s = h->app->state();
  open_example(*h, "t4-sweep-range-bearing.json");
  for (auto _ : state) {
    s.canvas.view.centre.x() += 0.01;  // the scene is rebuilt every frame
    h->draw();
  }
}
BENCHMARK(BM_EditorFrameT4Panning)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

// Issue 6's scene: T4 with every ellipse (983), steady (the canvas copied from its cache) and panning
// (redrawn every frame). Arg: 1 = panning.
void BM_EditorFrameT4EveryEllipse(benchmark::State& state) {
  auto* h = harness();
  if (!h) return state.SkipWithError("no GL context");
  auto& s = h->app->state();
  s.canvas_settings.ellipse_every = 1;
  open_example(*h, "t4-sweep-range-bearing.json");
  const bool pan = state.range(0) == 1;
  const auto renders = s.canvas.cache->renders();
  for (auto _ : state) {
    if (pan) s.canvas.view.centre.x() += 0.01;
    h->draw();
  }
  state.counters["canvas_redraws"] = static_cast<double>(s.canvas.cache->renders() - renders);
  s.canvas_settings.ellipse_every = 10;
}
BENCHMARK(BM_EditorFrameT4EveryEllipse)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

// Frames while the right button drags the view to and fro (the last picture follows the mouse; one
// redraw when the button is let go, outside the timing).
void drag_frames(benchmark::State& state, UiHarness& h) {
  auto& s = h.app->state();
  h.draw();
  const auto& l = h.app->layout();
  ImVec2 at(l.canvas_pos.x() + 0.5f * l.canvas_size.x(), l.canvas_pos.y() + 0.5f * l.canvas_size.y());
  h.with_io([&](ImGuiIO& io) { io.MousePos = at; });
  h.draw();
  h.with_io([&](ImGuiIO& io) { io.MouseDown[1] = true; });
  h.draw();
  const auto renders = s.canvas.cache->renders();
  int i = 0;
  for (auto _ : state) {
    at.x += (++i / 100) % 2 ? -1.0f : 1.0f;
    h.with_io([&](ImGuiIO& io) { io.MousePos = at; });
    h.draw();
  }
  state.counters["canvas_redraws"] = static_cast<double>(s.canvas.cache->renders() - renders);
  h.with_io([&](ImGuiIO& io) { io.MouseDown[1] = false; });
  h.draw();
}

// A right-button drag across the canvas, every ellipse: the last picture follows the mouse (one redraw
// when the button is let go, outside the timing).
void BM_EditorFrameT4EveryEllipseDrag(benchmark::State& state) {
  auto* h = harness();
  if (!h) return state.SkipWithError("no GL context");
  auto& s = h->app->state();
  s.canvas_settings.ellipse_every = 1;
  open_example(*h, "t4-sweep-range-bearing.json");
  drag_frames(state, *h);
  s.canvas_settings.ellipse_every = 10;
}
BENCHMARK(BM_EditorFrameT4EveryEllipseDrag)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

// The distribution centre (5.5 km of routes, 1,561 landmarks, default ellipse stride): frames while the
// view is dragged (arg 0), and the worst case, the whole canvas redrawn every frame (arg 1).
void BM_EditorFrameDistributionCentre(benchmark::State& state) {
  auto* h = harness();
  if (!h) return state.SkipWithError("no GL context");
  auto& s = h->app->state();
  open_example(*h, "distribution-centre-240x160.json");
  if (state.range(0) == 0) return drag_frames(state, *h);
  const auto renders = s.canvas.cache->renders();
  for (auto _ : state) {
    s.canvas.view.centre.x() += 0.01;
    h->draw();
  }
  state.counters["canvas_redraws"] = static_cast<double>(s.canvas.cache->renders() - renders);
}
BENCHMARK(BM_EditorFrameDistributionCentre)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// Manual time: from the edit to the first frame that shows the new revision's ellipses.
void BM_EditToEllipsesT1(benchmark::State& state) {
  auto* h = harness();
  if (!h) return state.SkipWithError("no GL context");
  auto& s = h->app->state();
  h->width = 1600;
  h->height = 1000;
  open_example(*h, "t1-figure-eight-range-bearing.json");
  int i = 0, frames = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    s.doc.edit("Move landmark", [&](waymark::project::Project& p) {
      waymark::document::move_landmark(p, 0, p.landmarks[0].position() + Eigen::Vector2d(++i % 2 ? 0.05 : -0.05, 0));
    });
    do {
      h->draw();
      ++frames;
    } while (!(s.live.results() && s.live.results()->revision == s.doc.revision() && s.live.results()->analysis));
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["frames"] = benchmark::Counter(frames, benchmark::Counter::kAvgIterations);
  h->width = 1920;
  h->height = 1080;
}
BENCHMARK(BM_EditToEllipsesT1)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(30);

// Issue 33 point 3 on the distribution centre (1,651 markers), manual time: from a wheel step over the
// canvas to the settled frame (the first that redraws nothing more; target < 150 ms), and from a marker
// moved to the first frame that shows the new revision's ellipses (target < 100 ms).
void BM_DistributionCentreWheelZoom(benchmark::State& state) {
  auto* h = harness();
  if (!h) return state.SkipWithError("no GL context");
  auto& s = h->app->state();
  open_example(*h, "distribution-centre-240x160.json");
  h->draw();
  const auto& l = h->app->layout();
  const ImVec2 at(l.canvas_pos.x() + 0.5f * l.canvas_size.x(), l.canvas_pos.y() + 0.5f * l.canvas_size.y());
  h->with_io([&](ImGuiIO& io) { io.MousePos = at; });
  h->draw();
  int i = 0, frames = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    h->with_io([&](ImGuiIO& io) { io.MouseWheel = ++i % 2 ? 1.0f : -1.0f; });
    h->draw();  // the wheel's frame: the last picture, scaled
    ++frames;
    std::uint64_t renders = 0;
    do {  // then until a frame redraws nothing more
      renders = s.canvas.cache->renders();
      h->draw();
      ++frames;
    } while (s.canvas.cache->renders() != renders);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["frames"] = benchmark::Counter(frames, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_DistributionCentreWheelZoom)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(20);

void BM_DistributionCentreMarkerDragToEllipses(benchmark::State& state) {
  auto* h = harness();
  if (!h) return state.SkipWithError("no GL context");
  auto& s = h->app->state();
  // Arg 1: the live Monte Carlo off (Settings: 0 episodes), so that it does not share the two cores.
  const int episodes = s.settings.montecarlo_episodes;
  if (state.range(0) == 1) s.settings.montecarlo_episodes = 0;
  open_example(*h, "distribution-centre-240x160.json");
  // A first move outside the timing: it cancels the Monte Carlo of the opened revision (a batch in
  // flight), which a drag pays once, at its start.
  s.doc.edit("Move landmark", [&](waymark::project::Project& p) {
    waymark::document::move_landmark(p, 409, p.landmarks[409].position());
  });
  while (!(s.live.results() && s.live.results()->revision == s.doc.revision() && s.live.results()->analysis)) h->draw();
  h->draw();
  int i = 0, frames = 0;
  double to_results = 0.0, redraw = 0.0, analysis = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    s.doc.edit("Move landmark", [&](waymark::project::Project& p) {
      waymark::document::move_landmark(p, 409, p.landmarks[409].position() + Eigen::Vector2d(++i % 2 ? 0.3 : -0.3, 0));
    });
    // Until a frame has drawn the canvas with this revision's analysis: the frame that takes the results
    // up from the worker rebuilds the scene and draws them.
    auto shown = [&] {
      return s.live.results() && s.live.results()->revision == s.doc.revision() && s.live.results()->analysis &&
             s.canvas.scene_revision == s.doc.revision() &&
             s.canvas.scene_results.analysis == s.live.results()->analysis.get();
    };
    auto arrived = t0;
    bool seen = false;
    do {
      const auto before = std::chrono::steady_clock::now();
      const bool had = s.live.results() && s.live.results()->revision == s.doc.revision() && s.live.results()->analysis;
      h->draw();
      ++frames;
      if (!seen && !had && s.live.results() && s.live.results()->revision == s.doc.revision() && s.live.results()->analysis)
        seen = true, arrived = before;  // this frame took them up
    } while (!shown());
    const auto t1 = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
    to_results += std::chrono::duration<double>(arrived - t0).count();
    redraw += std::chrono::duration<double>(t1 - arrived).count();
    analysis += s.live.results()->analysis_seconds;
  }
  state.counters["frames"] = benchmark::Counter(frames, benchmark::Counter::kAvgIterations);
  // Where the time goes (ms): the worker's analysis; from the edit to the start of the frame that takes its
  // results up; and that frame, which rebuilds the scene and draws it.
  state.counters["to_results_ms"] = benchmark::Counter(1e3 * to_results, benchmark::Counter::kAvgIterations);
  state.counters["redraw_ms"] = benchmark::Counter(1e3 * redraw, benchmark::Counter::kAvgIterations);
  state.counters["analysis_ms"] = benchmark::Counter(1e3 * analysis, benchmark::Counter::kAvgIterations);
  s.settings.montecarlo_episodes = episodes;
}
BENCHMARK(BM_DistributionCentreMarkerDragToEllipses)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(20);

}  // namespace

BENCHMARK_MAIN();
