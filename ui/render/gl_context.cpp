#include "ui/render/gl_context.hpp"

#include <cstdlib>

#include "ui/render/gl.hpp"
#include "ui/render/render_error.hpp"

namespace waymark::render {

Backend backend_from_string(std::string_view s) {
  if (s == "auto" || s == "automatic") return Backend::automatic;
  if (s == "window" || s == "glfw") return Backend::window;
  if (s == "egl" || s == "headless") return Backend::egl;
  throw Error("unknown render backend '" + std::string(s) + "' (auto, window, egl)");
}

std::string describe_current_gl() {
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s ? s : "?");
  };
  return str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
}

std::unique_ptr<GlContext> create_context(const ContextRequest& request) {
  if (request.backend == Backend::egl) return create_egl_context();
  if (request.backend == Backend::window) return create_window_context(request);
  // auto: a window only where a display server is named; otherwise GLFW would fail noisily anyway.
  const bool display = std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
  std::string window_failure;
  if (display) {
    try {
      return create_window_context(request);
    } catch (const RenderError& e) {
      window_failure = e.what();
    }
  }
  try {
    return create_egl_context();
  } catch (const RenderError& e) {
    std::string msg = e.what();
    msg += display ? "\nbefore that, a window: " + window_failure
                   : "\nno window tried: neither DISPLAY nor WAYLAND_DISPLAY is set";
    throw RenderError(msg);
  }
}

}  // namespace waymark::render
