#include "ui/editor/run.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cmath>
#include <iostream>
#include <utility>

#include "core/imports/floorplan_files.hpp"
#include "ui/editor/editor_app.hpp"
#include "ui/editor/input_queue.hpp"
#include "ui/render/fonts.hpp"
#include "ui/render/gl.hpp"
#include "ui/render/gl_context.hpp"
#include "ui/render/image.hpp"
#include "ui/render/offscreen.hpp"

namespace waymark::editor {
namespace {

// Fonts rasterised at the monitor's scale (sharp text on high-DPI screens), not stretched afterwards.
void rebuild_fonts(float scale, bool backend_ready) {
  ImGuiIO& io = ImGui::GetIO();
  if (backend_ready) ImGui_ImplOpenGL3_DestroyFontsTexture();
  io.Fonts->Clear();
  render::load_scene_fonts(io.Fonts, scale);
  io.FontGlobalScale = 1.0f;
  if (backend_ready) ImGui_ImplOpenGL3_CreateFontsTexture();
}

render::Image read_back(int w, int h) {
  render::Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<size_t>(w) * h * 4);
  std::vector<std::uint8_t> rows(img.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  for (int y = 0; y < h; ++y)  // GL's first row is the bottom one
    std::copy_n(&rows[static_cast<size_t>(h - 1 - y) * w * 4], static_cast<size_t>(w) * 4,
                &img.rgba[static_cast<size_t>(y) * w * 4]);
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

InputQueue* of(GLFWwindow* w) { return static_cast<InputQueue*>(glfwGetWindowUserPointer(w)); }

// GLFW's events into the editor's queue (input_queue.hpp); the window's user pointer is the queue.
void install_input_queue(GLFWwindow* win, InputQueue* q) {
  glfwSetWindowUserPointer(win, q);
  glfwSetKeyCallback(win, [](GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_REPEAT) of(w)->push({InputEvent::Kind::key, key, action == GLFW_PRESS});
  });
  glfwSetCharCallback(win, [](GLFWwindow* w, unsigned c) {
    of(w)->push({InputEvent::Kind::character, static_cast<int>(c)});
  });
  glfwSetMouseButtonCallback(win, [](GLFWwindow* w, int button, int action, int) {
    of(w)->push({InputEvent::Kind::button, button, action == GLFW_PRESS});
  });
  glfwSetCursorPosCallback(win, [](GLFWwindow* w, double x, double y) {
    of(w)->push({InputEvent::Kind::move, 0, false, static_cast<float>(x), static_cast<float>(y)});
  });
  glfwSetCursorEnterCallback(win, [](GLFWwindow* w, int entered) {
    if (!entered) of(w)->push({InputEvent::Kind::leave});
  });
  glfwSetWindowFocusCallback(win, [](GLFWwindow* w, int focused) {
    if (!focused) of(w)->push({InputEvent::Kind::unfocus});
  });
  glfwSetScrollCallback(win, [](GLFWwindow* w, double dx, double dy) {
    of(w)->push({InputEvent::Kind::scroll, 0, false, static_cast<float>(dx), static_cast<float>(dy)});
  });
}

}  // namespace

void apply_style(float scale) {
  ImGuiStyle style;
  ImGui::StyleColorsLight(&style);
  // Menus, popups and tooltips opaque: the light style's 0.98 let the canvas's text show through (issue 47).
  for (const ImGuiCol c : {ImGuiCol_PopupBg, ImGuiCol_MenuBarBg, ImGuiCol_WindowBg, ImGuiCol_ChildBg})
    if (style.Colors[c].w > 0.0f) style.Colors[c].w = 1.0f;
  style.WindowRounding = 0.0f;
  style.FrameRounding = 2.0f;
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
}

namespace {

// ImGui on the window, at the settings' scale, else the monitor's; returns the scale.
float init_imgui(GLFWwindow* win, EditorApp& app, InputQueue& input) {
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is fixed; window size lives in settings.json
  float sx = 1.0f, sy = 1.0f;
  glfwGetWindowContentScale(win, &sx, &sy);
  const float ui_scale = app.state().settings.ui_scale;
  const float scale = ui_scale > 0 ? ui_scale : std::max(1.0f, sx);
  rebuild_fonts(scale, false);
  apply_style(scale);
  app.set_ui_scale(scale);
  ImGui_ImplGlfw_InitForOpenGL(win, false);  // the editor queues GLFW's events itself
  install_input_queue(win, &input);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  return scale;
}

// A move to a monitor of another scale: rebuild the fonts at the new size.
void follow_content_scale(GLFWwindow* win, EditorApp& app, float& scale) {
  float sx = 1.0f, sy = 1.0f;
  glfwGetWindowContentScale(win, &sx, &sy);
  if (app.state().settings.ui_scale > 0 || std::abs(std::max(1.0f, sx) - scale) <= 0.01f) return;
  scale = std::max(1.0f, sx);
  rebuild_fonts(scale, true);
  apply_style(scale);
  app.set_ui_scale(scale);
}

// One frame of ImGui, the editor and GL, not yet swapped; returns the framebuffer's size.
std::pair<int, int> draw_frame(GLFWwindow* win, EditorApp& app, InputQueue& input) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  input.apply(ImGui::GetIO());  // after the backend: the queue's mouse and keys, not the state polled at this instant
  ImGui::NewFrame();
  app.frame(glfwGetTime());
  ImGui::Render();
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(win, &fw, &fh);
  glViewport(0, 0, fw, fh);
  glClearColor(window_background.r / 255.0f, window_background.g / 255.0f, window_background.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return {fw, fh};
}

// Frames until the editor quits (closing the window asks it first), o.frames are drawn, or the screenshot is taken.
void main_loop(const WindowOptions& o, GLFWwindow* win, EditorApp& app, InputQueue& input, float scale) {
  auto& st = app.state();
  std::string title = st.doc.title();
  glfwSetWindowTitle(win, ("Waymark - " + title).c_str());
  for (int frame = 0; !app.should_quit(); ++frame) {
    glfwPollEvents();
    if (glfwWindowShouldClose(win)) {
      glfwSetWindowShouldClose(win, GLFW_FALSE);  // the prompt decides
      app.request_quit();
    }
    follow_content_scale(win, app, scale);
    const bool last = o.screenshot && frame + 1 >= std::max(o.frames, 2);
    if (last) st.live.worker().wait_for(st.doc.revision(), session::Stage::montecarlo, 20.0);  // capture with results shown
    const auto [fw, fh] = draw_frame(win, app, input);
    if (last) {
      render::write_png(read_back(fw, fh), *o.screenshot);
      std::cout << o.screenshot->string() << " " << fw << "x" << fh << "\n";
      return;
    }
    glfwSwapBuffers(win);
    if (st.doc.title() != title) {
      title = st.doc.title();
      glfwSetWindowTitle(win, ("Waymark - " + title).c_str());
    }
    if (o.frames > 0 && !o.screenshot && frame + 1 >= o.frames) return;
  }
}

}  // namespace

int run_window(const WindowOptions& o) {
  AppOptions ao;
  if (o.use_config) {
    ao.settings_path = document::default_settings_path();
    ao.recovery_path = document::default_recovery_path();
  }
  EditorApp app(ao);
  auto& st = app.state();
  render::ContextRequest req;
  req.backend = render::Backend::window;
  req.visible = true;
  req.window_width = o.width.value_or(st.settings.window_width);
  req.window_height = o.height.value_or(st.settings.window_height);
  req.title = "Waymark";
  auto gl = render::create_window_context(req);  // throws RenderError without a display
  GLFWwindow* win = gl->window();
  glfwSwapInterval(1);

  ImGuiContext* ctx = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx);
  InputQueue input;
  const float scale = init_imgui(win, app, input);
  if (o.project) {
    try {
      app.open(*o.project);
    } catch (const std::exception& e) {
      panels::notify(st, e.what(), true);
    }
  }
  main_loop(o, win, app, input, scale);
  int ww = 0, wh = 0;
  glfwGetWindowSize(win, &ww, &wh);
  if (ww > 0 && wh > 0) st.settings.window_width = ww, st.settings.window_height = wh;
  if (st.doc.path().empty() == false) document::add_recent(st.settings, st.doc.path());
  app.shutdown();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(ctx);
  return 0;
}

void write_screenshot(const ScreenshotOptions& o) {
  render::RenderOptions ro;
  ro.samples = 1;  // as the window: the canvas is copied in by a framebuffer blit, which needs one sample
  render::OffscreenRenderer r(ro);
  EditorApp app;  // no settings or recovery files: a screenshot must not depend on the user's config
  app.state().settings.montecarlo_episodes = o.montecarlo_episodes;
  app.open(o.project);
  if (const auto& plan = app.state().doc.project().floorplan)  // decoded now: the canvas finds it ready
    app.state().canvas.pictures.floorplan_picture(*plan, o.project, true);
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(r.imgui_context());
  apply_style(1.0f);
  ImGui::SetCurrentContext(previous);
  auto frame = [&] { app.frame(0.0); };
  r.render_frame(o.width, o.height, frame, window_background);  // submits the snapshot, lays the windows out
  app.state().live.worker().wait_for(app.state().doc.revision(), session::Stage::done, o.wait_s);
  r.render_frame(o.width, o.height, frame, window_background);
  const auto img = r.render_frame(o.width, o.height, frame, window_background);
  render::write_png(img, o.output);
}

}  // namespace waymark::editor
