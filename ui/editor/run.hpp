#pragma once
// Running the editor: in a GLFW window, or one offscreen frame written as a PNG (no display needed).
#include <filesystem>
#include <optional>
#include <string>

namespace waymark::editor {

struct WindowOptions {
  std::optional<std::filesystem::path> project;
  std::optional<std::filesystem::path> screenshot;  // write the window's pixels after `frames` frames, then quit
  int frames = 0;                                   // 0: run until closed
  std::optional<int> width, height;                 // default: the settings file's
  bool use_config = true;                           // settings and recovery files in the config directory
};

// The editor's look (Dear ImGui's light style, square windows) at a UI scale, into the current ImGui context.
void apply_style(float scale);

// Returns the exit code. Throws render::RenderError when no window can be opened (no display).
int run_window(const WindowOptions& o);

struct ScreenshotOptions {
  std::filesystem::path project, output;
  int width = 1600, height = 1000;
  double wait_s = 20.0;  // for the worker's results (analysis and Monte Carlo) before the frame is taken
  long long montecarlo_episodes = 200;
};

// The whole editor window (panels included) rendered offscreen by OffscreenRenderer::render_frame.
// Throws render::RenderError when no GL context can be had, waymark::Error for a bad project.
void write_screenshot(const ScreenshotOptions& o);

}  // namespace waymark::editor
