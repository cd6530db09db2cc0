#include "ui/canvas/overlay.hpp"

#include <cstdio>

#include "ui/document/edits.hpp"
#include "ui/render/draw_scene.hpp"

namespace waymark::canvas {
namespace {

using K = document::Selection::Kind;
using V2 = Eigen::Vector2d;

constexpr ImU32 accent = IM_COL32(255, 140, 0, 255), white = IM_COL32(255, 255, 255, 255);
constexpr ImU32 ink = IM_COL32(20, 20, 20, 255), locate_colour = IM_COL32(200, 0, 200, 255);

struct Overlay {
  const Canvas& c;
  const project::Project& p;
  ImDrawList* dl;
  ImVec2 origin;
  float ui;

  ImVec2 px(const V2& w) const {
    const V2 q = c.view.to_pixel(w);
    return ImVec2(origin.x + static_cast<float>(q.x()), origin.y + static_cast<float>(q.y()));
  }
  void handle(const V2& w, bool strong) const {
    const ImVec2 q = px(w);
    const float h = (strong ? 5.0f : 3.5f) * ui;
    dl->AddRectFilled(ImVec2(q.x - h, q.y - h), ImVec2(q.x + h, q.y + h), strong ? accent : white);
    dl->AddRect(ImVec2(q.x - h, q.y - h), ImVec2(q.x + h, q.y + h), accent, 0.0f, 0, 1.5f * ui);
  }
  void polygon_handles(const model::Polygon* poly, int strong) const {
    if (!poly) return;
    for (size_t i = 0; i < poly->size(); ++i) {
      dl->AddLine(px((*poly)[i]), px((*poly)[(i + 1) % poly->size()]), accent, 1.5f * ui);
      handle((*poly)[i], static_cast<int>(i) == strong);
    }
  }
};

void selection(const Overlay& o, const document::Selection& s) {
  const auto& p = o.p;
  switch (s.kind) {
    case K::trajectory:
    case K::waypoint:
      if (s.index >= 0 && s.index < static_cast<int>(p.trajectories.size())) {
        const auto& w = p.trajectories[s.index].waypoints;
        for (size_t i = 0; i < w.size(); ++i) o.handle(w[i].p, s.kind == K::waypoint && static_cast<int>(i) == s.sub);
      }
      break;
    case K::landmark:
      if (s.index >= 0 && s.index < static_cast<int>(p.landmarks.size()))
        o.dl->AddCircle(o.px(p.landmarks[s.index].position()), 11.0f * o.ui, accent, 24, 2.0f * o.ui);
      break;
    case K::region:
    case K::region_vertex:
    case K::allowed:
    case K::allowed_vertex:
    case K::forbidden:
    case K::forbidden_vertex:
    case K::area:
    case K::area_vertex: o.polygon_handles(document::polygon_of(p, s.kind, s.index), s.sub); break;
    case K::robot:
      if (const auto& f = p.formation; f && s.index >= 0 && s.index < f->team.size()) {
        const ImVec2 q = o.px(f->team.robots[s.index].position);
        o.dl->AddCircle(q, 14.0f * o.ui, accent, 32, 2.0f * o.ui);
        // d_min disc: how close the others may come.
        o.dl->AddCircle(q, static_cast<float>(f->team.d_min * o.c.view.px_per_m), IM_COL32(255, 140, 0, 110), 64,
                        1.0f * o.ui);
      }
      break;
    default: break;
  }
}

// The selected marker's label once more, over the ring: the ring crossed its number (issue 47 point 4). The
// label is the scene's own, where the label placer put it.
void selected_label(const Overlay& o, const document::Selection& s) {
  if (s.kind != K::landmark || s.index < 0 || s.index >= static_cast<int>(o.p.landmarks.size())) return;
  const V2 at = o.p.landmarks[s.index].position();
  for (const auto& layer : o.c.scene.current.layers) {
    if (layer.id != scene::LayerId::landmarks) continue;
    for (const auto& it : layer.items)
      if (const auto* t = std::get_if<scene::Text>(&it); t && t->space == scene::Space::world && t->position == at) {
        render::DrawOptions d;
        d.origin = o.origin;
        d.background = false;
        render::draw_layer(o.dl, scene::Layer{layer.id, {*t}}, o.c.view, d);
        return;
      }
  }
}

// The trajectory tool: the segment the next click adds.
void trajectory_tool(const Overlay& o) {
  const auto& c = o.c;
  if (c.tool != Tool::trajectory || !c.cursor || c.active_trajectory < 0 ||
      c.active_trajectory >= static_cast<int>(o.p.trajectories.size()))
    return;
  const auto& t = o.p.trajectories[c.active_trajectory];
  if (t.waypoints.empty() || t.closed) return;
  o.dl->AddLine(o.px(t.waypoints.back().p), o.px(*c.cursor), IM_COL32(255, 140, 0, 160), 1.5f * o.ui);
}

// The polygon tools (regions, mounting zones): the corners so far and the edge to the cursor.
void polygon_tool(const Overlay& o) {
  const auto& poly = o.c.polygon;
  if (poly.empty()) return;
  for (size_t i = 0; i + 1 < poly.size(); ++i) o.dl->AddLine(o.px(poly[i]), o.px(poly[i + 1]), accent, 2.0f * o.ui);
  if (o.c.cursor) o.dl->AddLine(o.px(poly.back()), o.px(*o.c.cursor), IM_COL32(255, 140, 0, 150), 1.5f * o.ui);
  for (const auto& q : poly) o.handle(q, false);
}

void rectangle_tool(const Overlay& o) {
  const auto& c = o.c;
  if (c.tool != Tool::region_rect || !c.drag_start || !c.drag_now) return;
  o.dl->AddRectFilled(o.px(*c.drag_start), o.px(*c.drag_now), IM_COL32(255, 140, 0, 50));
  o.dl->AddRect(o.px(*c.drag_start), o.px(*c.drag_now), accent, 0.0f, 0, 2.0f * o.ui);
}

void measure_tool(const Overlay& o) {
  const auto& c = o.c;
  if (!c.measure_a || !c.measure_b) return;
  const float ui = o.ui;
  const ImVec2 a = o.px(*c.measure_a), b = o.px(*c.measure_b);
  o.dl->AddLine(a, b, ink, 2.0f * ui);
  o.dl->AddCircleFilled(a, 3.0f * ui, ink);
  o.dl->AddCircleFilled(b, 3.0f * ui, ink);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f m", (*c.measure_b - *c.measure_a).norm());
  const ImVec2 mid((a.x + b.x) / 2 + 8 * ui, (a.y + b.y) / 2 - 18 * ui);
  const ImVec2 ts = ImGui::CalcTextSize(buf);
  o.dl->AddRectFilled(mid, ImVec2(mid.x + ts.x + 6, mid.y + ts.y + 2), IM_COL32(255, 255, 255, 220));
  o.dl->AddText(ImVec2(mid.x + 3, mid.y + 1), ink, buf);
}

// Auto-place in progress: its landmarks so far, hollow (not yet part of the document).
void provisional_landmarks(const Overlay& o) {
  scene::Marker placed;
  placed.shape = scene::MarkerShape::triangle;
  placed.size = 16.0f * o.ui;
  placed.fill = scene::rgb(255, 255, 255, 200);
  placed.outline = {scene::rgb(255, 140, 0), 2.0f * o.ui};
  for (const auto& w : o.c.provisional) render::draw_marker(o.dl, placed, o.px(w));
}

// Hover-to-locate from a plot: a ring and a cross hair on the step's position.
void locate(const Overlay& o) {
  if (!o.c.locate) return;
  const float ui = o.ui;
  const ImVec2 q = o.px(*o.c.locate);
  o.dl->AddCircle(q, 12.0f * ui, locate_colour, 24, 2.5f * ui);
  o.dl->AddLine(ImVec2(q.x - 18 * ui, q.y), ImVec2(q.x + 18 * ui, q.y), locate_colour, 1.5f * ui);
  o.dl->AddLine(ImVec2(q.x, q.y - 18 * ui), ImVec2(q.x, q.y + 18 * ui), locate_colour, 1.5f * ui);
}

}  // namespace

void draw_overlay(const Canvas& c, const document::Document& doc, ImDrawList* dl, const ImVec2& origin, float ui) {
  const Overlay o{c, doc.project(), dl, origin, ui};
  selection(o, doc.selection);
  selected_label(o, doc.selection);
  trajectory_tool(o);
  polygon_tool(o);
  rectangle_tool(o);
  measure_tool(o);
  provisional_landmarks(o);
  locate(o);
}

}  // namespace waymark::canvas
