#pragma once
// The editor as one ImGui frame function: menu, tools, canvas, panels, plots, status bar and dialogs,
// laid out in fixed rectangles (Debian's ImGui 1.86 has no docking). The same frame runs in the GLFW
// window (app/cmd_editor.cpp) and in OffscreenRenderer::render_frame (screenshots, headless UI tests).
#include <functional>
#include <filesystem>
#include <memory>

#include "core/scene/color.hpp"
#include "core/session/editor_jobs.hpp"
#include "ui/panels/state.hpp"

namespace waymark::editor {

// The panels draw no background of their own (they tile the window): the frame is cleared to this, the
// light style's window colour. Every frame's clear uses it (window, screenshot, UI tests).
inline constexpr scene::Color window_background{240, 240, 240, 255};

struct AppOptions {
  std::filesystem::path settings_path;  // empty: defaults, never written
  std::filesystem::path recovery_path;  // empty: no autosave
  double autosave_interval_s = 30.0;
  int montecarlo_threads = 0;  // 0: hardware threads - 1, at least 1
};

struct Layout {
  float menu_h = 0, tools_w = 0, panel_w = 0, plots_h = 0, status_h = 0;
  Eigen::Vector2f canvas_pos{0, 0}, canvas_size{0, 0};
};

class EditorApp {
 public:
  explicit EditorApp(const AppOptions& options = {});
  ~EditorApp();
  EditorApp(const EditorApp&) = delete;
  EditorApp& operator=(const EditorApp&) = delete;

  void open(const std::filesystem::path& path);  // throws waymark::Error
  // One frame of the whole editor inside the current ImGui frame (between NewFrame and Render).
  void frame(double now_s);
  // The window's close button: quits at once when saved, else opens the unsaved-changes prompt.
  void request_quit();
  bool should_quit() const { return state_.quit; }
  void shutdown();  // a clean quit: removes the recovery file, writes the settings

  panels::EditorState& state() { return state_; }
  const Layout& layout() const { return layout_; }
  void set_ui_scale(float s);

 private:
  void sync_worker();
  void apply_placement(std::uint64_t revision, const session::PlacementJob& job);
  int apply_landmarks(std::uint64_t revision, const session::Snapshot& from,
                      const std::vector<project::Landmark>& placed);
  static std::string merged_text(int kept);
  void warn_kept_markers(const session::Snapshot& from);
  void shortcuts();
  void menu_bar();
  void file_menu();
  void edit_menu();
  void view_menu();
  void unless_discarding(std::function<void()> go);
  void new_project();
  void dialogs();
  panels::EditorState state_;
  Layout layout_;
  bool shut_down_ = false;
};

}  // namespace waymark::editor
