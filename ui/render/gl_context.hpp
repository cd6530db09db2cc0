#pragma once
// An OpenGL 3.3 core context from one of two backends chosen at run time (Polyscope's shape):
// a GLFW window (hidden for offscreen work) or EGL with no display at all.
#include <memory>
#include <string>
#include <string_view>

struct GLFWwindow;

namespace waymark::render {

enum class Backend {
  automatic,  // a window when a display is there and one opens, EGL otherwise
  window,     // GLFW (X11/Wayland)
  egl,        // headless: EGL device platform, then Mesa's surfaceless platform
};

// "auto", "window", "egl" (also "headless"); throws waymark::Error otherwise.
Backend backend_from_string(std::string_view s);

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  // What was opened, e.g. "EGL surfaceless (Mesa), llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile)".
  virtual const std::string& description() const = 0;
  // The window behind a window context (for ImGui_ImplGlfw), null for EGL.
  virtual GLFWwindow* window() const { return nullptr; }
};

struct ContextRequest {
  Backend backend = Backend::automatic;
  int window_width = 640, window_height = 480;  // window backend only
  bool visible = false;                         // show the window (the editor), or keep it hidden
  std::string title = "Waymark";
};

// Throws RenderError listing every attempt (backend, platform, device, what failed) and what to install.
std::unique_ptr<GlContext> create_context(const ContextRequest& request);

// Backends, each throwing RenderError with what it tried.
std::unique_ptr<GlContext> create_egl_context();
std::unique_ptr<GlContext> create_window_context(const ContextRequest& request);

// Appends "renderer, version" of the current context.
std::string describe_current_gl();

}  // namespace waymark::render
