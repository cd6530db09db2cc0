// Render benchmarks (issue 6): T4 with every ellipse at 3840x2160 into a PNG-ready image (target < 2 s
// with the software renderer), and the editor canvas frame at 1920x1080 (target < 16 ms): scene build,
// draw lists and GL draw, without the read-back an editor frame does not do.
#include <benchmark/benchmark.h>
#include <imgui.h>

#include <iostream>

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

render::OffscreenRenderer& renderer() {
  static render::OffscreenRenderer r([] {
    render::RenderOptions o;
    o.backend = render::Backend::egl;
    return o;
  }());
  static bool said = (std::cerr << "renderer: " << r.description() << "\n", true);
  (void)said;
  return r;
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
BENCHMARK(BM_RenderT4AllEllipses4K)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_CanvasFrameT4_1080p(benchmark::State& state) {
  auto& d = t4();
  auto& r = renderer();
  scene::BuildOptions bo;
  bo.ellipse_every = static_cast<int>(state.range(0));
  bo.grid_everywhere = true;
  const auto layers = scene::LayerSet::defaults();
  scene::View v = scene::default_view(d.in, layers, bo, 1920, 1080);
  for (auto _ : state) {
    v.centre.x() += 1e-3;  // a pan: the view-dependent layers change every frame
    const auto s = scene::build_scene(d.in, v, layers, bo);
    r.draw_frame(1920, 1080, [&] { render::draw_scene(ImGui::GetBackgroundDrawList(), s, v); });
  }
}
BENCHMARK(BM_CanvasFrameT4_1080p)->Arg(10)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
