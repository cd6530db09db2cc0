// File > Import layout: the same use case as `waymark import-layout` (imports::import_lif, then
// imports::apply_layout), the file read as a task and applied on the UI thread as one undo step.
#include "ui/panels/layout_dialog.hpp"

#include <imgui.h>

#include <algorithm>

#include "ui/panels/dialog.hpp"

namespace waymark::panels {

void start_layout_import(EditorState& s) {
  auto& d = s.layout;
  imports::LayoutImportOptions o;
  if (d.layout_id[0]) o.layout_id = std::string(d.layout_id);
  if (d.level[0]) o.level = std::string(d.level);
  if (d.vehicle_type[0]) o.vehicle_type = std::string(d.vehicle_type);
  if (d.vehicle_width > 0) o.vehicle_width = d.vehicle_width;
  o.zone_d_max = d.zone_d_max;
  o.zone_size = d.zone_size;
  const std::filesystem::path file = d.path;
  d.running = s.tasks.run<imports::ImportedLayout>(
      "reading " + file.filename().string(),
      [file, o](const base::CancelToken&, const base::ProgressFn&) { return imports::import_lif(file, o); });
  d.error.clear();
}

void draw_layout_import(EditorState& s) {
  auto& d = s.layout;
  if (d.running && d.running.done()) {
    // Applied to a copy first: a layout with no drivable route leaves the project as it was.
    try {
      auto layout = d.running.take();
      project::Project p = s.doc.project();
      imports::apply_layout(p, layout);
      s.doc.edit("Import layout", [&](project::Project& q) { q = p; });
      std::string msg =
          "layout " + layout.layout_id + " imported: " + std::to_string(p.trajectories.size()) + " routes, " +
          std::to_string(layout.zones.size()) + " station zones" +
          (layout.corridors.empty() ? "" : ", " + std::to_string(layout.corridors.size()) + " corridor zones");
      for (const auto& n : layout.notes) msg += "; " + n;
      notify(s, msg);
      s.canvas.fit();
      d.open = false;
    } catch (const std::exception& e) {
      d.error = e.what();
    }
  }
  if (!begin_dialog("Import layout", d.open)) return;
  const float ui = s.ui_scale;
  ImGui::PushItemWidth(360 * ui);
  const bool busy = static_cast<bool>(d.running);
  ImGui::BeginDisabled(busy);
  file_field(s, d.open, d.path, "LIF layout file", false, {".json", ".lif"});
  ImGui::TextDisabled(
      "A VDMA LIF layout (1.0 or 2.0): its edges become the routes (they replace the project's),\n"
      "its stations pick-and-place zones, its corridors zones with the d_max they leave. One level\n"
      "is imported, all its layouts joined; edges to another level are left out. NURBS edges are\n"
      "followed exactly.");
  ImGui::InputText("Layout id (if several)", d.layout_id, sizeof d.layout_id);
  ImGui::InputText("or level id", d.level, sizeof d.level);
  ImGui::InputText("Vehicle type (if several)", d.vehicle_type, sizeof d.vehicle_type);
  ImGui::InputDouble("Vehicle width, m (0: unknown)", &d.vehicle_width, 0.05, 0.1, "%.2f");
  d.vehicle_width = std::clamp(d.vehicle_width, 0.0, 100.0);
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
