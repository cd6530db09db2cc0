#pragma once
// What the editor's panels share, as one plain struct (Dear ImGui's style: data in structs, behaviour in
// free functions): the document, the worker's latest results, the task runner, and each panel's own state,
// which that panel's header defines. Only the UI thread touches it; the worker and the tasks are reached
// through their APIs.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/progress.hpp"
#include "core/base/stage_clock.hpp"
#include "core/session/tasks.hpp"
#include "core/session/live_session.hpp"
#include "core/session/worker.hpp"
#include "core/placement/placement.hpp"
#include "ui/canvas/canvas.hpp"
#include "ui/document/autosave.hpp"
#include "ui/document/document.hpp"
#include "ui/document/settings.hpp"
#include "ui/panels/export_dialog.hpp"
#include "ui/panels/file_browser.hpp"
#include "ui/panels/floorplan_dialog.hpp"
#include "ui/panels/layout_dialog.hpp"

namespace waymark::panels {

// The status bar's message. It is about one revision of one document (issue 47: "4 landmarks placed; the guarantee
// holds" outlived the markers it counted): it goes when that revision does, or when another project is opened; a
// notice also after notice_seconds, an error stays.
struct StatusMessage {
  std::string text;
  bool error = false;
  std::uint64_t generation = 0;  // the document generation it is about
  std::uint64_t revision = 0;    // the revision it describes: an edit after it makes it stale
  double shown_s = -1.0;         // the frame time it first showed (negative: not yet)

  void set(std::string t, bool is_error, std::uint64_t doc_generation, std::uint64_t doc_revision);
  void clear() { text.clear(), error = false; }
  // Once per frame.
  void expire(std::uint64_t doc_generation, std::uint64_t doc_revision, double now_s);
};
inline constexpr double notice_seconds = 6.0;

struct EditorState {
  document::Document doc;
  document::Settings settings;
  std::filesystem::path settings_path;  // empty: settings are not written (tests)
  canvas::Canvas canvas;
  canvas::CanvasSettings canvas_settings;
  // The worker, its newest results, the p_MC history and Run more (free of ImGui, unit-tested alone).
  session::LiveSession live;
  int montecarlo_threads = 0;  // 0: leave one core to the UI
  std::optional<document::Autosave> autosave;
  std::string autosave_error_shown;            // the last autosave failure the status bar has shown
  std::optional<document::Recovery> recovery;  // offered at start-up after a crash
  // The panels' own state.
  FileBrowser browser;
  FloorplanDialog floorplan;
  LayoutDialog layout;
  ExportDialog exporter;
  std::string profile_error;     // the robot profile panel: the last rejected value's reason
  int plot_trajectory = 0;       // the plots panel: the route shown
  bool plots_show_ekf = false;   // the plots panel: bring the EKF check's tab forward next frame
  placement::Options placement;  // the auto-place panel: its options (progress and cancel set by the worker)
  // The running job's undo name: "Auto-place", "Extend" (every marker kept) or "Repair" (kept, then validated and
  // repaired as place --validate does).
  std::string placement_edit = "Auto-place";
  bool confirm_replace = false;               // Auto-place on a plan with markers: keep or replace them?
  base::StageClock job_clock;                 // the running job's time left, stage by stage
  // The shell's.
  bool confirm_discard = false;         // the unsaved-changes prompt is open
  std::function<void()> after_discard;  // what to do once the user agreed (new, open, quit)
  bool quit = false;                    // the window should close now
  StatusMessage status;               // the last error or notice, for the status bar
  std::uint64_t seen_generation = 0;  // the last document generation the frame cleared messages for
  std::optional<base::Progress> job_progress;
  float ui_scale = 1.0f;
  // Hover-to-locate: the plot or the verdict panel sets it each frame, the canvas shows it.
  std::optional<Eigen::Vector2d> locate;
  // Imports, exports: named background tasks with progress and cancel. Last: destroyed first, so that no
  // task outlives what it was started from.
  session::TaskRunner tasks;
};

// A status-bar message about the current revision (StatusMessage).
void notify(EditorState& s, std::string text, bool error = false);
// Once per frame: clears the message that no longer describes the document, or a notice shown long enough.
void expire_messages(EditorState& s, double now_s);
// Opens a project into the editor: the document, the recent list, the view fitted, the last one's state gone.
// Throws waymark::Error as Document::open does, leaving everything as it was.
void open_project(EditorState& s, const std::filesystem::path& path);
// Once per opened project: the messages and dialog errors about the one before are cleared (issue 21:
// "d_max must be positive" stayed on screen across projects); a notice about the new one stays.
void forget_other_projects_messages(EditorState& s);

}  // namespace waymark::panels
