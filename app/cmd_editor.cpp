// waymark editor [PROJECT] [--size WxH] [--screenshot OUT.png --frames N] [--no-config]
// waymark screenshot PROJECT -o OUT.png [--size WxH] [--episodes N]
// The desktop editor in a GLFW window, and the same editor frame rendered offscreen for documentation
// and CI (no display needed).
#include <cstdlib>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "core/base/error.hpp"
#include "core/scene/view.hpp"
#ifdef WAYMARK_HAVE_UI
#include "ui/editor/run.hpp"
#include "ui/render/render_error.hpp"
#endif

namespace waymark::app {
namespace {

struct EditorArgs {
  std::string project, size, screenshot;
  int frames = 0;
  bool no_config = false;
};

struct ScreenshotArgs {
  std::string project, out, size = "1600x1000";
  long long episodes = 200;
  double wait = 20.0;
};

#ifdef WAYMARK_HAVE_UI
bool have_display() {
  auto set = [](const char* v) {
    const char* s = std::getenv(v);
    return s && *s;
  };
  return set("DISPLAY") || set("WAYLAND_DISPLAY");
}
#endif

}  // namespace

void register_editor(CLI::App& app) {
  auto* sub = app.add_subcommand("editor", "Open the desktop editor (needs a display; see also 'screenshot')");
  auto a = std::make_shared<EditorArgs>();
  sub->add_option("project", a->project, "Project file (.json) to open");
  sub->add_option("--size", a->size, "Window size WxH (default: the last one, from settings.json)");
  sub->add_option("--screenshot", a->screenshot,
                  "Write the window's pixels to this PNG after --frames frames, then quit");
  sub->add_option("--frames", a->frames, "Frames to run before the screenshot (or before quitting)")
      ->check(CLI::Range(0, 1000000));
  sub->add_flag("--no-config", a->no_config, "Do not read or write ~/.config/waymark (settings, recovery)");
  add_command(app, sub, [a]() -> int {
#ifdef WAYMARK_HAVE_UI
    if (!have_display()) {
      std::cerr
          << "waymark editor: no display (DISPLAY and WAYLAND_DISPLAY are unset).\n"
             "  Run it on a desktop, under 'xvfb-run -a waymark editor ...', or use the headless commands:\n"
             "  'waymark screenshot PROJECT -o OUT.png' (the editor window) or 'waymark render PROJECT -o OUT.png'.\n";
      return exit_render;
    }
    editor::WindowOptions o;
    if (!a->project.empty()) o.project = a->project;
    if (!a->screenshot.empty()) o.screenshot = a->screenshot;
    o.frames = a->frames;
    o.use_config = !a->no_config;
    if (!a->size.empty()) {
      const auto s = scene::parse_size(a->size);
      o.width = s.x();
      o.height = s.y();
    }
    try {
      return editor::run_window(o);
    } catch (const render::RenderError& e) {
      std::cerr << "waymark editor: " << e.what() << "\n";
      return exit_render;
    }
#else
    std::cerr << "waymark editor: this build has no editor (configured with WAYMARK_BUILD_UI=OFF)\n";
    return exit_render;
#endif
  });

  auto* shot = app.add_subcommand("screenshot", "Render the whole editor window (panels included) to a PNG, headless");
  auto b = std::make_shared<ScreenshotArgs>();
  shot->add_option("project", b->project, "Project file (.json)")->required();
  shot->add_option("-o,--output", b->out, "PNG to write")->required();
  shot->add_option("--size", b->size, "Window size WxH (default 1600x1000)");
  shot->add_option("--episodes", b->episodes, "Monte Carlo episodes to run before the picture (0: none)")
      ->check(CLI::Range(0LL, 10'000'000LL));
  shot->add_option("--wait", b->wait, "Seconds to wait at most for the results")->check(CLI::Range(0.0, 3600.0));
  add_command(app, shot, [b]() -> int {
#ifdef WAYMARK_HAVE_UI
    editor::ScreenshotOptions o;
    o.project = b->project;
    o.output = b->out;
    const auto s = scene::parse_size(b->size);
    o.width = s.x();
    o.height = s.y();
    o.montecarlo_episodes = b->episodes;
    o.wait_s = b->wait;
    try {
      editor::write_screenshot(o);
      std::cout << o.output.string() << " " << o.width << "x" << o.height << "\n";
      return exit_ok;
    } catch (const render::RenderError& e) {
      std::cerr << "waymark screenshot: " << e.what() << "\n";
      return exit_render;
    }
#else
    std::cerr << "waymark screenshot: this build has no renderer (configured with WAYMARK_BUILD_UI=OFF)\n";
    return exit_render;
#endif
  });
}

}  // namespace waymark::app
