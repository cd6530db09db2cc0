#include "ui/editor/editor_app.hpp"

#include <GLFW/glfw3.h>  // key codes only
#include <imgui.h>

#include <thread>

#include "core/base/error.hpp"
#include "core/session/editor_jobs.hpp"
#include "core/placement/constraints.hpp"
#include "core/project/numbering.hpp"
#include "ui/document/edits.hpp"
#include "ui/panels/panels.hpp"

namespace waymark::editor {

namespace {
// Save to the document's file, or ask where (Save As, or a document that has no file yet).
void save_or_ask(panels::EditorState& s, bool save_as) {
  if (s.doc.path().empty() || save_as) {
    panels::open_file_browser(s, true);
    return;
  }
  try {
    s.doc.save();
    if (s.autosave) s.autosave->clear();
    panels::notify(s, "saved " + s.doc.path().string());
  } catch (const std::exception& e) {
    panels::notify(s, e.what(), true);
  }
}
}  // namespace

EditorApp::EditorApp(const AppOptions& o) {
  state_.settings_path = o.settings_path;
  if (!o.settings_path.empty()) {
    std::string warning;
    state_.settings = document::load_settings(o.settings_path, &warning);
    if (!warning.empty()) panels::notify(state_, warning, true);
  }
  if (!o.recovery_path.empty()) {
    state_.recovery = document::Autosave::find(o.recovery_path);
    state_.autosave.emplace(o.recovery_path, o.autosave_interval_s);
  }
  const int hw = static_cast<int>(std::thread::hardware_concurrency());
  state_.montecarlo_threads = o.montecarlo_threads > 0 ? o.montecarlo_threads : std::max(1, hw - 1);
  auto& cs = state_.canvas_settings;
  cs.snap = state_.settings.snap;
  cs.grid_step = state_.settings.grid_step;
  cs.ellipse_every = state_.settings.ellipse_every;
  cs.layers.set(scene::LayerId::fov, state_.settings.show_fov);
  state_.placement.threads = state_.montecarlo_threads;
}

EditorApp::~EditorApp() { shutdown(); }

void EditorApp::shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  state_.live.stop();  // cancels and joins the worker before the state it reads goes
  // A clean quit: keep the recovery file only while it still holds changes the user was never asked about.
  if (state_.autosave && !state_.recovery) state_.autosave->clear();
  if (!state_.settings_path.empty()) {
    auto& st = state_.settings;
    st.snap = state_.canvas_settings.snap;
    st.grid_step = state_.canvas_settings.grid_step;
    st.ellipse_every = state_.canvas_settings.ellipse_every;
    st.show_fov = state_.canvas_settings.layers.has(scene::LayerId::fov);
    try {
      document::save_settings(st, state_.settings_path);
    } catch (const std::exception&) {
    }
  }
}

void EditorApp::open(const std::filesystem::path& path) { panels::open_project(state_, path); }

void EditorApp::set_ui_scale(float s) {
  state_.ui_scale = s;
  state_.canvas_settings.ui_scale = s;
}

void EditorApp::request_quit() {
  unless_discarding([this] { state_.quit = true; });
}

// Hands the document to the worker when it changed and picks up what the worker published.
// Never blocks: latest() and take_job_result() only copy a pointer under a short-held lock.
void EditorApp::sync_worker() {
  auto& s = state_;
  const auto events = s.live.sync(s.doc.project(), s.doc.revision(),
                                  {s.settings.montecarlo_episodes, s.montecarlo_threads, 0.3});
  s.canvas.provisional = s.live.provisional();
  for (const auto& e : events) {
    s.job_progress.reset();
    if (e.kind == session::LiveEvent::Kind::cancelled) {
      panels::notify(s, "cancelled");
    } else if (e.kind == session::LiveEvent::Kind::failed) {
      panels::notify(s, e.message, true);
    } else if (const auto* placed = e.job->as<session::PlacementJob>(); placed && placed->result()) {
      apply_placement(e.job->revision, *placed);
    } else if (const auto* repaired = e.job->as<session::RepairJob>(); repaired && repaired->result()) {
      const auto& r = *repaired->result();
      const int kept = apply_landmarks(e.job->revision, *repaired->snapshot(), r.landmarks);
      panels::notify(s, "repair: " + jobs::repair_outcome_text(r) + merged_text(kept), !r.reached);
      warn_kept_markers(*repaired->snapshot());
    } else if (const auto* optimized = e.job->as<session::FormationOptimizeJob>(); optimized && optimized->result()) {
      const auto team = optimized->result()->team;
      s.doc.edit("Optimize formation", [&](project::Project& p) {
        if (p.formation) p.formation->team.set_positions(team.stacked_positions());
      });
      panels::notify(s, "formation optimized: trace(P_inf) " + std::to_string(optimized->result()->trace));
    }
  }
}

// A finished job's landmarks as one command, merged onto the edits made while it ran (JobResult::revision),
// which are the newer intent, never overwritten. Returns how many of those edits were kept.
int EditorApp::apply_landmarks(std::uint64_t revision, const session::Snapshot& from,
                               const std::vector<project::Landmark>& placed) {
  auto& s = state_;
  int kept = 0;
  const bool edited_meanwhile = revision != s.doc.revision();
  s.doc.edit(s.placement_edit, [&](project::Project& p) {
    if (!edited_meanwhile)
      p.landmarks = placed;
    else
      kept = document::rebase_placement(p.landmarks, from.project.landmarks, placed);
    project::number_landmarks(p);  // the merge leaves the job's additions clashing with none
  });
  return kept;
}

std::string EditorApp::merged_text(int kept) {
  return kept > 0 ? " (merged with " + std::to_string(kept) + " edits made while it ran; check the result)" : "";
}

// An extension or a repair keeps every marker: say, as `place --extend` does, which of them break a mounting
// constraint.
void EditorApp::warn_kept_markers(const session::Snapshot& from) {
  if (state_.placement_edit == "Auto-place") return;
  const auto kept = placement::kept_marker_warnings(from.project);
  if (!kept.summary.empty()) panels::notify(state_, kept.summary + ": " + kept.each.front(), true);
}

void EditorApp::apply_placement(std::uint64_t revision, const session::PlacementJob& job) {
  const placement::Result& r = *job.result();
  const int kept = apply_landmarks(revision, *job.snapshot(), r.landmarks);
  panels::notify(state_,
                 std::to_string(r.placed_count) + " landmarks placed" +
                     (kept > 0 ? merged_text(kept)
                      : r.valid ? "; the guarantee holds"
                                : "; the guarantee does not hold everywhere") +
                     (r.infeasible ? " (" + r.infeasible->message + ")" : ""),
                 !r.valid);
  warn_kept_markers(*job.snapshot());
}

void EditorApp::shortcuts() {
  auto& s = state_;
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.KeyCtrl || io.WantTextInput) return;
  if (ImGui::IsKeyPressed(GLFW_KEY_Z, true)) {
    if (io.KeyShift)
      s.doc.redo();
    else
      s.doc.undo();
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_Y, true)) s.doc.redo();
  if (ImGui::IsKeyPressed(GLFW_KEY_S, false)) {
    save_or_ask(s, io.KeyShift);
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_O, false)) unless_discarding([this] { panels::open_file_browser(state_, false); });
  if (ImGui::IsKeyPressed(GLFW_KEY_N, false)) unless_discarding([this] { new_project(); });
}

// Unsaved changes are not thrown away without asking: `go` runs now, or once the user agrees to discard them.
void EditorApp::unless_discarding(std::function<void()> go) {
  if (state_.doc.dirty()) {
    state_.confirm_discard = true;
    state_.after_discard = std::move(go);
  } else {
    go();
  }
}

void EditorApp::new_project() {
  state_.doc.new_project();
  state_.canvas.fit();
}

void EditorApp::menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  layout_.menu_h = ImGui::GetWindowSize().y;
  file_menu();
  edit_menu();
  view_menu();
  ImGui::TextDisabled("  %s", state_.doc.title().c_str());
  ImGui::EndMainMenuBar();
}

void EditorApp::file_menu() {
  auto& s = state_;
  if (!ImGui::BeginMenu("File")) return;
  if (ImGui::MenuItem("New", "Ctrl+N")) unless_discarding([this] { new_project(); });
  if (ImGui::MenuItem("Open...", "Ctrl+O")) unless_discarding([this] { panels::open_file_browser(state_, false); });
  if (ImGui::BeginMenu("Open recent", !s.settings.recent.empty())) {
    for (const auto& r : s.settings.recent)
      if (ImGui::MenuItem(r.c_str()))
        unless_discarding([this, r] {
          try {
            open(r);
          } catch (const std::exception& e) {
            panels::notify(state_, e.what(), true);
          }
        });
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Save", "Ctrl+S", false, true)) save_or_ask(s, false);
  if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S")) panels::open_file_browser(s, true);
  ImGui::Separator();
  if (ImGui::MenuItem("Import floor plan...")) {
    s.floorplan.open = true;
    s.floorplan.error.clear();
  }
  if (ImGui::MenuItem("Import layout (VDMA LIF)...")) {
    s.layout.open = true;
    s.layout.error.clear();
  }
  if (ImGui::MenuItem("Export plan...")) {
    s.exporter.open = true;
    s.exporter.error.clear();
    s.exporter.done.clear();
  }
  ImGui::Separator();
  if (ImGui::MenuItem("Quit")) request_quit();
  ImGui::EndMenu();
}

void EditorApp::edit_menu() {
  auto& s = state_;
  if (!ImGui::BeginMenu("Edit")) return;
  const std::string u = "Undo " + s.doc.undo_name(), r = "Redo " + s.doc.redo_name();
  if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, s.doc.can_undo())) s.doc.undo();
  if (ImGui::MenuItem(r.c_str(), "Ctrl+Y", false, s.doc.can_redo())) s.doc.redo();
  ImGui::Separator();
  if (ImGui::MenuItem("Renumber markers along the routes", nullptr, false, !s.doc.project().landmarks.empty())) {
    int changed = 0;
    s.doc.edit("Renumber markers", [&](project::Project& p) { changed = project::renumber_landmarks(p); });
    panels::notify(s, changed == 0 ? "marker numbers already follow the routes"
                                   : std::to_string(changed) + " markers renumbered 1.." +
                                         std::to_string(s.doc.project().landmarks.size()) + " along the routes");
  }
  ImGui::EndMenu();
}

void EditorApp::view_menu() {
  auto& s = state_;
  if (!ImGui::BeginMenu("View")) return;
  if (ImGui::MenuItem("Fit", "F")) s.canvas.fit();
  ImGui::MenuItem("Snap to grid", nullptr, &s.canvas_settings.snap);
  for (int i = 0; i < scene::layer_count; ++i) {
    const auto id = static_cast<scene::LayerId>(i);
    bool on = s.canvas_settings.layers.has(id);
    if (ImGui::MenuItem(std::string(scene::layer_name(id)).c_str(), nullptr, &on)) s.canvas_settings.layers.set(id, on);
  }
  ImGui::EndMenu();
}

void EditorApp::dialogs() {
  auto& s = state_;
  if (s.recovery && !ImGui::IsPopupOpen("Recover unsaved work")) ImGui::OpenPopup("Recover unsaved work");
  if (ImGui::BeginPopupModal("Recover unsaved work", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The last session ended without saving. Autosaved %s:", s.recovery ? s.recovery->saved_at.c_str() : "");
    ImGui::Text("%s", s.recovery ? (s.recovery->project.name + "  " + s.recovery->original_path.string()).c_str() : "");
    if (ImGui::Button("Restore")) {
      s.doc.restore(s.recovery->project, s.recovery->original_path);
      s.canvas.fit();
      s.recovery.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      if (s.autosave) s.autosave->clear();
      s.recovery.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (s.confirm_discard && !ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", s.doc.title().c_str());
    auto proceed = [&] {
      s.confirm_discard = false;
      ImGui::CloseCurrentPopup();
      if (auto f = std::exchange(s.after_discard, nullptr)) f();
    };
    if (ImGui::Button("Save")) {
      try {
        if (s.doc.path().empty()) throw Error("no file yet: use Save as first");
        s.doc.save();
        if (s.autosave) s.autosave->clear();
        proceed();
      } catch (const std::exception& e) {
        panels::notify(s, e.what(), true);
        s.confirm_discard = false;
        ImGui::CloseCurrentPopup();
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard changes")) proceed();
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) {
      s.confirm_discard = false;
      s.after_discard = nullptr;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  panels::draw_file_browser(s);
  panels::draw_floorplan_import(s);
  panels::draw_layout_import(s);
  panels::draw_export_plan(s);
}

void EditorApp::frame(double now_s) {
  auto& s = state_;
  panels::forget_other_projects_messages(s);
  panels::expire_messages(s, now_s);
  sync_worker();
  if (s.autosave && !s.recovery) {
    if (s.autosave->tick(now_s, s.doc)) {
      // A quiet notice: it never covers a result or an error the user has not read (issue 21).
      if (s.status.text.empty() || s.status.text.rfind("autosaved to ", 0) == 0)
        panels::notify(s, "autosaved to " + s.autosave->file().string());
      s.autosave_error_shown.clear();
    } else if (const auto& e = s.autosave->last_error(); !e.empty() && e != s.autosave_error_shown) {
      panels::notify(s, e, true);  // once per new failure: the user must know their work is not being kept
      s.autosave_error_shown = e;
    }
  }
  shortcuts();
  menu_bar();

  const ImGuiIO& io = ImGui::GetIO();
  const float ui = s.ui_scale;
  const float W = io.DisplaySize.x, H = io.DisplaySize.y;
  layout_.tools_w = 200 * ui;
  layout_.panel_w = std::min(360 * ui, W * 0.3f);
  layout_.status_h = ImGui::GetFrameHeight() + 6 * ui;
  layout_.plots_h = std::min(230 * ui, H * 0.3f);
  const float top = layout_.menu_h, mid_h = H - top - layout_.plots_h - layout_.status_h;
  const ImGuiWindowFlags fixed =
      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
      ImGuiWindowFlags_NoBackground;  // the panels tile the window: its clear colour is their background
  auto place = [](float x, float y, float w, float h) {
    ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(std::max(w, 1.0f), std::max(h, 1.0f)), ImGuiCond_Always);
  };

  place(0, top, layout_.tools_w, mid_h + layout_.plots_h);
  if (ImGui::Begin("Tools", nullptr, fixed)) panels::draw_tools(s);
  ImGui::End();

  const float cx = layout_.tools_w, cw = W - layout_.tools_w - layout_.panel_w;
  place(cx, top, cw, mid_h);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  if (ImGui::Begin(
          "Canvas", nullptr,
          fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    const ImVec2 p = ImGui::GetCursorScreenPos(), a = ImGui::GetContentRegionAvail();
    layout_.canvas_pos = {p.x, p.y};
    layout_.canvas_size = {a.x, a.y};
    s.canvas.locate = s.locate;
    canvas::draw_canvas(s.canvas, s.doc, s.live.results().get(), s.canvas_settings, layout_.canvas_size);
  }
  ImGui::End();
  ImGui::PopStyleVar();

  place(cx, top + mid_h, cw, layout_.plots_h);
  s.locate.reset();
  if (ImGui::Begin("Plots", nullptr, fixed)) panels::draw_plots(s);
  ImGui::End();

  place(W - layout_.panel_w, top, layout_.panel_w, mid_h + layout_.plots_h);
  if (ImGui::Begin("Inspector", nullptr, fixed)) {
    ImGui::TextUnformatted("Verdict");
    ImGui::Separator();
    panels::draw_verdict(s);
    if (ImGui::CollapsingHeader("Selection", ImGuiTreeNodeFlags_DefaultOpen)) panels::draw_inspector(s);
    if (ImGui::CollapsingHeader("Auto-place and optimize", ImGuiTreeNodeFlags_DefaultOpen)) panels::draw_auto_place(s);
    if (ImGui::CollapsingHeader("Robot profile and guarantee")) panels::draw_robot_profile(s);
  }
  ImGui::End();

  place(0, H - layout_.status_h, W, layout_.status_h);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8 * ui, 3 * ui));
  if (ImGui::Begin("Status", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar))
    panels::draw_status_bar(s);
  ImGui::End();
  ImGui::PopStyleVar();

  dialogs();
}

}  // namespace waymark::editor
