#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/base/compare_text.hpp"
#include "core/imports/floorplan_files.hpp"
#include "core/imports/floorplan_import.hpp"
#include "ui/document/edits.hpp"
#include "ui/panels/panels.hpp"

namespace waymark::panels {
namespace {

using K = document::Selection::Kind;

// A field edit as one undo step: a slider or text drag merges until the item is let go.
void commit(panels::EditorState& s, const char* name, const std::function<void(project::Project&)>& f) {
  s.doc.edit(name, f, std::string("inspector:") + name);
  if (ImGui::IsItemDeactivatedAfterEdit() || !ImGui::IsItemActive()) s.doc.end_merge();
}

bool input_text(const char* label, std::string& value) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s", value.c_str());
  if (!ImGui::InputText(label, buf, sizeof buf)) return false;
  value = buf;
  return true;
}

void trajectory(panels::EditorState& s, int ti, int wi) {
  const auto& t = s.doc.project().trajectories[ti];
  std::string name = t.name;
  if (input_text("Name", name))
    commit(s, "Rename trajectory", [&](project::Project& p) { p.trajectories[ti].name = name; });
  bool closed = t.closed;
  if (ImGui::Checkbox("Closed loop", &closed))
    commit(s, "Close loop", [&](project::Project& p) { p.trajectories[ti].closed = closed; });
  bool own = t.cruise_speed.has_value();
  double v = t.cruise_speed.value_or(s.doc.project().robot.cruise_speed);
  if (ImGui::Checkbox("Own cruise speed", &own))
    commit(s, "Cruise speed", [&](project::Project& p) {
      p.trajectories[ti].cruise_speed = own ? std::optional<double>(v) : std::nullopt;
    });
  if (own && ImGui::InputDouble("Speed m/s", &v, 0.05, 0.1, "%.2f") && v > 0.01)
    commit(s, "Cruise speed", [&](project::Project& p) { p.trajectories[ti].cruise_speed = v; });
  ImGui::Text("%zu waypoints", t.waypoints.size());
  if (wi >= 0 && wi < static_cast<int>(t.waypoints.size())) {
    ImGui::Separator();
    ImGui::Text("Waypoint %d", wi);
    double xy[2] = {t.waypoints[wi].p.x(), t.waypoints[wi].p.y()};
    if (ImGui::InputScalarN("x, y m", ImGuiDataType_Double, xy, 2, nullptr, nullptr, "%.3f"))
      commit(s, "Move waypoint", [&](project::Project& p) { document::move_waypoint(p, ti, wi, {xy[0], xy[1]}); });
    double dwell = t.waypoints[wi].dwell;
    if (ImGui::InputDouble("Dwell s", &dwell, 0.5, 1.0, "%.1f") && dwell >= 0)
      commit(s, "Dwell", [&](project::Project& p) { p.trajectories[ti].waypoints[wi].dwell = dwell; });
  }
  // Its analysis, when the results belong to this revision.
  const auto& r = s.live.results();
  if (r && r->analysis && ti < static_cast<int>(r->analysis->trajectories.size())) {
    const auto& a = r->analysis->trajectories[ti];
    ImGui::Separator();
    if (!a.broken.empty()) {
      ImGui::TextColored(ImVec4(0.85f, 0.1f, 0.1f, 1), "cannot be analysed: %s", a.broken.c_str());
      return;
    }
    ImGui::Text("T = %d steps, t_max = %d", a.trajectory.T(), a.apriori.t_max);
    ImGui::Text("driven within %.3f m of the drawing (tolerance %.3f m)", a.trajectory.max_deviation,
                a.trajectory.tolerance);
    ImGui::TextColored(a.guarantee_holds() ? ImVec4(0.1f, 0.6f, 0.2f, 1) : ImVec4(0.85f, 0.1f, 0.1f, 1), "%s",
                       a.guarantee_holds() ? "guarantee holds" : "guarantee fails");
    ImGui::Text("worst a_t / d_max = %s at t = %d",
                base::compare_text(a.worst_ratio, a.worst_ratio > 1.0 ? ">" : "<=", 1.0).c_str(), a.worst_t);
  }
}

void landmark(panels::EditorState& s, int li) {
  const auto& l = s.doc.project().landmarks[li];
  if (l.number > 0)
    ImGui::Text("Marker %d (landmark %s)", l.number, l.id.c_str());
  else
    ImGui::Text("Landmark %s", l.id.c_str());
  double xy[2] = {l.x, l.y};
  if (ImGui::InputScalarN("x, y m", ImGuiDataType_Double, xy, 2, nullptr, nullptr, "%.3f"))
    commit(s, "Move landmark", [&](project::Project& p) { document::move_landmark(p, li, {xy[0], xy[1]}); });
  bool fixed = l.fixed;
  if (ImGui::Checkbox("Fixed (installed)", &fixed))
    commit(s, "Fix landmark", [&](project::Project& p) { p.landmarks[li].fixed = fixed; });
  std::string label = l.label;
  if (input_text("Label", label))
    commit(s, "Label landmark", [&](project::Project& p) { p.landmarks[li].label = label; });
}

void region(panels::EditorState& s, int ri) {
  const auto& g = s.doc.project().regions[ri];
  std::string name = g.name;
  if (input_text("Name", name)) commit(s, "Rename region", [&](project::Project& p) { p.regions[ri].name = name; });
  double d = g.d_max;
  if (ImGui::InputDouble("d_max m", &d, 0.01, 0.1, "%.3f") && d > 0)
    commit(s, "Region d_max", [&](project::Project& p) { p.regions[ri].d_max = d; });
  if (ImGui::Button("Pick and place zone (0.2 m)"))
    commit(s, "Region d_max", [&](project::Project& p) { p.regions[ri].d_max = document::pick_and_place_d_max; });
  if (g.rect) ImGui::TextDisabled("A rectangle until a corner moves.");
}

// A free-navigation area (docs/model.md, Free navigation): its fields, and what the analysis says of its lanes.
void area(panels::EditorState& s, int ai) {
  const auto& a = s.doc.project().areas[ai];
  ImGui::Text("Free-navigation area %d", ai);
  ImGui::TextDisabled("Robots drive anywhere inside; racks, walls and holes are left out, robot.radius clear.");
  std::string name = a.name;
  if (input_text("Name", name)) {
    const auto& areas = s.doc.project().areas;
    if (name.empty() || std::any_of(areas.begin(), areas.end(), [&](const model::Area& b) { return b.name == name; }))
      panels::notify(s, "an area needs a name no other area has (its lanes are named after it)", true);
    else
      commit(s, "Rename area", [&](project::Project& p) { p.areas[ai].name = name; });
  }
  // A value the area may have of its own, else the project's.
  auto optional_field = [&](const char* own_label, const char* label, std::optional<double> model::Area::*member,
                            double fallback, double lo, double hi) {
    bool own = (a.*member).has_value();
    double v = (a.*member).value_or(fallback);
    if (ImGui::Checkbox(own_label, &own))
      commit(s, own_label,
             [&](project::Project& p) { p.areas[ai].*member = own ? std::optional<double>(v) : std::nullopt; });
    if (own && ImGui::InputDouble(label, &v, 0.01, 0.1, "%.3f") && v >= lo && v <= hi)
      commit(s, label, [&](project::Project& p) { p.areas[ai].*member = v; });
  };
  const auto& pr = s.doc.project();
  optional_field("Own d_max", "d_max m", &model::Area::d_max, pr.d_max, 1e-3, 100.0);
  optional_field("Own speed", "speed m/s", &model::Area::speed, pr.robot.cruise_speed, 0.01, 20.0);
  double spacing = a.lane_spacing;
  if (ImGui::InputDouble("lane spacing m", &spacing, 0.1, 0.5, "%.2f") && spacing >= model::min_lane_spacing &&
      spacing <= model::max_lane_spacing)
    commit(s, "Lane spacing", [&](project::Project& p) { p.areas[ai].lane_spacing = spacing; });
  int headings = a.headings;
  if (ImGui::InputInt("headings", &headings, 2, 2) && headings >= 2 && headings <= model::max_headings &&
      headings % 2 == 0)
    commit(s, "Lane headings", [&](project::Project& p) { p.areas[ai].headings = headings; });
  if (!a.holes.empty()) ImGui::Text("%zu holes", a.holes.size());
  bool lanes = s.canvas_settings.layers.has(scene::LayerId::lanes);
  if (ImGui::Checkbox("Show the lanes", &lanes)) s.canvas_settings.layers.set(scene::LayerId::lanes, lanes);
  const auto& r = s.live.results();
  if (r && r->analysis && ai < static_cast<int>(r->analysis->areas.size())) {
    const auto& e = r->analysis->areas[ai];
    ImGui::TextColored(e.holds() ? ImVec4(0.1f, 0.5f, 0.25f, 1) : ImVec4(0.85f, 0.15f, 0.1f, 1),
                       "%s hold (%.0f m)", e.holding_text().c_str(), e.length);
    ImGui::TextDisabled("entry covariance %.1f x Sigma_0; largest carry %.3f", e.scale, e.carry);
  }
}

// Any polygon (region, mounting area, forbidden zone): its size, every corner editable, the selected one
// removable. `vertex`: the selected corner or -1.
void polygon(panels::EditorState& s, K kind, int index, int vertex) {
  const model::Polygon* poly = document::polygon_of(s.doc.project(), kind, index);
  if (!poly) return;
  ImGui::Text("%zu corners, area %.2f m^2, perimeter %.2f m", poly->size(), model::polygon_area(*poly),
              model::polygon_perimeter(*poly));
  const float row = ImGui::GetFrameHeightWithSpacing();
  if (ImGui::BeginChild("corners", ImVec2(0, std::min<float>(8.5f, static_cast<float>(poly->size())) * row), true)) {
    for (int i = 0; i < static_cast<int>(poly->size()); ++i) {
      ImGui::PushID(i);
      double xy[2] = {(*poly)[i].x(), (*poly)[i].y()};
      char label[32];
      std::snprintf(label, sizeof label, "%s%d", i == vertex ? "> corner " : "corner ", i);
      if (ImGui::InputScalarN(label, ImGuiDataType_Double, xy, 2, nullptr, nullptr, "%.3f"))
        commit(s, "Move corner", [&](project::Project& p) {
          document::move_vertex(p, kind, index, i, {xy[0], xy[1]});
        });
      ImGui::PopID();
    }
  }
  ImGui::EndChild();
  if (vertex >= 0 && vertex < static_cast<int>(poly->size()) && poly->size() > 3 && ImGui::Button("Remove corner")) {
    document::Selection corner{kind, index, vertex};
    s.doc.edit("Remove corner", [&](project::Project& p) { document::delete_selected(p, corner); });
    const K whole = kind == K::region_vertex    ? K::region
                    : kind == K::allowed_vertex ? K::allowed
                    : kind == K::area_vertex    ? K::area
                                                : K::forbidden;
    s.doc.selection = document::Selection::of(whole, index);
  }
}

void zone(panels::EditorState& s, K kind, int index, int vertex) {
  const bool allowed = kind == K::allowed || kind == K::allowed_vertex;
  ImGui::Text("%s %d", allowed ? "Mounting area" : "Forbidden zone", index);
  ImGui::TextDisabled("%s", allowed ? "Auto-place puts landmarks only inside mounting areas."
                                    : "Auto-place puts no landmark inside a forbidden zone.");
  polygon(s, kind, index, vertex);
}

void robot(panels::EditorState& s, int i) {
  if (!s.doc.project().formation) return;
  formation::FormationSection f = *s.doc.project().formation;
  if (i >= f.team.size()) return;
  auto& r = f.team.robots[i];
  ImGui::Text("Robot %s", r.id.c_str());
  bool changed = false;
  double xy[2] = {r.position.x(), r.position.y()};
  if (ImGui::InputScalarN("x, y m", ImGuiDataType_Double, xy, 2, nullptr, nullptr, "%.3f")) {
    r.position = document::enforce_d_min(f.team, i, {xy[0], xy[1]});
    changed = true;
  }
  auto field = [&](const char* label, double& v, const char* fmt) {
    double x = v;
    if (ImGui::InputDouble(label, &x, 0, 0, fmt) && x > 0) v = x, changed = true;
  };
  field("sigma_V m/s", r.sigma_V, "%.4f");
  field("sigma_phi rad", r.sigma_phi, "%.4f");
  field("sigma_rho m", r.sigma_rho, "%.4f");
  field("sigma_theta rad", r.sigma_theta, "%.4f");
  bool abs = r.sigma_alpha.has_value();
  if (ImGui::Checkbox("Absolute position sensor", &abs)) {
    r.sigma_alpha = abs ? std::optional<double>(0.2) : std::nullopt;
    changed = true;
  }
  if (r.sigma_alpha) field("sigma_alpha m", *r.sigma_alpha, "%.3f");
  if (changed) commit(s, "Edit robot", [&](project::Project& p) { p.formation = f; });
  const auto& res = s.live.results();
  if (res && res->formation && i < res->formation->P_inf.rows() / 2) {
    const Eigen::Matrix2d P = res->formation->block(i);
    ImGui::Text("std dev x %.4f m, y %.4f m", std::sqrt(P(0, 0)), std::sqrt(P(1, 1)));
  }
}

// Line of sight per layer (docs/model.md): whether its outlines block the view and how high they stand;
// each change is one undo step, and the live analysis follows it.
void sight_layers(panels::EditorState& s) {
  const auto& layers = s.doc.project().floorplan->layers;
  ImGui::TextUnformatted("Layers that block the view:");
  for (size_t i = 0; i < layers.size(); ++i) {
    const auto& l = layers[i];
    ImGui::PushID(static_cast<int>(i));
    bool occludes = l.occludes, full = !l.height;
    double height = l.height.value_or(3.0);
    bool edited = ImGui::Checkbox("##occludes", &occludes);
    ImGui::SameLine();
    ImGui::Text("%s (%zu outlines)", l.name.c_str(), l.outlines.size());
    if (occludes) {
      ImGui::SameLine();
      edited |= ImGui::Checkbox("full height", &full);
      if (!full) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(90 * s.ui_scale);
        edited |= ImGui::InputDouble("m", &height, 0.5, 1.0, "%.2f", ImGuiInputTextFlags_EnterReturnsTrue);
      }
    }
    if (edited && (full || (height > 0.0 && height <= 1e3)))
      commit(s, "Layer height", [&](project::Project& q) {
        auto& ql = q.floorplan->layers[i];
        ql.occludes = occludes;
        ql.sight_given = true;
        ql.height = occludes && !full ? std::optional<double>(height) : std::nullopt;
      });
    ImGui::PopID();
  }
}

// Mounting surfaces (docs/model.md, Line of sight): which layers carry the landmarks of a surface-mounted
// profile. Without a list the layers that occlude do; the first change writes the list.
void surface_layers(panels::EditorState& s) {
  const auto& p = s.doc.project();
  if (!p.robot.surface_mounted) return;
  ImGui::TextUnformatted("Layers that carry landmarks (walls, columns, rack faces):");
  const auto chosen = p.mounting_surfaces();
  for (size_t i = 0; i < p.floorplan->layers.size(); ++i) {
    const auto& l = p.floorplan->layers[i];
    bool on = std::find(chosen.begin(), chosen.end(), &l) != chosen.end();
    ImGui::PushID(static_cast<int>(i) + 10000);
    if (ImGui::Checkbox(l.name.c_str(), &on)) {
      const std::string name = l.name;
      commit(s, "Mounting surfaces", [&](project::Project& q) {
        std::vector<std::string> names;
        for (const auto* layer : q.mounting_surfaces())
          if (layer->name != name) names.push_back(layer->name);
        if (on) names.push_back(name);
        q.mounting.surfaces = names;
      });
    }
    ImGui::PopID();
  }
  double spacing = p.mounting.surface_spacing;
  if (ImGui::InputDouble("spacing m", &spacing, 0.1, 0.5, "%.2f", ImGuiInputTextFlags_EnterReturnsTrue) &&
      spacing >= 0.01 && spacing <= 100.0)
    commit(s, "Surface spacing", [&](project::Project& q) { q.mounting.surface_spacing = spacing; });
}

// The imported floor plan moved, turned or scaled afterwards; each change is one undo step.
void floorplan(panels::EditorState& s) {
  const project::Floorplan& layer = *s.doc.project().floorplan;
  project::PlanTransform t = layer.transform;
  bool changed = false;
  double origin[2] = {t.origin.x(), t.origin.y()};
  if (ImGui::InputScalarN("Origin x, y m", ImGuiDataType_Double, origin, 2, nullptr, nullptr, "%.3f"))
    t.origin = {origin[0], origin[1]}, changed = true;
  changed |= ImGui::InputDouble("Rotation deg", &t.rotation_deg, 0.5, 5.0, "%.2f");
  double scale = t.scale;
  if (ImGui::InputDouble(layer.kind == project::FloorplanKind::raster ? "m per pixel" : "m per unit", &scale, 0.0, 0.0,
                         "%.6g") &&
      scale > 0.0)
    t.scale = scale, changed = true;
  ImGui::TextDisabled("%s, %zu outlines; origin: where the plan's (0, 0) lands", layer.path.c_str(),
                      layer.outline_count());
  ImGui::TextDisabled("On the canvas: the Floor plan tool (drag moves, shift turns, ctrl scales)");
  if (changed) {
    try {
      commit(s, "Place floor plan", [&](project::Project& q) { imports::place_floorplan(q, t); });
    } catch (const std::exception& e) {
      panels::notify(s, e.what(), true);
    }
  }
  sight_layers(s);
  surface_layers(s);
}

}  // namespace

void draw_inspector(panels::EditorState& s) {
  const auto sel = s.doc.selection;
  const auto& p = s.doc.project();
  auto in = [](int i, size_t n) { return i >= 0 && i < static_cast<int>(n); };
  ImGui::PushItemWidth(-110 * s.ui_scale);
  switch (sel.kind) {
    case K::trajectory:
      if (in(sel.index, p.trajectories.size())) trajectory(s, sel.index, -1);
      break;
    case K::waypoint:
      if (in(sel.index, p.trajectories.size())) trajectory(s, sel.index, sel.sub);
      break;
    case K::landmark:
      if (in(sel.index, p.landmarks.size())) landmark(s, sel.index);
      break;
    case K::region:
    case K::region_vertex:
      if (in(sel.index, p.regions.size())) {
        region(s, sel.index);
        polygon(s, sel.kind, sel.index, sel.kind == K::region_vertex ? sel.sub : -1);
      }
      break;
    case K::allowed:
    case K::allowed_vertex:
      if (in(sel.index, p.mounting.allowed.size()))
        zone(s, sel.kind, sel.index, sel.kind == K::allowed_vertex ? sel.sub : -1);
      break;
    case K::forbidden:
    case K::forbidden_vertex:
      if (in(sel.index, p.mounting.forbidden.size()))
        zone(s, sel.kind, sel.index, sel.kind == K::forbidden_vertex ? sel.sub : -1);
      break;
    case K::area:
    case K::area_vertex:
      if (in(sel.index, p.areas.size())) {
        area(s, sel.index);
        polygon(s, sel.kind, sel.index, sel.kind == K::area_vertex ? sel.sub : -1);
      }
      break;
    case K::robot: robot(s, sel.index); break;
    case K::none: {
      std::string name = p.name;
      if (input_text("Project", name)) commit(s, "Rename project", [&](project::Project& q) { q.name = name; });
      if (p.floorplan && ImGui::CollapsingHeader("Floor plan")) floorplan(s);
      if (ImGui::CollapsingHeader("Title block of the plans")) {
        auto field = [&](const char* label, const std::string& value, std::string project::SheetInfo::*member) {
          std::string v = value;
          if (input_text(label, v)) commit(s, "Title block", [&](project::Project& q) { q.sheet.*member = v; });
        };
        field("Author", p.sheet.author, &project::SheetInfo::author);
        field("Revision", p.sheet.revision, &project::SheetInfo::revision);
        field("Date", p.sheet.date, &project::SheetInfo::date);
        if (p.sheet.date.empty()) ImGui::TextDisabled("no date: the day of the export");
        double north = p.sheet.north_deg;
        if (ImGui::InputDouble("North, deg", &north, 1.0, 15.0, "%.1f") && std::isfinite(north))
          commit(s, "North", [&](project::Project& q) { q.sheet.north_deg = north; });
      }
      ImGui::Text("%zu trajectories, %zu landmarks, %zu regions", p.trajectories.size(), p.landmarks.size(),
                  p.regions.size());
      if (s.live.results() && s.live.results()->analysis) {
        const bool ok = s.live.results()->analysis->guarantee_holds();
        ImGui::TextColored(ok ? ImVec4(0.1f, 0.6f, 0.2f, 1) : ImVec4(0.85f, 0.1f, 0.1f, 1), "%s",
                           ok ? "the guarantee holds on every path" : "the guarantee fails somewhere");
      }
      if (s.live.results() && s.live.results()->formation) ImGui::Text("trace(P_inf) = %.5f m^2", s.live.results()->formation->trace);
      if (s.live.results() && !s.live.results()->formation_error.empty())
        ImGui::TextWrapped("%s", s.live.results()->formation_error.c_str());
      ImGui::TextDisabled("Click an item on the canvas to edit it.");
    }
  }
  if (!sel.empty() && ImGui::Button("Delete (Del)")) {
    s.doc.edit("Delete", [&](project::Project& q) { document::delete_selected(q, sel); });
    s.doc.selection = {};
  }
  ImGui::PopItemWidth();
}

}  // namespace waymark::panels
