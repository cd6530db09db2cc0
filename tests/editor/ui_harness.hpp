#pragma once
// Drives the editor headlessly: frames rendered by OffscreenRenderer over EGL, input fed through ImGui's io.
#include <imgui.h>

#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ui/editor/editor_app.hpp"
#include "ui/editor/run.hpp"
#include "ui/panels/probe.hpp"
#include "ui/render/offscreen.hpp"

// A test that needs the harness skips where no GL context can be had.
#define START_OR_SKIP(h) \
  if (!(h).start()) GTEST_SKIP() << "no EGL/GL context here"

namespace waymark::testing {

// The project most UI tests open.
inline const std::string t1 = std::string(WAYMARK_SOURCE_DIR) + "/projects/t1-figure-eight-range-bearing.json";

struct UiHarness {
  std::unique_ptr<render::OffscreenRenderer> renderer;
  std::unique_ptr<editor::EditorApp> app;
  int width = 1280, height = 800;
  double t = 0.0;
  render::Image last;
  // The controls the panels reported in the last frame (panels::record_item), by name, in drawing order.
  std::map<std::string, std::vector<panels::ItemRect>> items;

  UiHarness() = default;
  UiHarness(const UiHarness&) = delete;
  UiHarness& operator=(const UiHarness&) = delete;
  ~UiHarness() { panels::set_item_recorder(nullptr); }

  // Returns false (test should skip) when no GL context can be had.
  bool start() {
    try {
      render::RenderOptions o;
      o.backend = render::Backend::egl;
      o.samples = 1;
      renderer = std::make_unique<render::OffscreenRenderer>(o);
    } catch (const std::exception&) {
      return false;
    }
    with_io([](ImGuiIO&) { editor::apply_style(1.0f); });
    panels::set_item_recorder([this](const std::string& name, const panels::ItemRect& r) {
      items[name].push_back(r);
    });  // the window's and the screenshot's look
    editor::AppOptions ao;
    ao.montecarlo_threads = 1;
    app = std::make_unique<editor::EditorApp>(ao);
    app->state().settings.montecarlo_episodes = 20;
    return true;
  }
  void frame() {
    items.clear();
    last = renderer->render_frame(
        width, height, [&] { app->frame(t); }, waymark::editor::window_background);
    t += 1.0 / 60.0;
  }
  // A frame without the read-back (glFinish'ed): what a window's frame costs before the swap.
  void draw() {
    items.clear();
    renderer->draw_frame(
        width, height, [&] { app->frame(t); }, waymark::editor::window_background);
    t += 1.0 / 60.0;
  }
  template <class F>
  void with_io(F f) {
    ImGuiContext* prev = ImGui::GetCurrentContext();
    ImGui::SetCurrentContext(renderer->imgui_context());
    f(ImGui::GetIO());
    ImGui::SetCurrentContext(prev);
  }
  void mouse(const ImVec2& p, bool down) {
    with_io([&](ImGuiIO& io) {
      io.MousePos = p;
      io.MouseDown[0] = down;
    });
    frame();
  }
  void key(int k, bool ctrl = false) {
    with_io([&](ImGuiIO& io) {
      io.KeysDown[k] = true;
      io.KeyCtrl = ctrl;
    });
    frame();
    with_io([&](ImGuiIO& io) {
      io.KeysDown[k] = false;
      io.KeyCtrl = false;
    });
    frame();
  }
  // Frames until the results of the document's revision hold an analysis, for up to `seconds` by the
  // clock (the worker's speed, not a frame count, decides).
  bool wait_for_analysis(double seconds = 10.0) {
    auto& s = app->state();
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!(s.live.results() && s.live.results()->revision == s.doc.revision() && s.live.results()->analysis)) {
      if (std::chrono::steady_clock::now() > until) return false;
      draw();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }
  // Screen position of a world point on the canvas (as of the last frame).
  ImVec2 screen(const Eigen::Vector2d& w) const {
    const auto px = app->state().canvas.view.to_pixel(w);
    const auto& l = app->layout();
    return {l.canvas_pos.x() + static_cast<float>(px.x()), l.canvas_pos.y() + static_cast<float>(px.y())};
  }
  // A click in the middle of a rectangle the UI recorded (x0, y0, x1, y1 on the screen), such as a button.
  void press(const std::array<float, 4>& r) {
    const ImVec2 at{0.5f * (r[0] + r[2]), 0.5f * (r[1] + r[3])};
    mouse(at, false);
    mouse(at, true);
    mouse(at, false);
  }
  void click(const Eigen::Vector2d& w) {
    mouse(screen(w), false);
    mouse(screen(w), true);
    mouse(screen(w), false);
  }
  void drag(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int steps = 6) {
    mouse(screen(a), false);
    mouse(screen(a), true);
    for (int i = 1; i <= steps; ++i) mouse(screen(a + (b - a) * (double(i) / steps)), true);
    mouse(screen(b), false);
  }
};

}  // namespace waymark::testing
