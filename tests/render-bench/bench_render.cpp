// Render benchmarks (issue 6): T4 with every ellipse at 3840x2160 into a PNG-ready image (target < 2 s
// with the software renderer), and the editor canvas frame at 1920x1080 (target < 16 ms): scene build,
// draw lists and GL draw, without the read-back an editor frame does not do. On llvmpipe every filled
// pixel is a textured, blended fragment: full-screen fills dominate, so the canvas is cleared to the
// background colour rather than filled (DrawOptions::background = false), as an editor can do too.
#include <benchmark/benchmark.h>
#include <imgui.h>

#include <iostream>
#include <map>
#include <memory>

#include "core/estimation/analysis.hpp"
#include "core/project/project_file.hpp"
#include "core/scene/build.hpp"
#include "ui/render/draw_scene.hpp"
#include "ui/render/offscreen.hpp"

using namespace waymark;

namespace {

struct T4 {
  project::Project p;
  estimation::ProjectAnalysis a;
  scene::SceneInput in;
  T4() : p(project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t4-sweep-range-bearing.json").project) {
    a = estimation::analyze(p);
    in = scene::input_from_project(p, &a);
  }
};

T4& t4() {
  static T4 t;
  return t;
}

// The distribution centre, 240 m x 160 m with 1,651 markers: the editor's site-scale canvas.
struct Site {
  project::Project p;
  estimation::ProjectAnalysis a;
  scene::SceneInput in;
  Site()
      : p(project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/distribution-centre-240x160.json")
              .project) {
    a = estimation::analyze(p);
    in = scene::input_from_project(p, &a);
  }
};

Site& site() {
  static Site s;
  return s;
}

// One renderer per MSAA setting (4x for prints; the editor's window relies on ImGui's anti-aliasing).
render::OffscreenRenderer& renderer(int samples = 4) {
  static std::map<int, std::unique_ptr<render::OffscreenRenderer>> rs;
  auto& r = rs[samples];
  if (!r) {
    render::RenderOptions o;
    o.backend = render::Backend::egl;
    o.samples = samples;
    r = std::make_unique<render::OffscreenRenderer>(o);
    std::cerr << "renderer: " << r->description() << "\n";
  }
  return *r;
}

void BM_RenderT4AllEllipses4K(benchmark::State& state) {
  auto& d = t4();
  auto& r = renderer();
  scene::BuildOptions bo;
  bo.ellipse_every = 1;
  bo.px = 2.0f;
  const auto layers = scene::LayerSet::defaults();
  for (auto _ : state) {
    const scene::View v = scene::default_view(d.in, layers, bo, 3840, 2160);
    const auto s = scene::build_scene(d.in, v, layers, bo);
    const auto img = r.render(s, v);
    benchmark::DoNotOptimize(img.rgba.data());
    state.counters["items"] = static_cast<double>(s.item_count());
  }
}
BENCHMARK(BM_RenderT4AllEllipses4K)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_CanvasFrameT4_1080p(benchmark::State& state) {
  auto& d = t4();
  auto& r = renderer(static_cast<int>(state.range(1)));
  scene::BuildOptions bo;
  bo.ellipse_every = static_cast<int>(state.range(0));
  bo.grid_everywhere = true;
  const auto layers = scene::LayerSet::defaults();
  scene::View v = scene::default_view(d.in, layers, bo, 1920, 1080);
  for (auto _ : state) {
    v.centre.x() += 1e-3;  // a pan: the view-dependent layers change every frame
    const auto s = scene::build_scene(d.in, v, layers, bo);
    r.draw_frame(1920, 1080, [&] {
      render::DrawOptions o;
      o.background = false;  // draw_frame clears to white, the scene's background
      render::draw_scene(ImGui::GetBackgroundDrawList(), s, v, o);
      state.counters["vertices"] = static_cast<double>(ImGui::GetBackgroundDrawList()->VtxBuffer.Size);
    });
  }
}
// Args: every k-th ellipse, MSAA samples.
BENCHMARK(BM_CanvasFrameT4_1080p)
    ->Args({10, 1})
    ->Args({1, 1})
    ->Args({10, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

// Where a canvas frame's time goes: T4 with every ellipse, one layer at a time (arg: scene::LayerId).
void BM_CanvasLayerT4_1080p(benchmark::State& state) {
  auto& d = t4();
  auto& r = renderer(1);
  scene::BuildOptions bo;
  bo.ellipse_every = 1;
  bo.grid_everywhere = true;
  const auto id = static_cast<scene::LayerId>(state.range(0));
  state.SetLabel(std::string(scene::layer_name(id)));
  scene::LayerSet layers = scene::LayerSet::none();
  layers.set(id);
  scene::View v = scene::default_view(d.in, scene::LayerSet::defaults(), bo, 1920, 1080);
  for (auto _ : state) {
    v.centre.x() += 1e-3;
    const auto s = scene::build_scene(d.in, v, layers, bo);
    r.draw_frame(1920, 1080, [&] {
      render::DrawOptions o;
      o.background = false;
      render::draw_scene(ImGui::GetBackgroundDrawList(), s, v, o);
      state.counters["vertices"] = static_cast<double>(ImGui::GetBackgroundDrawList()->VtxBuffer.Size);
    });
  }
}
BENCHMARK(BM_CanvasLayerT4_1080p)->DenseRange(0, scene::layer_count - 1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Where the distribution centre's canvas redraw goes, one layer at a time (arg: scene::LayerId; -1: all
// the editor's default layers): the scene build alone, then build and draw.
void site_layer(benchmark::State& state, bool draw) {
  auto& d = site();
  auto& r = renderer(1);
  scene::BuildOptions bo;
  bo.grid_everywhere = true;
  scene::LayerSet layers = scene::LayerSet::defaults();
  if (state.range(0) >= 0) {
    const auto id = static_cast<scene::LayerId>(state.range(0));
    state.SetLabel(std::string(scene::layer_name(id)));
    layers = scene::LayerSet::none();
    layers.set(id);
  } else {
    state.SetLabel("all");
  }
  const scene::View v = scene::default_view(d.in, scene::LayerSet::defaults(), bo, 1500, 900);
  for (auto _ : state) {
    const auto s = scene::build_scene(d.in, v, layers, bo);
    if (draw)
      r.draw_frame(1500, 900, [&] {
        render::DrawOptions o;
        o.background = false;
        render::draw_scene(ImGui::GetBackgroundDrawList(), s, v, o);
      });
    state.counters["items"] = static_cast<double>(s.item_count());
  }
}
void BM_SiteSceneBuild(benchmark::State& state) { site_layer(state, false); }
void BM_SiteCanvasLayer(benchmark::State& state) { site_layer(state, true); }
BENCHMARK(BM_SiteSceneBuild)->DenseRange(-1, scene::layer_count - 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SiteCanvasLayer)->DenseRange(-1, scene::layer_count - 1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The floor: clearing and resolving an empty 1080p frame on this GL.
void BM_EmptyFrame1080p(benchmark::State& state) {
  auto& r = renderer(static_cast<int>(state.range(0)));
  for (auto _ : state) r.draw_frame(1920, 1080, [] {});
}
BENCHMARK(BM_EmptyFrame1080p)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.5);

}  // namespace

BENCHMARK_MAIN();
