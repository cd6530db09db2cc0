#include <imgui.h>

#include "ui/document/edits.hpp"
#include "ui/panels/panels.hpp"

namespace waymark::panels {

void draw_tools(panels::EditorState& s) {
  using canvas::Tool;
  auto& c = s.canvas;
  auto& cs = s.canvas_settings;
  const bool formation = s.doc.project().formation.has_value();
  const bool floorplan = s.doc.project().floorplan.has_value();
  // Leaving formation mode (undo, another project) leaves no tool active that the list no longer shows.
  if ((c.tool == Tool::robot && !formation) || (c.tool == Tool::floorplan && !floorplan)) c.tool = Tool::select;
  const Tool tools[] = {Tool::select,         Tool::trajectory, Tool::landmark,  Tool::region_rect,
                        Tool::region_polygon, Tool::allowed,    Tool::forbidden, Tool::area,
                        Tool::measure,        Tool::robot,      Tool::floorplan, Tool::sight};
  const char* keys[] = {
      "click: select, drag: move",
      "click: add waypoint; on a segment: insert; on the first: close",
      "click: place a landmark (on a marker too); alt+click or alt+drag: select or move one",
      "drag a rectangle",
      "click corners, Enter or the first corner closes",
      "click corners, Enter closes",
      "click corners, Enter closes",
      "click the floor's corners, Enter closes: robots drive anywhere inside (racks and walls are left "
      "out by themselves)",
      "drag to measure",
      "drag robots (d_min kept); shift+click: toggle edge",
      "drag: move the floor plan; shift+drag: turn it, ctrl+drag: scale it, about its centre; "
      "Esc during the drag puts it back",
      "click a point: the landmarks a robot there sees (green) and those walls or racks hide (red); "
      "select a landmark to see where it is seen from"};
  for (int i = 0; i < 11; ++i) {
    if ((tools[i] == Tool::robot && !formation) || (tools[i] == Tool::floorplan && !floorplan)) continue;
    if (ImGui::Selectable(canvas::tool_name(tools[i]), c.tool == tools[i])) {
      c.tool = tools[i];
      c.polygon.clear();
      c.active_trajectory = -1;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", keys[i]);
  }
  ImGui::Separator();
  ImGui::Checkbox("Snap to grid", &cs.snap);
  if (formation) ImGui::Checkbox("Snap robots too", &cs.snap_robots);
  ImGui::SetNextItemWidth(-1);
  ImGui::InputDouble("##grid", &cs.grid_step, 0.05, 0.5, "grid %.2f m");
  if (cs.grid_step < 0.01) cs.grid_step = 0.01;
  if (c.tool == Tool::region_rect || c.tool == Tool::region_polygon) {
    ImGui::SetNextItemWidth(-1);
    ImGui::InputDouble("##dmax", &cs.region_d_max, 0.01, 0.1, "d_max %.2f m");
    cs.region_d_max = std::max(cs.region_d_max, 0.01);
    if (ImGui::Button("Pick and place zone (0.2 m)")) {
      cs.region_d_max = document::pick_and_place_d_max;
      // A region already selected becomes one; otherwise the next one drawn is.
      const auto sel = s.doc.selection;
      if ((sel.kind == document::Selection::Kind::region || sel.kind == document::Selection::Kind::region_vertex) &&
          sel.index >= 0 && sel.index < static_cast<int>(s.doc.project().regions.size())) {
        s.doc.edit("Pick-and-place zone",
                   [&](project::Project& p) { p.regions[sel.index].d_max = document::pick_and_place_d_max; });
        panels::notify(
            s, "region \"" + s.doc.project().regions[sel.index].name + "\" is a pick-and-place zone: d_max 0.20 m");
      } else {
        panels::notify(s, "drag a rectangle on the canvas: it becomes a pick-and-place zone with d_max 0.20 m");
      }
    }
    ImGui::TextWrapped("next zone: d_max %.2f m%s", cs.region_d_max,
                       cs.region_d_max == document::pick_and_place_d_max ? " (pick and place)" : "");
  }
  if (c.tool == Tool::landmark) ImGui::Checkbox("New ones fixed", &cs.new_landmark_fixed);
  ImGui::Separator();
  ImGui::TextDisabled("Layers");
  auto layer = [&](scene::LayerId id, const char* label) {
    bool on = cs.layers.has(id);
    if (ImGui::Checkbox(label, &on)) cs.layers.set(id, on);
  };
  layer(scene::LayerId::ellipses, "Ellipses");
  layer(scene::LayerId::failures, "Failures");
  layer(scene::LayerId::fov, "Field of view");
  layer(scene::LayerId::legend, "Legend");
  ImGui::SetNextItemWidth(-1);
  ImGui::SliderInt("##every", &cs.ellipse_every, 1, 50, "ellipse every %d");
  ImGui::Separator();
  if (ImGui::Button("Fit (F)", ImVec2(-1, 0))) c.fit();
  ImGui::TextWrapped("Pan: right/middle drag or space+drag. Zoom: wheel.");
}

}  // namespace waymark::panels
