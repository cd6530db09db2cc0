// File > Import floor plan: the same use case as `waymark import-floorplan` (jobs::apply_floorplan). The
// file is read as a task; the dialog polls it without waiting, and a failed import leaves the project as
// it was.
#include "ui/panels/floorplan_dialog.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>

#include "core/jobs/imports.hpp"
#include "ui/panels/dialog.hpp"
#include "ui/panels/probe.hpp"

namespace waymark::panels {
namespace {

constexpr std::array<const char*, 5> unit_names = {"auto", "mm", "cm", "m", "inch"};

// What File > Import floor plan reads (issue 21: the browser listed only .json).
const std::vector<std::string> floorplan_extensions = {".dxf",  ".ifc", ".obj", ".gltf", ".glb", ".stl", ".ply",
                                                       ".fbx",  ".dae", ".3ds", ".off",  ".3mf", ".png", ".jpg",
                                                       ".jpeg", ".bmp", ".tga", ".yaml", ".yml"};
const std::vector<std::string> raster_extensions = {".png", ".jpg", ".jpeg", ".bmp", ".tga"};

bool is_dxf(const std::string& path) { return has_extension(path, {".dxf"}); }
bool is_raster(const std::string& path) { return has_extension(path, raster_extensions); }
bool is_ros_map(const std::string& path) { return has_extension(path, {".yaml", ".yml"}); }

// The DXF's layer list, scanned as a task whenever the path changes; all layers on, except that of a
// Waymark drawing only FLOORPLAN is (its routes and markers are no walls).
void follow_layers(EditorState& s, FloorplanDialog& d) {
  const std::string path = d.path;
  if (path != d.layers_of) {
    d.layers_of = path;
    d.layer_counts.clear();
    d.layer_on.clear();
    d.layer_scan = {};  // a scan of the path before is cancelled
    std::error_code ec;
    if (is_dxf(path) && std::filesystem::is_regular_file(path, ec))
      d.layer_scan = s.tasks.run<std::map<std::string, int>>(
          "reading the DXF's layers",
          [path](const base::CancelToken&, const base::ProgressFn&) { return imports::dxf_layer_counts(path); });
  }
  if (d.layer_scan && d.layer_scan.done()) {
    try {
      d.layer_counts = d.layer_scan.take();
    } catch (const std::exception& e) {
      d.error = e.what();
    }
    const bool waymark =
        d.layer_counts.count("FLOORPLAN") && d.layer_counts.count("ROUTES") && d.layer_counts.count("MARKERS");
    for (const auto& [name, count] : d.layer_counts) d.layer_on[name] = !waymark || name == "FLOORPLAN";
  }
}

imports::FloorplanImportOptions options_of(const FloorplanDialog& d) {
  imports::FloorplanImportOptions o;
  o.units = unit_names[static_cast<size_t>(d.units)];
  o.origin = {d.origin[0], d.origin[1]};
  o.rotation_deg = d.rotation_deg;
  o.opacity = d.opacity;
  if (d.own_cut) o.cut_height = d.cut_height;
  o.occupied_areas = d.forbid_occupied && is_ros_map(d.path);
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
  return o;
}

// The import's outcome, once: applied as one undo step, or its message shown with the project untouched.
void finish_import(EditorState& s, imports::ImportedFloorplan imported, bool add) {
  auto& d = s.floorplan;
  try {
    const std::size_t outlines = imported.plan.outline_count();
    const auto notes = imported.plan.notes;
    std::size_t forbidden = 0;
    const bool forbid = d.forbid_occupied && is_ros_map(d.path);
    s.doc.edit(add ? "Add floor plan layers" : "Import floor plan", [&](project::Project& p) {
      forbidden = jobs::apply_floorplan(p, std::move(imported), project_file(s), forbid, add);
    });
    std::string msg = std::string(add ? "floor plan layers added: " : "floor plan imported: ") +
                      std::to_string(outlines) + " outlines";
    if (forbid) msg += ", " + std::to_string(forbidden) + " occupied areas forbidden for mounting";
    for (const auto& n : notes) msg += "; " + n;
    notify(s, msg);
    s.canvas.fit();
    d.open = false;
  } catch (const std::exception& e) {
    d.error = e.what();
  }
}

// A finished read: applied at once, or, when the project has a plan already, held for the question.
void take_import(EditorState& s) {
  auto& d = s.floorplan;
  try {
    auto imported = d.running.take();
    if (s.doc.project().floorplan)
      d.pending = std::move(imported);
    else
      finish_import(s, std::move(imported), false);
  } catch (const base::Cancelled&) {
    d.error = "cancelled";
  } catch (const std::exception& e) {
    d.error = e.what();
  }
}

// A second plan: add its layers to the first, or replace the first. Nothing changes until the answer.
void ask_add_or_replace(EditorState& s) {
  auto& d = s.floorplan;
  if (!d.pending) return;
  ImGui::OpenPopup("A floor plan is there already");
  if (!ImGui::BeginPopupModal("A floor plan is there already", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("The project has %s. Add the layers of %s to it, or replace it?",
              std::filesystem::path(s.doc.project().floorplan->path).filename().string().c_str(),
              std::filesystem::path(d.pending->plan.path).filename().string().c_str());
  const Answer answer = two_ways_or_cancel("Add its layers", "floorplan add", "Replace the plan", "floorplan replace");
  if (answer != Answer::none) {
    auto imported = std::move(*d.pending);
    d.pending.reset();
    ImGui::CloseCurrentPopup();
    if (answer != Answer::cancel) finish_import(s, std::move(imported), answer == Answer::first);
  }
  ImGui::EndPopup();
}

// The image with the two points the user clicks on it: pixel 1, then pixel 2, then pixel 1 again.
void raster_preview(EditorState& s, FloorplanDialog& d) {
  ImGui::TextWrapped(
      "Click two points on the plan whose real distance you know, then type it. Pixels count x from the left "
      "and y down from the top; pixel 1 lands at the position below, and the image's up is +y (north up).");
  const auto px = s.canvas.pictures.pixels(d.path);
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
  record_item("floorplan preview");
  const ImVec2 lo = ImGui::GetItemRectMin();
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

void start_floorplan_import(EditorState& s) {
  auto& d = s.floorplan;
  const std::filesystem::path file = d.path;
  d.running = s.tasks.run<imports::ImportedFloorplan>(
      "importing " + file.filename().string(),
      [file, o = options_of(d)](const base::CancelToken& cancel, const base::ProgressFn& progress) {
        return imports::import_floorplan(file, o, &cancel, progress);
      });
  d.error.clear();
}

void draw_floorplan_import(EditorState& s) {
  auto& d = s.floorplan;
  if (d.running && d.running.done()) take_import(s);
  if (!begin_dialog("Import floor plan", d.open)) return;
  ask_add_or_replace(s);
  const float ui = s.ui_scale;
  ImGui::PushItemWidth(360 * ui);
  const bool busy = static_cast<bool>(d.running);
  ImGui::BeginDisabled(busy);
  file_field(s, d.open, d.path, "Floor plan file", false, floorplan_extensions);
  ImGui::TextDisabled(
      "DXF (lines, polylines, 3D faces, blocks; no arcs, circles or text), IFC, OBJ, glTF,\n"
      "STL, PLY and the other formats assimp reads; PNG or JPG placed by two pixels;\n"
      "a ROS map (its map_server .yaml), placed by its resolution and origin.");
  const bool raster = is_raster(d.path), ros = is_ros_map(d.path);
  follow_layers(s, d);
  if (ros) {
    // A map carries its own resolution: no units and no cut; the origin and rotation below move its frame.
    ImGui::Checkbox("Forbid mounting on occupied cells", &d.forbid_occupied);
  } else if (!raster) {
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
    const base::Progress p = d.running.progress();
    ImGui::ProgressBar(p.fraction >= 0 ? static_cast<float>(p.fraction) : 0.0f, ImVec2(360 * ui, 0),
                       (p.stage + " " + p.detail).c_str());
    if (ImGui::Button("Cancel import")) {
      d.running = {};  // cancelled; the runner joins it
      d.error = "cancelled";
    }
  } else {
    bool any_layer = d.layer_on.empty();
    for (const auto& [name, on] : d.layer_on) any_layer = any_layer || on;
    ImGui::BeginDisabled(d.path[0] == 0 || !any_layer);
    if (ImGui::Button("Import")) start_floorplan_import(s);
    ImGui::EndDisabled();
  }
  close_and_end(d.open, busy);
}

}  // namespace waymark::panels
