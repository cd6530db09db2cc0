#pragma once
// Everything the editor's panels share, as one plain struct (Dear ImGui's style: data in structs,
// behaviour in free functions). Only the UI thread touches it; the worker is reached through its API.
#include <array>
#include <filesystem>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/progress.hpp"
#include "core/io/lif_import.hpp"
#include "core/jobs/worker.hpp"
#include "ui/canvas/canvas.hpp"
#include "ui/document/autosave.hpp"
#include "ui/document/document.hpp"
#include "ui/document/file_list.hpp"
#include "ui/document/settings.hpp"

namespace waymark::editor {

// p_MC after each batch of the shown revision (the plot of p_MC over episodes).
struct McPoint {
  double episodes = 0, p = 0, lo = 0, hi = 1;
};

struct FileBrowser {
  bool open = false;
  bool saving = false;  // save-as: a name field; open: pick a file
  std::filesystem::path directory;
  std::vector<FileEntry> entries;
  char name[256] = {};
  std::string error;
  // Picking a path for another dialog (floor plan, export) instead of opening or saving the project.
  std::string title;
  std::function<void(const std::filesystem::path&)> on_pick;  // null: the project's own open / save as
  std::function<void()> on_cancel;
  std::vector<std::string> extensions{".json"};  // what it lists (lower case); empty: every file
};

// The floor-plan import dialog; the import itself runs in the background (io::import_floorplan_async).
struct FloorplanDialog {
  bool open = false;
  char path[1024] = {};
  int units = 0;  // index into {"auto", "mm", "cm", "m", "inch"}; auto: a DXF's $INSUNITS, else m
  double origin[2] = {0, 0}, rotation_deg = 0, opacity = 0.5;
  // DXF: its layers with their entity counts (scanned in the background when the path changes), and which
  // of them the import reads.
  std::string layers_of;
  std::shared_ptr<std::future<std::map<std::string, int>>> layer_scan;
  std::map<std::string, int> layer_counts;
  std::map<std::string, bool> layer_on;
  bool own_cut = false;
  double cut_height = 1.2;
  double pixels[4] = {0, 0, 100, 0}, distance_m = 10.0;  // raster plans: two pixels and their distance
  int next_pixel = 0;                                    // the preview's next click sets pixel 1 (0) or pixel 2 (1)
  std::array<float, 4> preview_rect{};                   // where the preview was drawn (screen), for UI tests
  std::string error;
  struct Running;  // the future, its cancel token and progress
  std::shared_ptr<Running> running;
};

// File > Import layout: a VDMA LIF file's routes and stations, read in the background.
struct LayoutDialog {
  bool open = false;
  char path[1024] = {};
  char layout_id[128] = {}, vehicle_type[128] = {};  // empty: the file's only one
  double zone_d_max = 0.2, zone_size = 1.0;
  std::string error;
  std::shared_ptr<std::future<io::ImportedLayout>> running;
};

// The export dialog: every format of io::export_plan, written in the background.
struct ExportDialog {
  bool open = false;
  char path[1024] = {};
  int format = 0;                         // index into io's formats
  int family = -1, paper = 0, scale = 0;  // family -1: automatic (io::default_marker_family)
  bool fov = false, millimetres = false, excel = false, decimal_comma = false;
  std::string error, done;
  struct Running;
  std::shared_ptr<Running> running;
};

struct EditorState {
  Document doc;
  Settings settings;
  std::filesystem::path settings_path;  // empty: settings are not written (tests)
  canvas::Canvas canvas;
  canvas::CanvasSettings canvas_settings;
  std::unique_ptr<jobs::Worker> worker;
  std::shared_ptr<const jobs::Results> results;  // the newest published (may be older than the document)
  std::uint64_t submitted = 0;                   // the document revision last sent to the worker
  std::vector<McPoint> mc_history;
  std::uint64_t mc_history_revision = 0;
  int montecarlo_threads = 0;  // 0: leave one core to the UI
  std::optional<Autosave> autosave;
  std::string autosave_error_shown;  // the last autosave failure the status bar has shown
  std::optional<Recovery> recovery;  // offered at start-up after a crash
  FileBrowser browser;
  FloorplanDialog floorplan;
  LayoutDialog layout;
  ExportDialog exporter;
  bool confirm_discard = false;         // the unsaved-changes prompt is open
  std::function<void()> after_discard;  // what to do once the user agreed (new, open, quit)
  bool quit = false;                    // the window should close now
  std::string message;                  // the last error or notice, for the status bar
  bool message_is_error = false;
  std::uint64_t message_generation = 0;  // the document generation the message is about
  std::uint64_t seen_generation = 0;     // the last one the frame cleared messages for
  placement::Options placement;          // auto-place options (progress and cancel are set by the worker)
  std::optional<base::Progress> job_progress;
  float ui_scale = 1.0f;
  // Hover-to-locate: the plot sets it each frame, the canvas shows it.
  std::optional<Eigen::Vector2d> locate;
  // The verdict panel's "show" buttons of the last frame (screen rectangles), so UI tests can press them.
  std::vector<std::array<float, 4>> verdict_buttons;
  // Robot profile panel: the last rejected value's reason.
  std::string profile_error;
  int plot_trajectory = 0;
};

void notify(EditorState& s, std::string text, bool error = false);
// Opens a project into the editor: the document, the recent list, the view fitted, the last one's state gone.
// Throws waymark::Error as Document::open does, leaving everything as it was.
void open_project(EditorState& s, const std::filesystem::path& path);
// Once per opened project: the messages and dialog errors about the one before are cleared (issue 21:
// "d_max must be positive" stayed on screen across projects); a notice about the new one stays.
void forget_other_projects_messages(EditorState& s);

}  // namespace waymark::editor
