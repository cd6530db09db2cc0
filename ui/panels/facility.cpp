// File > Import floor plan and File > Export plan: the facility workflow (issue 8) from the editor, calling
// the same io functions as `waymark import-floorplan` and `waymark export`. Both run off the UI thread; the
// dialog polls their futures without waiting, and a failed import leaves the project as it was.
#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <future>
#include <mutex>

#include "core/base/atomic_file.hpp"
#include "core/base/progress.hpp"
#include "core/base/today.hpp"
#include "core/io/config_export.hpp"
#include "core/io/export_plan.hpp"
#include "core/io/floorplan_import.hpp"
#include "core/io/floorplan_layer.hpp"
#include "core/io/marker_codes.hpp"
#include "core/montecarlo/result_json.hpp"
#include "core/project/project_file.hpp"
#include "ui/document/edits.hpp"
#include "ui/panels/panels.hpp"
#include "ui/render/texture_cache.hpp"

namespace waymark::editor {

// Progress written by the import's thread, read by the UI thread.
struct ProgressBox {
  std::mutex m;
  base::Progress p;
};

struct FloorplanDialog::Running {
  std::shared_ptr<base::CancelToken> cancel = std::make_shared<base::CancelToken>();
  std::shared_ptr<ProgressBox> progress = std::make_shared<ProgressBox>();
  std::future<io::FloorplanLayer> future;
};

struct ExportDialog::Running {
  std::future<io::ExportReport> future;
};

}  // namespace waymark::editor

namespace waymark::panels {
namespace {

constexpr std::array<const char*, 5> unit_names = {"auto", "mm", "cm", "m", "inch"};

bool is_dxf(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".dxf";
}

// The dialog's formats: io's, then the configuration export.
struct DialogFormat {
  const char* name;
  const char* extension;
};
const std::vector<DialogFormat>& dialog_formats() {
  static const std::vector<DialogFormat> all = [] {
    std::vector<DialogFormat> v;
    for (const auto& f : io::export_formats) v.push_back({f.name, f.extension});
    v.push_back({"config", ".config.json"});
    return v;
  }();
  return all;
}
constexpr std::array<const char*, 2> papers = {"A4", "A3"};

template <class T>
bool ready(const std::future<T>& f) {
  return f.valid() && f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

// The DXF's layer list, scanned in the background whenever the path changes; all layers on, except that
// of a Waymark drawing only FLOORPLAN is (its routes and markers are no walls).
void follow_layers(editor::FloorplanDialog& d) {
  const std::string path = d.path;
  if (path != d.layers_of) {
    d.layers_of = path;
    d.layer_counts.clear();
    d.layer_on.clear();
    d.layer_scan.reset();
    std::error_code ec;
    if (is_dxf(path) && std::filesystem::is_regular_file(path, ec))
      d.layer_scan = std::make_shared<std::future<std::map<std::string, int>>>(
          std::async(std::launch::async, [path] { return io::dxf_layer_counts(path); }));
  }
  if (d.layer_scan && ready(*d.layer_scan)) {
    try {
      d.layer_counts = d.layer_scan->get();
    } catch (const std::exception& e) {
      d.error = e.what();
    }
    d.layer_scan.reset();
    const bool waymark =
        d.layer_counts.count("FLOORPLAN") && d.layer_counts.count("ROUTES") && d.layer_counts.count("MARKERS");
    for (const auto& [name, count] : d.layer_counts) d.layer_on[name] = !waymark || name == "FLOORPLAN";
  }
}

// Imports the user walked away from (cancelled, dialog closed) finish here: a std::async future blocks in
// its destructor, and the UI thread must not.
struct Abandoned {
  std::shared_ptr<editor::FloorplanDialog::Running> job;
};
std::vector<Abandoned>& abandoned() {
  static std::vector<Abandoned> jobs;
  return jobs;
}
void drop_finished() {
  std::erase_if(abandoned(), [](const Abandoned& a) { return ready(a.job->future); });
}

bool is_raster(const std::filesystem::path& p) {
  auto e = p.extension().string();
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".bmp" || e == ".tga";
}

std::filesystem::path project_file(const editor::EditorState& s) {
  std::error_code ec;
  return s.doc.path().empty() ? std::filesystem::current_path(ec) / "untitled.json" : s.doc.path();
}

// One modal at a time: the dialog closes for the browser and comes back when the pick is done or cancelled.
template <size_t N>
void browse(editor::EditorState& s, bool& dialog_open, char (&path)[N], const char* title, bool saving,
            std::vector<std::string> extensions = {}) {
  dialog_open = false;
  ImGui::CloseCurrentPopup();
  pick_file(
      s, title, saving, path,
      [&dialog_open, &path](const std::filesystem::path& p) {
        std::snprintf(path, N, "%s", p.string().c_str());
        dialog_open = true;
      },
      [&dialog_open] { dialog_open = true; }, std::move(extensions));
}

// What File > Import floor plan reads (issue 21: the browser listed only .json).
const std::vector<std::string> floorplan_extensions = {".dxf",  ".ifc", ".obj", ".gltf", ".glb", ".stl", ".ply",
                                                       ".fbx",  ".dae", ".3ds", ".off",  ".3mf", ".png", ".jpg",
                                                       ".jpeg", ".bmp", ".tga", ".yaml", ".yml"};

// Opens the modal while its dialog is open; true until close_and_end.
bool begin_dialog(const char* title, bool open) {
  if (open && !ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  return ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
}

// A Close button after the dialog's action (unless a job is running), then the popup's end, closing it
// when the dialog was closed by either.
void close_and_end(bool& open, bool busy) {
  if (!busy) {
    ImGui::SameLine();
    if (ImGui::Button("Close")) open = false;
  }
  if (!open) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void error_line(const std::string& e) {
  if (!e.empty()) ImGui::TextColored(ImVec4(0.85f, 0.1f, 0.1f, 1), "%s", e.c_str());
}

}  // namespace

void start_floorplan_import(editor::EditorState& s) {
  auto& d = s.floorplan;
  io::FloorplanImportOptions o;
  o.units = unit_names[static_cast<size_t>(d.units)];
  o.origin = {d.origin[0], d.origin[1]};
  o.rotation_deg = d.rotation_deg;
  o.opacity = d.opacity;
  if (d.own_cut) o.cut_height = d.cut_height;
  if (is_dxf(d.path) && !d.layer_on.empty()) {
    bool all = true;
    for (const auto& [name, on] : d.layer_on) all = all && on;
    if (!all)
      for (const auto& [name, on] : d.layer_on)
        if (on) o.layers.push_back(name);
  }
  if (is_raster(d.path)) {
    o.pixels = Eigen::Vector4d(d.pixels[0], d.pixels[1], d.pixels[2], d.pixels[3]);
    o.distance_m = d.distance_m;
  }
  auto r = std::make_shared<editor::FloorplanDialog::Running>();
  std::weak_ptr<editor::ProgressBox> box = r->progress;
  r->future = io::import_floorplan_async(d.path, o, r->cancel, [box](const base::Progress& p) {
    if (auto b = box.lock()) {
      std::lock_guard lock(b->m);
      b->p = p;
    }
  });
  d.running = std::move(r);
  d.error.clear();
}

namespace {

// The import's outcome, once: applied as one undo step, or its message shown with the project untouched.
void finish_import(editor::EditorState& s) {
  auto& d = s.floorplan;
  try {
    auto layer = d.running->future.get();
    const std::size_t outlines = layer.outlines.size();
    const auto notes = layer.notes;
    s.doc.edit("Import floor plan", [&](project::Project& p) { io::attach_floorplan(p, layer, project_file(s)); });
    std::string msg = "floor plan imported: " + std::to_string(outlines) + " outlines";
    for (const auto& n : notes) msg += "; " + n;
    editor::notify(s, msg);
    s.canvas.fit();
    d.open = false;
  } catch (const base::Cancelled&) {
    d.error = "cancelled";
  } catch (const std::exception& e) {
    d.error = e.what();
  }
  d.running.reset();
}

}  // namespace

namespace {

// The image with the two points the user clicks on it: pixel 1, then pixel 2, then pixel 1 again.
void raster_preview(editor::EditorState& s, editor::FloorplanDialog& d) {
  ImGui::TextWrapped(
      "Click two points on the plan whose real distance you know, then type it. Pixels count x from the left "
      "and y down from the top; pixel 1 lands at the position below, and the image's up is +y (north up).");
  const auto px = io::raster_preview(d.path);
  if (!px) {
    ImGui::TextDisabled("reading the image...");
    return;
  }
  const float ui = s.ui_scale;
  const float sw = static_cast<float>(px->source_width > 0 ? px->source_width : px->width);
  const float sh = static_cast<float>(px->source_height > 0 ? px->source_height : px->height);
  const float k = std::min(420.0f * ui / sw, 280.0f * ui / sh);
  const ImVec2 size(sw * k, sh * k);
  ImGui::Image(s.canvas.textures->get(px), size);
  const ImVec2 lo = ImGui::GetItemRectMin();
  d.preview_rect = {lo.x, lo.y, lo.x + size.x, lo.y + size.y};
  if (ImGui::IsItemClicked()) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    double* p = d.pixels + 2 * d.next_pixel;
    p[0] = std::clamp<double>((m.x - lo.x) / k, 0.0, sw);
    p[1] = std::clamp<double>((m.y - lo.y) / k, 0.0, sh);
    d.next_pixel = 1 - d.next_pixel;
  }
  // The two points and the line between them, over the image.
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 a(lo.x + static_cast<float>(d.pixels[0]) * k, lo.y + static_cast<float>(d.pixels[1]) * k);
  const ImVec2 b(lo.x + static_cast<float>(d.pixels[2]) * k, lo.y + static_cast<float>(d.pixels[3]) * k);
  dl->AddLine(a, b, IM_COL32(215, 25, 28, 255), 2.0f * ui);
  for (const auto& [q, name] : {std::pair{a, "1"}, std::pair{b, "2"}}) {
    dl->AddCircleFilled(q, 5.0f * ui, IM_COL32(215, 25, 28, 255));
    dl->AddText(ImVec2(q.x + 6 * ui, q.y - 16 * ui), IM_COL32(215, 25, 28, 255), name);
  }
  ImGui::Text("%d x %d pixels; next click sets pixel %d", static_cast<int>(sw), static_cast<int>(sh), d.next_pixel + 1);
}

}  // namespace

void draw_floorplan_import(editor::EditorState& s) {
  drop_finished();
  auto& d = s.floorplan;
  if (d.running && ready(d.running->future)) finish_import(s);
  if (!begin_dialog("Import floor plan", d.open)) return;
  const float ui = s.ui_scale;
  ImGui::PushItemWidth(360 * ui);
  const bool busy = static_cast<bool>(d.running);
  ImGui::BeginDisabled(busy);
  ImGui::InputText("File", d.path, sizeof d.path);
  ImGui::SameLine();
  if (ImGui::Button("Browse...")) browse(s, d.open, d.path, "Floor plan file", false, floorplan_extensions);
  ImGui::TextDisabled(
      "DXF (lines, polylines, 3D faces, blocks; no arcs, circles or text), IFC, OBJ, glTF,\n"
      "STL, PLY and the other formats assimp reads; PNG or JPG placed by two pixels;\n"
      "a ROS map (its map_server .yaml), placed by its resolution and origin.");
  const bool raster = is_raster(d.path);
  follow_layers(d);
  if (!raster) {
    int u = d.units;
    if (ImGui::Combo("Units", &u, unit_names.data(), static_cast<int>(unit_names.size()))) d.units = u;
    if (d.units == 0) ImGui::TextDisabled("auto: a DXF's $INSUNITS (metres when it has none), metres otherwise");
    if (d.layer_scan) ImGui::TextDisabled("reading the DXF's layers...");
    if (!d.layer_counts.empty()) {
      ImGui::TextUnformatted("Layers to read:");
      ImGui::BeginChild("layers", ImVec2(360 * ui, std::min(160.0f, 24.0f * d.layer_counts.size() + 8) * ui), true);
      for (const auto& [name, count] : d.layer_counts) {
        const std::string label = name + "  (" + std::to_string(count) + (count == 1 ? " entity)" : " entities)");
        bool on = d.layer_on[name];
        if (ImGui::Checkbox(label.c_str(), &on)) d.layer_on[name] = on;
      }
      ImGui::EndChild();
    }
    ImGui::Checkbox("Cut 3-D walls at", &d.own_cut);
    ImGui::SameLine();
    ImGui::BeginDisabled(!d.own_cut);
    ImGui::SetNextItemWidth(120 * ui);
    ImGui::InputDouble("m above the floor", &d.cut_height, 0.1, 0.5, "%.2f");
    ImGui::EndDisabled();
  } else {
    raster_preview(s, d);
    ImGui::InputScalarN("Pixel 1 (x, y)", ImGuiDataType_Double, d.pixels, 2, nullptr, nullptr, "%.1f");
    ImGui::InputScalarN("Pixel 2 (x, y)", ImGuiDataType_Double, d.pixels + 2, 2, nullptr, nullptr, "%.1f");
    ImGui::InputDouble("Their distance, m", &d.distance_m, 0.1, 1.0, "%.3f");
  }
  ImGui::InputScalarN(raster ? "Pixel 1 lands at (m)" : "Origin (m)", ImGuiDataType_Double, d.origin, 2, nullptr,
                      nullptr, "%.3f");
  ImGui::InputDouble("Rotation, deg", &d.rotation_deg, 1.0, 15.0, "%.2f");
  static const double opacity_lo = 0.05, opacity_hi = 1.0;
  ImGui::SliderScalar("Opacity", ImGuiDataType_Double, &d.opacity, &opacity_lo, &opacity_hi, "%.2f");
  ImGui::EndDisabled();
  ImGui::PopItemWidth();
  error_line(d.error);
  if (busy) {
    base::Progress p;
    {
      std::lock_guard lock(d.running->progress->m);
      p = d.running->progress->p;
    }
    ImGui::ProgressBar(p.fraction >= 0 ? static_cast<float>(p.fraction) : 0.0f, ImVec2(360 * ui, 0),
                       (p.stage + " " + p.detail).c_str());
    if (ImGui::Button("Cancel import")) {
      d.running->cancel->cancel();
      abandoned().push_back({std::move(d.running)});
      d.running.reset();
      d.error = "cancelled";
    }
  } else {
    bool any_layer = d.layer_on.empty();
    for (const auto& [name, on] : d.layer_on) any_layer = any_layer || on;
    ImGui::BeginDisabled(d.path[0] == 0 || !any_layer);
    if (ImGui::Button("Import")) start_floorplan_import(s);
    ImGui::EndDisabled();
  }
  close_and_end(d.open, static_cast<bool>(d.running));
}

void start_export(editor::EditorState& s) {
  auto& d = s.exporter;
  const std::string format = dialog_formats()[static_cast<size_t>(d.format)].name;
  const std::filesystem::path out = d.path;
  io::ExportOptions eo;
  eo.sheet.paper = io::parse_paper(papers[static_cast<size_t>(d.paper)]);
  eo.sheet.scale = d.scale;
  eo.sheet.fov = d.fov;
  eo.dxf.millimetres = d.millimetres;
  eo.csv.excel = d.excel || d.decimal_comma;
  eo.csv.decimal_comma = d.decimal_comma;
  eo.sheet.date = s.doc.project().sheet.date.empty() ? base::today_utc() : s.doc.project().sheet.date;
  if (!s.doc.path().empty()) eo.sheet.project_file = s.doc.path();
  const auto families = io::marker_family_names();
  if (d.family >= 0 && d.family < static_cast<int>(families.size()))
    eo.sheet.installation.family = families[d.family];
  else  // automatic: the project's code table, else what its camera or the localizer reads
    eo.sheet.installation.family =
        io::default_marker_family(s.doc.project(), format == "apriltag-ros" || format == "apriltag-ros2");
  // The analysis already on screen when it belongs to this revision; else the export computes it.
  std::shared_ptr<const estimation::ProjectAnalysis> analysis;
  project::Project p = s.doc.project();
  if (s.results && s.results->revision == s.doc.revision()) {
    analysis = s.results->analysis;
    // The Monte Carlo result on screen goes on the plan too (issue 21: the PDF said "not computed").
    if (s.results->montecarlo) {
      if (!p.montecarlo) p.montecarlo = montecarlo::Section{};
      p.montecarlo->extra["result"] = montecarlo::result_json(*s.results->montecarlo, p.montecarlo->settings, false);
    }
  }
  auto r = std::make_shared<editor::ExportDialog::Running>();
  r->future = std::async(std::launch::async, [p = std::move(p), format, out, eo, analysis]() {
    if (format == "config") {
      io::ExportReport rep;
      rep.path = out;
      const auto a = analysis ? *analysis : estimation::analyze(p);
      base::write_file_atomic(out, io::config_export_json(p, a).dump(2) + "\n");
      return rep;
    }
    return io::export_plan(p, io::parse_export_format(format), out, eo, analysis.get());
  });
  d.running = std::move(r);
  d.error.clear();
  d.done.clear();
}

void draw_export_plan(editor::EditorState& s) {
  auto& d = s.exporter;
  if (d.running && ready(d.running->future)) {
    try {
      const auto rep = d.running->future.get();
      d.done = "wrote " + rep.path.string();
      for (const auto& n : rep.notes) d.done += "\nnote: " + n;
      editor::notify(s, "wrote " + rep.path.string());
    } catch (const std::exception& e) {
      d.error = e.what();
    }
    d.running.reset();
  }
  if (!begin_dialog("Export plan", d.open)) return;
  const float ui = s.ui_scale;
  ImGui::PushItemWidth(360 * ui);
  const bool busy = static_cast<bool>(d.running);
  ImGui::BeginDisabled(busy);
  int f = d.format;
  const auto& formats = dialog_formats();
  std::vector<const char*> format_names;
  for (const auto& fm : formats) format_names.push_back(fm.name);
  if (ImGui::Combo("Format", &f, format_names.data(), static_cast<int>(format_names.size()))) {
    // Keep the name, follow the format's extension.
    std::filesystem::path p = d.path[0] ? d.path : (project_file(s).parent_path() / project_file(s).stem()).string();
    std::string stem = p.string();
    const std::string old_ext = formats[static_cast<size_t>(d.format)].extension;
    if (stem.size() > old_ext.size() && stem.ends_with(old_ext)) stem.resize(stem.size() - old_ext.size());
    d.format = f;
    std::snprintf(d.path, sizeof d.path, "%s%s", stem.c_str(), formats[static_cast<size_t>(f)].extension);
  }
  if (d.path[0] == 0) {
    const auto p = project_file(s);
    std::snprintf(d.path, sizeof d.path, "%s%s", (p.parent_path() / p.stem()).string().c_str(),
                  formats[static_cast<size_t>(d.format)].extension);
  }
  ImGui::InputText("File", d.path, sizeof d.path);
  ImGui::SameLine();
  if (ImGui::Button("Browse...")) browse(s, d.open, d.path, "Export to", true);
  static const auto families = io::marker_family_names();
  std::vector<const char*> names{"automatic"};
  for (const auto& n : families) names.push_back(n.c_str());
  int choice = d.family + 1;  // 0: automatic
  ImGui::Combo("Marker codes", &choice, names.data(), static_cast<int>(names.size()));
  d.family = choice - 1;
  const std::string fmt = formats[static_cast<size_t>(d.format)].name;
  if (fmt == "svg" || fmt == "pdf") {
    ImGui::Combo("Paper", &d.paper, papers.data(), static_cast<int>(papers.size()));
    ImGui::InputInt("Scale 1:N (0: fit)", &d.scale, 50, 100);
    d.scale = std::max(0, d.scale);
  }
  if (fmt == "svg" || fmt == "pdf" || fmt == "dxf") ImGui::Checkbox("Fields of view", &d.fov);
  if (fmt == "dxf") ImGui::Checkbox("Millimetres (plots at 1:100 in CAD)", &d.millimetres);
  if (fmt == "csv") {
    ImGui::Checkbox("For Excel (byte order mark)", &d.excel);
    ImGui::Checkbox("Decimal comma and ';'", &d.decimal_comma);
  }
  ImGui::EndDisabled();
  ImGui::PopItemWidth();
  error_line(d.error);
  if (!d.done.empty()) ImGui::TextColored(ImVec4(0.1f, 0.5f, 0.2f, 1), "%s", d.done.c_str());
  if (busy) {
    ImGui::ProgressBar(-1.0f * static_cast<float>(ImGui::GetTime()), ImVec2(360 * ui, 0), "writing");
  } else if (ImGui::Button("Export")) {
    start_export(s);
  }
  close_and_end(d.open, busy);
}

}  // namespace waymark::panels

namespace waymark::panels {

void start_layout_import(editor::EditorState& s) {
  auto& d = s.layout;
  io::LayoutImportOptions o;
  if (d.layout_id[0]) o.layout_id = std::string(d.layout_id);
  if (d.vehicle_type[0]) o.vehicle_type = std::string(d.vehicle_type);
  o.zone_d_max = d.zone_d_max;
  o.zone_size = d.zone_size;
  d.running = std::make_shared<std::future<io::ImportedLayout>>(
      std::async(std::launch::async, [file = std::string(d.path), o] { return io::import_lif(file, o); }));
  d.error.clear();
}

void draw_layout_import(editor::EditorState& s) {
  auto& d = s.layout;
  if (d.running && ready(*d.running)) {
    // Applied to a copy first: a layout with no drivable route leaves the project as it was.
    try {
      auto layout = d.running->get();
      project::Project p = s.doc.project();
      io::apply_layout(p, layout);
      s.doc.edit("Import layout", [&](project::Project& q) { q = p; });
      std::string msg = "layout " + layout.layout_id + " imported: " + std::to_string(p.trajectories.size()) +
                        " routes, " + std::to_string(layout.zones.size()) + " station zones";
      for (const auto& n : layout.notes) msg += "; " + n;
      editor::notify(s, msg);
      s.canvas.fit();
      d.open = false;
    } catch (const std::exception& e) {
      d.error = e.what();
    }
    d.running.reset();
  }
  if (!begin_dialog("Import layout", d.open)) return;
  const float ui = s.ui_scale;
  ImGui::PushItemWidth(360 * ui);
  const bool busy = static_cast<bool>(d.running);
  ImGui::BeginDisabled(busy);
  ImGui::InputText("File", d.path, sizeof d.path);
  ImGui::SameLine();
  if (ImGui::Button("Browse...")) browse(s, d.open, d.path, "LIF layout file", false, {".json", ".lif"});
  ImGui::TextDisabled(
      "A VDMA LIF layout (1.0 or the 2.0 draft): its edges become the routes (they replace the\n"
      "project's), its stations pick-and-place zones. NURBS edges are followed exactly.");
  ImGui::InputText("Layout id (if several)", d.layout_id, sizeof d.layout_id);
  ImGui::InputText("Vehicle type (if several)", d.vehicle_type, sizeof d.vehicle_type);
  ImGui::InputDouble("Station zone d_max, m", &d.zone_d_max, 0.05, 0.1, "%.3f");
  ImGui::InputDouble("Station zone side, m", &d.zone_size, 0.1, 0.5, "%.2f");
  d.zone_d_max = std::clamp(d.zone_d_max, 0.001, 100.0);
  d.zone_size = std::clamp(d.zone_size, 0.01, 1000.0);
  ImGui::EndDisabled();
  ImGui::PopItemWidth();
  error_line(d.error);
  if (busy) {
    ImGui::TextUnformatted("reading the layout...");
  } else {
    ImGui::BeginDisabled(d.path[0] == 0);
    if (ImGui::Button("Import")) start_layout_import(s);
    ImGui::EndDisabled();
  }
  close_and_end(d.open, busy);
}

}  // namespace waymark::panels
