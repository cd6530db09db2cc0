// Editor benchmarks (issue 7): the frame time with T4 loaded and a Monte Carlo run going, at 1920x1080,
// and the delay from an edit to its new ellipses on screen for T1. Offscreen over EGL (the software
// renderer here); a frame includes reading the pixels back, so it is an upper bound of a window's frame.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "tests/editor/ui_harness.hpp"
#include "ui/editor/edits.hpp"

using Clock = std::chrono::steady_clock;
static double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }
static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

int main() {
  const std::string dir = std::string(WAYMARK_SOURCE_DIR) + "/projects/";
  waymark::testing::UiHarness h;
  if (!h.start()) {
    std::printf("no GL context: skipped\n");
    return 0;
  }
  std::printf("renderer: %s\n", h.renderer->description().c_str());
  auto& s = h.app->state();
  // 1. T4 with Monte Carlo going.
  h.width = 1920;
  h.height = 1080;
  s.settings.montecarlo_episodes = 1'000'000;  // keeps the worker busy through the measurement
  h.app->open(dir + "t4-sweep-range-bearing.json");
  h.frame();
  s.worker->wait_for(s.doc.revision(), waymark::jobs::Stage::montecarlo, 60.0);
  std::vector<double> frame_ms, cpu_ms;
  for (int i = 0; i < 60; ++i) {
    const auto t0 = Clock::now();
    h.frame();
    frame_ms.push_back(ms(Clock::now() - t0));
  }
  // The UI thread's own work (the frame function, no GL), with the scene cache cold each time (a pan).
  for (int i = 0; i < 30; ++i) {
    s.canvas.view.centre.x() += 0.01;
    const auto t0 = Clock::now();
    h.frame();
    cpu_ms.push_back(ms(Clock::now() - t0));
  }
  const auto st = s.worker->status();
  std::printf("T4 1920x1080, Monte Carlo running (%s): frame median %.2f ms, max %.2f ms; while panning median %.2f ms\n",
              st.progress.detail.c_str(), median(frame_ms), *std::max_element(frame_ms.begin(), frame_ms.end()),
              median(cpu_ms));

  // 2. Edit -> new ellipses on screen, T1.
  h.width = 1600;
  h.height = 1000;
  s.settings.montecarlo_episodes = 1000;
  h.app->open(dir + "t1-figure-eight-range-bearing.json");
  h.frame();
  s.worker->wait_for(s.doc.revision(), waymark::jobs::Stage::montecarlo, 60.0);
  std::vector<double> delay;
  for (int i = 0; i < 20; ++i) {
    const auto t0 = Clock::now();
    s.doc.edit("Move landmark", [&](waymark::project::Project& p) {
      waymark::editor::move_landmark(p, 0, p.landmarks[0].position() + Eigen::Vector2d(i % 2 ? 0.05 : -0.05, 0));
    });
    int frames = 0;
    do {
      h.frame();
      ++frames;
    } while (!(s.results && s.results->revision == s.doc.revision() && s.results->analysis) && frames < 1000);
    delay.push_back(ms(Clock::now() - t0));
  }
  std::printf("T1 edit -> new ellipses drawn: median %.1f ms, max %.1f ms (frames included)\n", median(delay),
              *std::max_element(delay.begin(), delay.end()));
  return 0;
}
