// The window backend: GLFW with an OpenGL 3.3 core context. Hidden unless asked, so the same code path
// renders offscreen on a desktop (into our own framebuffer objects) and opens the editor's window.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

#include "ui/render/gl_context.hpp"
#include "ui/render/render_error.hpp"

namespace waymark::render {
namespace {

std::string& last_glfw_error() {
  static thread_local std::string e;
  return e;
}

void on_glfw_error(int code, const char* text) {
  last_glfw_error() = "GLFW error " + std::to_string(code) + ": " + (text ? text : "");
}

class GlfwContext final : public GlContext {
 public:
  GlfwContext(GLFWwindow* w, std::string desc) : window_(w), description_(std::move(desc)) {}
  ~GlfwContext() override {
    glfwDestroyWindow(window_);
    // glfwTerminate stays with the process: the editor may still own other windows.
  }
  void make_current() override { glfwMakeContextCurrent(window_); }
  const std::string& description() const override { return description_; }
  GLFWwindow* window() const override { return window_; }

 private:
  GLFWwindow* window_;
  std::string description_;
};

}  // namespace

std::unique_ptr<GlContext> create_window_context(const ContextRequest& r) {
  glfwSetErrorCallback(on_glfw_error);
  last_glfw_error().clear();
  if (!glfwInit())
    throw RenderError("window backend: glfwInit failed (" + last_glfw_error() +
                      "); is a display server running (DISPLAY / WAYLAND_DISPLAY)?");
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, r.visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* w = glfwCreateWindow(r.window_width, r.window_height, r.title.c_str(), nullptr, nullptr);
  if (!w)
    throw RenderError("window backend: no OpenGL 3.3 core window (" + last_glfw_error() +
                      "); install a GL driver (Debian: libgl1-mesa-dri libglx-mesa0)");
  glfwMakeContextCurrent(w);
  return std::make_unique<GlfwContext>(w, "GLFW window, " + describe_current_gl());
}

}  // namespace waymark::render
