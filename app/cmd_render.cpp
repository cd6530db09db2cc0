// waymark render PROJECT -o OUT.png [--size WxH] [--scale PX_PER_M] [--view fit|x0,y0,x1,y1]
//                [--layers LIST] [--ellipse-every K] [--samples N] [--headless | --backend B]
// The scene of core/scene drawn by the GL renderer into an offscreen framebuffer, written as PNG.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "core/base/error.hpp"
#include "core/base/input_files.hpp"
#include "core/base/json_reader.hpp"
#include "core/estimation/analysis.hpp"
#include "core/imports/floorplan_files.hpp"
#include "core/scene/build.hpp"
#ifdef WAYMARK_HAVE_UI
#include "ui/render/image.hpp"
#include "ui/render/offscreen.hpp"
#include "ui/render/render_error.hpp"
#endif

namespace waymark::app {
namespace {

struct RenderArgs {
  std::string path, out, size = "1920x1080", view = "fit", layers = "default", backend = "auto", validation;
  std::string sight_of, sight_from;
  double scale = 0.0;
  int samples = 4, ellipse_every = 10;
  bool headless = false, verbose = false;
};

// The view from --view/--scale/--size: a given scale sizes the image to the content when --size is absent.
scene::View choose_view(const RenderArgs& a, bool size_given, const scene::SceneInput& in,
                        const scene::LayerSet& layers, scene::BuildOptions& bo) {
  const auto spec = scene::parse_view_spec(a.view);
  const Eigen::Vector4d rect = spec.fit ? scene::content_bounds(in) : spec.rect;
  Eigen::Vector2i size = scene::parse_size(a.size);
  if (a.scale > 0 && !size_given) {
    // Image just large enough for the rectangle at this scale, plus margins and the panel.
    bo.px = 1.0f;
    const double margin = spec.fit ? 2 * 48.0 : 0.0;
    const double panel = scene::panel_width(in, layers, bo);
    size = {static_cast<int>(std::ceil((rect[2] - rect[0]) * a.scale + margin + (panel > 0 ? panel + 24 : 0))),
            static_cast<int>(std::ceil((rect[3] - rect[1]) * a.scale + margin))};
    size = size.cwiseMax(Eigen::Vector2i(64, 64)).cwiseMin(Eigen::Vector2i(16384, 16384));
    scene::check_pixels(size, "--scale: the drawing at this scale");
  }
  // Print sizes: line widths and text grow with the image (1x at 1080 lines).
  bo.px = static_cast<float>(std::max(1.0, std::min(size.x(), size.y()) / 1080.0));
  if (a.scale > 0) return scene::View::at_scale(rect, a.scale, size.x(), size.y(), scene::panel_width(in, layers, bo));
  if (spec.fit) return scene::default_view(in, layers, bo, size.x(), size.y());
  return scene::View::fit(spec.rect, size.x(), size.y());
}

}  // namespace

void register_render(CLI::App& app) {
  auto* sub =
      app.add_subcommand("render", "Draw the project and its guarantee to a PNG, headless (no display, no GPU)");
  auto a = std::make_shared<RenderArgs>();
  sub->add_option("project", a->path, "Project file (.json)")->required();
  sub->add_option("-o,--output", a->out, "PNG to write")->required();
  auto* size = sub->add_option("--size", a->size, "Image size WxH in pixels (default 1920x1080)");
  sub->add_option("--scale", a->scale, "Pixels per metre (default: fit the view)")->check(CLI::Range(0.01, 100000.0));
  sub->add_option("--view", a->view, "'fit' or the world rectangle x0,y0,x1,y1 in metres");
  sub->add_option("--layers", a->layers,
                  "Comma list of layers: floorplan, grid, regions, fov, ellipses, trajectories, failures, landmarks, "
                  "formation, scale, legend, title; or default/all/none, with +name/-name to change the default");
  sub->add_option("--ellipse-every", a->ellipse_every, "Draw the ellipse of every k-th step (1: all)")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--samples", a->samples, "MSAA samples (1: ImGui's anti-aliasing only)")->check(CLI::Range(1, 64));
  sub->add_option("--validation", a->validation, "A 'validate --json' result whose p_MC the title block shows");
  sub->add_option("--sight-of", a->sight_of,
                  "A landmark id or number: draw where it is seen from (its view less the shadows of walls and racks)");
  sub->add_option("--sight-from", a->sight_from, "A point x,y in metres: draw the landmarks it sees and those hidden");
  sub->add_flag("--headless", a->headless, "Force EGL (no window even where a display exists)");
  sub->add_option("--backend", a->backend, "auto, window or egl");
  sub->add_flag("-v,--verbose", a->verbose, "Print which GL backend and font were used");
  add_command(app, sub, [a, size]() -> int {
    const auto loaded = load_project_reporting(a->path);
    const auto& p = loaded.project;
    const auto analysis = estimation::analyze(p);
    auto in = scene::input_from_project(p, &analysis);
    if (p.floorplan) in.floorplan_picture = imports::floorplan_picture(*p.floorplan, a->path);
    if (!a->validation.empty()) {
      base::note_input(a->validation);
      std::ifstream f(a->validation);
      const nlohmann::json j = base::parse_json(f, a->validation);
      in.montecarlo = project::read_montecarlo_summary(j);
      if (!in.montecarlo) throw Error(a->validation + ": no p_mc in it");
    }
    if (!a->sight_of.empty()) {
      for (size_t i = 0; i < p.landmarks.size() && !in.sight_landmark; ++i)
        if (p.landmarks[i].id == a->sight_of || std::to_string(p.landmarks[i].number) == a->sight_of)
          in.sight_landmark = static_cast<int>(i);
      if (!in.sight_landmark) throw Error("--sight-of: no landmark with id or number \"" + a->sight_of + "\"");
    }
    if (!a->sight_from.empty()) {
      double x = 0.0, y = 0.0;
      char tail = 0;
      if (std::sscanf(a->sight_from.c_str(), "%lf,%lf%c", &x, &y, &tail) != 2 || !std::isfinite(x) || !std::isfinite(y))
        throw Error("--sight-from: expected x,y in metres, got \"" + a->sight_from + "\"");
      in.sight_point = Eigen::Vector2d(x, y);
    }
    const auto layers = scene::parse_layers(a->layers);
    scene::BuildOptions bo;
    bo.ellipse_every = a->ellipse_every;
    const auto view = choose_view(*a, size->count() > 0, in, layers, bo);
    const auto s = scene::build_scene(in, view, layers, bo);
    if (s.labels_left_out > 0)
      std::cerr << "note: " << s.labels_left_out
                << " labels left out where they would overlap (a larger --size shows more)\n";
#ifdef WAYMARK_HAVE_UI
    try {
      render::RenderOptions ro;
      ro.backend = a->headless ? render::Backend::egl : render::backend_from_string(a->backend);
      ro.samples = a->samples;
      render::OffscreenRenderer renderer(ro);
      if (a->verbose) std::cerr << "renderer: " << renderer.description() << "\n";
      const auto img = renderer.render(s, view);
      render::write_png(img, a->out);
      std::cout << a->out << " " << img.width << "x" << img.height << "\n";
      return exit_ok;
    } catch (const render::RenderError& e) {
      std::cerr << "waymark render: " << e.what() << "\n";
      return exit_render;
    }
#else
    (void)s;
    std::cerr << "waymark render: this build has no renderer (configured with WAYMARK_BUILD_UI=OFF)\n";
    return exit_render;
#endif
  });
}

}  // namespace waymark::app
