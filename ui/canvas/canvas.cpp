#include "ui/canvas/canvas.hpp"

#include <GLFW/glfw3.h>  // key codes only: the GLFW backend fills io.KeysDown with them
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "core/imports/floorplan_files.hpp"
#include "core/imports/floorplan_import.hpp"
#include "core/scene/build_detail.hpp"
#include "ui/canvas/hit_test.hpp"
#include "ui/canvas/overlay.hpp"
#include "ui/document/edits.hpp"
#include "ui/render/draw_scene.hpp"

namespace waymark::canvas {

using K = document::Selection::Kind;
using V2 = Eigen::Vector2d;

const char* tool_name(Tool t) {
  switch (t) {
    case Tool::select: return "Select";
    case Tool::trajectory: return "Trajectory";
    case Tool::region_rect: return "Region (rectangle)";
    case Tool::region_polygon: return "Region (polygon)";
    case Tool::landmark: return "Landmark";
    case Tool::allowed: return "Mounting area";
    case Tool::forbidden: return "Forbidden zone";
    case Tool::area: return "Free-navigation area";
    case Tool::measure: return "Measure";
    case Tool::robot: return "Formation";
    case Tool::floorplan: return "Floor plan";
    case Tool::sight: return "Sight";
  }
  return "?";
}

void zoom_at(scene::View& v, const V2& pixel, double factor) {
  const V2 before = v.to_world(pixel);
  v.px_per_m = std::clamp(v.px_per_m * factor, 0.5, 20000.0);
  const V2 after = v.to_world(pixel);
  v.centre += before - after;
}

namespace {

bool draggable(K k) {
  return k == K::waypoint || k == K::landmark || k == K::robot || k == K::region_vertex || k == K::allowed_vertex ||
         k == K::forbidden_vertex || k == K::region || k == K::allowed || k == K::forbidden || k == K::area ||
         k == K::area_vertex;
}

std::string drag_key(const document::Selection& s) {
  return "drag:" + std::to_string(static_cast<int>(s.kind)) + ":" + std::to_string(s.index) + ":" +
         std::to_string(s.sub);
}

void start_drag(Canvas& c, const document::Selection& s, const V2& handle, const V2& world) {
  c.dragging = true;
  c.drag_moved = false;
  c.drag_target = s;
  c.drag_offset = handle - world;
  c.drag_last = world;
}

// The floor-plan tool: a drag moves the plan, with Shift it turns and with Ctrl it scales about the
// plan's centre, from where the press found it (so the drag is one merged step, and Escape puts it back).
void drag_floorplan(Canvas& c, document::Document& doc, const V2& world) {
  const ImGuiIO& io = ImGui::GetIO();
  const V2 from = c.plan_press - c.plan_pivot, to = world - c.plan_pivot;
  const project::PlanTransform& start = c.plan_start->transform;
  project::PlanTransform t;
  if (io.KeyShift || io.KeyCtrl) {
    // On the pivot itself a turn or a scale has no direction: the plan stays as the last frame left it.
    if (!(from.norm() > 1e-9 && to.norm() > 1e-9)) return;
    t = io.KeyShift
            ? start.moved(V2::Zero(), std::atan2(to.y(), to.x()) - std::atan2(from.y(), from.x()), 1.0, c.plan_pivot)
            : start.moved(V2::Zero(), 0.0, to.norm() / from.norm(), c.plan_pivot);
  } else {
    t = start.moved(world - c.plan_press, 0.0, 1.0, c.plan_pivot);
  }
  const auto revision = doc.revision();
  try {
    doc.edit(
        "Place floor plan", [&](project::Project& p) { imports::place_floorplan(p, *c.plan_start, t); },
        "drag:floorplan");
  } catch (const std::exception&) {
    return;  // a scale beyond what a plan may have: the last good placement stays
  }
  c.drag_moved = c.drag_moved || doc.revision() != revision;
}

// Applies the drag of the current frame as one merged step (the press started it, release ends it).
void continue_drag(Canvas& c, document::Document& doc, const V2& world, const CanvasSettings& s) {
  if (c.tool == Tool::floorplan) return c.plan_start ? drag_floorplan(c, doc, world) : void();
  const auto t = c.drag_target;
  const bool snap = t.kind == K::robot ? s.snap_robots : s.snap;
  const V2 to = snap ? document::snap(world + c.drag_offset, s.grid_step) : V2(world + c.drag_offset);
  const std::string key = drag_key(t);
  const auto revision = doc.revision();
  switch (t.kind) {
    case K::waypoint:
      doc.edit(
          "Move waypoint", [&](project::Project& p) { document::move_waypoint(p, t.index, t.sub, to); }, key);
      break;
    case K::landmark:
      doc.edit(
          "Move landmark", [&](project::Project& p) { document::move_landmark(p, t.index, to); }, key);
      break;
    case K::robot:
      doc.edit(
          "Move robot", [&](project::Project& p) { document::move_robot(p, t.index, to); }, key);
      break;
    case K::region_vertex:
    case K::allowed_vertex:
    case K::forbidden_vertex:
    case K::area_vertex:
      doc.edit(
          "Move corner", [&](project::Project& p) { document::move_vertex(p, t.kind, t.index, t.sub, to); }, key);
      break;
    case K::region:
    case K::allowed:
    case K::forbidden:
    case K::area: {
      const V2 delta = world - c.drag_last;
      c.drag_last = world;
      doc.edit(
          "Move area", [&](project::Project& p) { document::translate_polygon(p, t.kind, t.index, delta); }, key);
      break;
    }
    default: break;
  }
  c.drag_moved = c.drag_moved || doc.revision() != revision;
}

void finish_polygon(Canvas& c, document::Document& doc, const CanvasSettings& s) {
  if (c.polygon.size() >= 3) {
    const auto poly = c.polygon;
    const Tool tool = c.tool;
    doc.edit(
        tool == Tool::region_polygon ? "Add region"
        : tool == Tool::allowed      ? "Add mounting area"
        : tool == Tool::area         ? "Add free-navigation area"
                                     : "Add forbidden zone",
        [&](project::Project& p) {
          if (tool == Tool::region_polygon) {
            doc.selection = document::Selection::of(K::region, document::add_polygon_region(p, poly, s.region_d_max));
          } else if (tool == Tool::area) {
            doc.selection = document::Selection::of(K::area, document::add_area(p, poly));
          } else if (tool == Tool::allowed) {
            p.mounting.allowed.push_back(poly);
            doc.selection = document::Selection::of(K::allowed, static_cast<int>(p.mounting.allowed.size()) - 1);
          } else {
            p.mounting.forbidden.push_back(poly);
            doc.selection = document::Selection::of(K::forbidden, static_cast<int>(p.mounting.forbidden.size()) - 1);
          }
        });
  }
  c.polygon.clear();
}

// One handler per tool: what a left click does (a drag continues in continue_drag).
struct Press {
  Canvas& c;
  document::Document& doc;
  const V2& world;  // where the click is
  const V2 pos;     // the same, snapped to the grid when snapping is on
  const Hit hit;
  const double tol;
  const CanvasSettings& s;
};

void press_select(const Press& e) {
  e.doc.selection = e.hit.what;
  if (draggable(e.hit.what.kind)) start_drag(e.c, e.hit.what, e.hit.handle, e.world);
}

void press_trajectory(const Press& e) {
  auto& c = e.c;
  auto& doc = e.doc;
  const auto& p = doc.project();
  const auto& hit = e.hit;
  const V2& pos = e.pos;
  if (hit.what.kind == K::waypoint) {
    const auto& t = p.trajectories[hit.what.index];
    if (hit.what.index == c.active_trajectory && hit.what.sub == 0 && t.waypoints.size() >= 3 && !t.closed) {
      const int ti = hit.what.index;
      doc.edit("Close loop", [&](project::Project& q) { q.trajectories[ti].closed = true; });
      c.active_trajectory = -1;
      return;
    }
    doc.selection = hit.what;
    c.active_trajectory = hit.what.index;
    start_drag(c, hit.what, hit.handle, e.world);
    return;
  }
  if (hit.what.kind == K::trajectory) {  // a click on a segment inserts a corner there
    const int ti = hit.what.index, seg = hit.what.sub;
    const auto sel = document::Selection::of(K::waypoint, ti, seg + 1);
    doc.selection = sel;
    doc.edit(
        "Insert waypoint", [&](project::Project& q) { document::insert_waypoint(q, ti, seg, pos); }, drag_key(sel));
    c.active_trajectory = ti;
    start_drag(c, sel, pos, e.world);
    return;
  }
  document::Selection sel;
  if (c.active_trajectory >= 0 && c.active_trajectory < static_cast<int>(p.trajectories.size()) &&
      !p.trajectories[c.active_trajectory].closed) {
    const int ti = c.active_trajectory;
    sel = document::Selection::of(K::waypoint, ti, static_cast<int>(p.trajectories[ti].waypoints.size()));
    doc.selection = sel;
    doc.edit(
        "Add waypoint", [&](project::Project& q) { document::add_waypoint(q, ti, pos); }, drag_key(sel));
  } else {
    const int ti = static_cast<int>(p.trajectories.size());
    sel = document::Selection::of(K::waypoint, ti, 0);
    doc.selection = sel;
    // A path of one point is not analysable yet; the worker reports it until the second click.
    doc.edit(
        "New trajectory", [&](project::Project& q) { document::add_trajectory(q, pos); }, drag_key(sel));
    c.active_trajectory = ti;
  }
  start_drag(c, sel, pos, e.world);
}

// The Landmark tool places a landmark wherever it is pressed, on a dense site too; Alt (or the Select
// tool) picks an existing one instead.
void press_landmark(const Press& e) {
  if (e.hit.what.kind == K::landmark && ImGui::GetIO().KeyAlt) {
    e.doc.selection = e.hit.what;
    start_drag(e.c, e.hit.what, e.hit.handle, e.world);
    return;
  }
  const auto sel = document::Selection::of(K::landmark, static_cast<int>(e.doc.project().landmarks.size()));
  e.doc.selection = sel;
  e.doc.edit(
      "Add landmark", [&](project::Project& q) { document::add_landmark(q, e.pos, e.s.new_landmark_fixed); },
      drag_key(sel));
  start_drag(e.c, sel, e.pos, e.world);
}

// The rectangle region and the measuring tape: both span from the press to the release.
void press_span(const Press& e) {
  e.c.drag_start = e.c.drag_now = e.pos;
  if (e.c.tool == Tool::measure) e.c.measure_a = e.c.measure_b = e.pos;
}

// Polygon regions and mounting zones: a click adds a corner, a click on the first corner closes it.
void press_polygon(const Press& e) {
  if (e.c.polygon.size() >= 3 && (e.c.polygon.front() - e.world).norm() <= e.tol)
    finish_polygon(e.c, e.doc, e.s);
  else
    e.c.polygon.push_back(e.pos);
}

// The floor plan as it is at the press, and its centre: the pivot for turning and scaling.
void press_floorplan(const Press& e) {
  auto& c = e.c;
  c.plan_start.reset();
  if (!e.doc.project().floorplan) return;  // the tool list offers the tool only with one
  const project::Floorplan& layer = *e.doc.project().floorplan;
  V2 lo = V2::Constant(INFINITY), hi = V2::Constant(-INFINITY);
  for (const auto& l : layer.layers)
    for (const auto& line : l.outlines)
      for (const auto& q : line) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  if (layer.raster)  // an image: the middle of its pixels
    c.plan_pivot = layer.transform.apply(V2(0.5 * layer.raster->width, 0.5 * layer.raster->height));
  else
    c.plan_pivot = lo.allFinite() && hi.allFinite() ? V2(0.5 * (lo + hi)) : layer.transform.origin;
  c.plan_start = layer;
  c.plan_press = e.world;
  start_drag(c, {}, e.world, e.world);
}

// Formation mode: drag a robot; shift-click a second robot toggles the edge between them.
void press_robot(const Press& e) {
  auto& c = e.c;
  const auto& hit = e.hit;
  if (hit.what.kind != K::robot) {
    e.doc.selection = {};
    c.edge_from = -1;
    return;
  }
  if (ImGui::GetIO().KeyShift && c.edge_from >= 0 && c.edge_from != hit.what.index) {
    const int i = c.edge_from, j = hit.what.index;
    e.doc.edit("Toggle edge", [&](project::Project& q) { document::toggle_edge(q, i, j); });
    return;
  }
  e.doc.selection = hit.what;
  c.edge_from = hit.what.index;
  start_drag(c, hit.what, hit.handle, e.world);
}

void press(Canvas& c, document::Document& doc, const V2& world, double tol, const CanvasSettings& s) {
  const Press e{c,
                doc,
                world,
                s.snap ? document::snap(world, s.grid_step) : world,
                hit_test(doc.project(), world, tol, c.tool == Tool::robot),
                tol,
                s};
  switch (c.tool) {
    case Tool::select: return press_select(e);
    case Tool::trajectory: return press_trajectory(e);
    case Tool::landmark: return press_landmark(e);
    case Tool::region_rect:
    case Tool::measure: return press_span(e);
    case Tool::region_polygon:
    case Tool::allowed:
    case Tool::forbidden:
    case Tool::area: return press_polygon(e);
    case Tool::robot: return press_robot(e);
    case Tool::floorplan: return press_floorplan(e);
    case Tool::sight: e.c.sight_point = e.world; return;
  }
}

void release(Canvas& c, document::Document& doc, const CanvasSettings& s) {
  if (c.tool == Tool::region_rect && c.drag_start && c.drag_now) {
    const V2 a = *c.drag_start, b = *c.drag_now;
    if (std::abs(a.x() - b.x()) > 1e-3 && std::abs(a.y() - b.y()) > 1e-3)
      doc.edit("Add region", [&](project::Project& q) {
        doc.selection = document::Selection::of(K::region, document::add_rect_region(q, a, b, s.region_d_max));
      });
  }
  c.drag_start.reset();
  c.drag_now.reset();
  c.dragging = false;
  doc.end_merge();
}

void keys(Canvas& c, document::Document& doc, const CanvasSettings& s) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || io.KeyCtrl) return;
  if (ImGui::IsKeyPressed(GLFW_KEY_F, false)) c.fit();
  if (ImGui::IsKeyPressed(GLFW_KEY_DELETE, false) || ImGui::IsKeyPressed(GLFW_KEY_BACKSPACE, false)) {
    const auto sel = doc.selection;
    if (!c.polygon.empty()) {
      c.polygon.pop_back();
    } else if (!sel.empty()) {
      doc.edit("Delete", [&](project::Project& q) { document::delete_selected(q, sel); });
      doc.selection = {};
    }
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_ENTER, false)) {
    if (!c.polygon.empty()) finish_polygon(c, doc, s);
    c.active_trajectory = -1;
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) {
    // Esc steps back one level: the shape being drawn, then the active path, then the selection.
    if (!c.polygon.empty() || c.measure_a || c.sight_point) {
      c.polygon.clear();
      c.measure_a.reset();
      c.measure_b.reset();
      c.sight_point.reset();
    } else if (c.active_trajectory >= 0) {
      c.active_trajectory = -1;
    } else {
      doc.selection = {};
      c.edge_from = -1;
    }
  }
}

// Handles of the selection and the previews of the tool in use, over the scene.
// Never waits: the first look starts the decode, a later frame finds the pixels (and rebuilds the scene).
bool refresh_picture(Canvas& c, const document::Document& doc) {
  if (c.picture_revision == doc.revision() && !c.picture_pending) return false;
  const bool was = c.picture.has_value();
  c.picture_revision = doc.revision();
  const auto& f = doc.project().floorplan;
  const bool raster = f && f->kind == project::FloorplanKind::raster;
  c.picture = raster ? c.pictures.floorplan_picture(
                           *f, doc.path().empty() ? std::filesystem::path("untitled.json") : doc.path())
                     : std::nullopt;
  c.picture_pending = raster && !c.picture;
  return c.picture.has_value() || was;
}

}  // namespace

std::string drag_readout(double trace_before, double trace_now) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "trace(P_inf) %.4g -> %.4g m^2 (%+.2f %%)", trace_before, trace_now,
                trace_before > 0.0 ? 100.0 * (trace_now / trace_before - 1.0) : 0.0);
  return buf;
}

namespace {

// A robot drag: what the team was when it began (the results then), and the change since (issue 47 point 6).
void follow_robot_drag(Canvas& c, const session::Results* results, double p_min) {
  if (!c.dragging || c.drag_target.kind != K::robot) {
    c.robot_before.reset();
    c.drag_readout.clear();
    return;
  }
  const int i = c.drag_target.index;
  const bool known = results && results->formation && results->team && i >= 0 && i < results->team->size() &&
                     results->formation->P_inf.rows() == 2 * results->team->size();
  if (!known) return;
  if (!c.robot_before) {
    scene::FormationInput::Before b;
    b.position = results->team->robots[i].position;
    b.P = results->formation->block(i);
    b.exaggeration = scene::detail::formation_exaggeration(formation_input(*results->team, results->formation.get(), p_min));
    c.robot_before = b;
    c.trace_before = results->formation->trace;
  }
  c.drag_readout = drag_readout(c.trace_before, results->formation->trace);
}

}  // namespace

std::vector<Eigen::Vector4d> readout_corner(const scene::View& v, float ui) {
  // The two readouts at the bottom right (the cursor's position, the labels left out), as wide as they get:
  // the label placer keeps marker labels and axis numbers out of them (issue 47 point 4).
  const double line = ImGui::GetTextLineHeight() + 4.0, gap = 6.0 * ui, w = v.width, h = v.height;
  const double cursor_w = ImGui::CalcTextSize("x -0000.000 m  y -0000.000 m").x + 18.0 * ui;
  const double left_out_w = ImGui::CalcTextSize("0000 labels left out where they would overlap: zoom in").x + 18.0 * ui;
  return {{w - cursor_w, h - gap - line, w, h}, {w - left_out_w, h - 2.0 * (gap + line), w, h - gap - line}};
}

namespace {

// Whether the scene was built for the view shown now.
bool scene_view_is_current(const Canvas& c) {
  return c.scene_view.centre == c.view.centre && c.scene_view.px_per_m == c.view.px_per_m &&
         c.scene_view.width == c.view.width && c.scene_view.height == c.view.height;
}

void refresh_scene(Canvas& c, const document::Document& doc, const session::Results* results, const CanvasSettings& s) {
  const bool picture_changed = refresh_picture(c, doc);
  Canvas::ResultsKey shown;
  if (results) {
    shown = {results->analysis.get(), results->formation.get(), results->team.get(),
             s.layers.has(scene::LayerId::title) ? results->montecarlo.get() : nullptr, results->revision};
  }
  // Line of sight: the one selected landmark's region, the sight tool's point.
  scene::Sight sight;
  if (doc.selection.kind == document::Selection::Kind::landmark &&
      doc.selection.index < static_cast<int>(doc.project().landmarks.size()))
    sight.landmark = doc.selection.index;
  if (c.tool == Tool::sight) sight.point = c.sight_point;
  if (results && results->analysis && !results->analysis->trajectories.empty())
    sight.occluders = results->analysis->trajectories.front().lin.occluders;
  if (!picture_changed && scene_view_is_current(c) && c.scene_revision == doc.revision() && c.scene_results == shown &&
      c.scene_layers == s.layers && c.scene_every == s.ellipse_every && c.scene_alpha == s.stale_alpha &&
      c.scene_sight == sight && c.scene_before == c.robot_before.has_value())
    return;
  scene::BuildOptions bo;
  bo.ellipse_every = s.ellipse_every;
  bo.px = s.ui_scale;
  bo.grid_everywhere = true;
  bo.reserved = readout_corner(c.view, s.ui_scale);
  c.scene = build_canvas_scene(doc.project(), doc.revision(), results, c.view, s.layers, bo, c.picture, sight,
                               c.robot_before);
  c.scene_before = c.robot_before.has_value();
  c.scene_view = c.view;
  c.scene_sight = sight;
  c.scene_revision = doc.revision();
  c.scene_results = shown;
  c.scene_layers = s.layers;
  c.scene_every = s.ellipse_every;
  c.scene_alpha = s.stale_alpha;
  c.scene_built_at = std::chrono::steady_clock::now();
  ++c.scene_serial;
}

// The scale bar's box on the canvas (px from its top-left), from the scene's own layer.
std::optional<Eigen::Vector4f> scale_bar_box(const scene::Scene& sc) {
  std::optional<Eigen::Vector4f> box;
  for (const auto& layer : sc.layers) {
    if (layer.id != scene::LayerId::scale_bar) continue;
    for (const auto& it : layer.items)
      if (const auto* g = std::get_if<scene::Polygon>(&it))
        for (const auto& q : g->points) {
          const Eigen::Vector4f p(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.x()),
                                  static_cast<float>(q.y()));
          box = box ? Eigen::Vector4f(std::min((*box)[0], p[0]), std::min((*box)[1], p[1]), std::max((*box)[2], p[2]),
                                      std::max((*box)[3], p[3]))
                    : p;
        }
  }
  return box;
}

// After an edit (a marker dragged, say) the new revision's results are a worker's pass away: rebuilding
// the scene without them first (their dimmed predecessors) costs a whole redraw on a site of 1,700
// markers and delays the picture that matters. The last picture stays, with the overlay over it showing
// the edit, until they come or this much time passes.
constexpr double hold_after_edit = 0.25;  // s

bool holds_last_picture(const Canvas& c, const document::Document& doc, const session::Results* results,
                        const CanvasSettings& s, ImVec2 origin, ImVec2 sz) {
  if (c.scene_revision == doc.revision() || (results && results->revision == doc.revision())) return false;
  if (!scene_view_is_current(c) || c.scene_layers != s.layers || !c.cache->holds(c.scene_serial, origin, sz))
    return false;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - c.scene_built_at).count() < hold_after_edit;
}

// The scene's layers, the older revision's results dimmed between the areas and the paths.
void draw_layers(const Canvas& c, ImDrawList* dl, ImVec2 origin, const CanvasSettings& s) {
  render::DrawOptions o;
  o.origin = origin;
  o.background = false;
  o.textures = c.textures.get();
  bool stale_drawn = false;
  auto stale = [&] {
    render::DrawOptions dim = o;
    dim.alpha = s.stale_alpha;
    for (const auto& sl : c.scene.stale.layers) render::draw_layer(dl, sl, c.view, dim);
    stale_drawn = true;
  };
  for (const auto& layer : c.scene.current.layers) {
    if (!stale_drawn && c.scene.has_stale && layer.id >= scene::LayerId::trajectories) stale();
    render::draw_layer(dl, layer, c.view, o);
  }
  if (!stale_drawn && c.scene.has_stale) stale();
}

// A window manager may resize the window after the first frames: a view nobody moved yet follows it.
void follow_size(Canvas& c, const document::Document& doc, const ImVec2& sz, const CanvasSettings& s) {
  if (c.fitted && (c.view.width != static_cast<int>(sz.x) || c.view.height != static_cast<int>(sz.y)))
    c.fit_pending = true;
  c.view.width = static_cast<int>(sz.x);
  c.view.height = static_cast<int>(sz.y);
  if (!c.fit_pending) return;
  const auto rect = scene::content_bounds(canvas_input(doc.project(), nullptr, false));
  c.view = scene::View::fit(rect, c.view.width, c.view.height, 40.0 * s.ui_scale);
  c.fit_pending = false;
  c.fitted = true;
}

// Pan: middle or right drag, or space + left drag; zoom: the wheel, about the cursor. Returns whether it zoomed.
bool pan_and_zoom(Canvas& c, bool hovered, const V2& mouse_px) {
  ImGuiIO& io = ImGui::GetIO();
  const bool space = ImGui::IsKeyDown(GLFW_KEY_SPACE) && !io.WantTextInput;
  if (hovered && (ImGui::IsMouseClicked(ImGuiMouseButton_Middle) || ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
                  (space && ImGui::IsMouseClicked(ImGuiMouseButton_Left))))
    c.panning = true;
  if (c.panning) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Middle) || ImGui::IsMouseDown(ImGuiMouseButton_Right) ||
        ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      c.view.centre += V2(-io.MouseDelta.x, io.MouseDelta.y) / c.view.px_per_m;
      if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) c.fitted = false;
    } else {
      c.panning = false;
    }
  }
  const bool zooming = hovered && io.MouseWheel != 0.0f;
  if (zooming) {
    zoom_at(c.view, mouse_px, std::pow(1.2, static_cast<double>(io.MouseWheel)));
    c.fitted = false;
  }
  return zooming;
}

// The tools: press, drag (Escape puts back what the drag moved), release, a polygon's double click, the keys.
void use_tools(Canvas& c, document::Document& doc, const V2& world, bool hovered, const CanvasSettings& s) {
  const double tol = 8.0 * s.ui_scale / c.view.px_per_m;
  if (!c.panning && hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) press(c, doc, world, tol, s);
  if ((c.dragging || c.drag_start) && ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) {
    if (c.dragging && c.drag_moved) doc.undo();
    c.dragging = c.drag_moved = false;
    c.drag_start.reset();
    c.drag_now.reset();
    doc.end_merge();
  }
  if (!c.panning && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    if (c.dragging && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 1.0f)) continue_drag(c, doc, world, s);
    if (c.drag_start) {
      c.drag_now = s.snap ? document::snap(world, s.grid_step) : world;
      if (c.tool == Tool::measure) c.measure_b = c.drag_now;
    }
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && (c.dragging || c.drag_start)) release(c, doc, s);
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && c.polygon.size() >= 4) {
    c.polygon.pop_back();  // the second click of the double click added a corner already
    finish_polygon(c, doc, s);
  }
  if (ImGui::IsWindowFocused() || hovered) keys(c, doc, s);
}

// The scene from the cache (redrawn only when it changed). While the view moves, the last picture moves with it
// and the redraw waits until the view settles.
void draw_scene(Canvas& c, const document::Document& doc, const session::Results* results, const CanvasSettings& s,
                ImDrawList* dl, const ImVec2& origin, const ImVec2& sz, bool moving) {
  const bool same_size = c.scene_view.width == c.view.width && c.scene_view.height == c.view.height;
  if (moving && same_size && c.cache->holds(c.scene_serial, origin, sz)) {
    const V2 p0 = c.view.to_pixel(c.scene_view.to_world(V2(0, 0)));
    const V2 p1 = c.view.to_pixel(c.scene_view.to_world(V2(sz.x, sz.y)));
    c.cache->show_moved(dl, ImVec2(origin.x + static_cast<float>(p0.x()), origin.y + static_cast<float>(p0.y())),
                        ImVec2(origin.x + static_cast<float>(p1.x()), origin.y + static_cast<float>(p1.y())));
  } else if (holds_last_picture(c, doc, results, s, origin, sz)) {
    c.cache->show(dl);
  } else {
    refresh_scene(c, doc, results, s);
    const auto bg = c.scene.current.background;
    if (!c.cache->holds(c.scene_serial, origin, sz))
      draw_layers(c, c.cache->begin(c.scene_serial, origin, sz, IM_COL32(bg.r, bg.g, bg.b, 255)), origin, s);
    c.cache->show(dl);
  }
}

// The drag's readout beside the cursor, kept on the canvas; then the readouts that stack up from the bottom
// right. On a canvas too narrow for them beside the scale bar (bottom left) they go above it (issue 33 point 7).
void draw_readouts(const Canvas& c, ImDrawList* dl, const ImVec2& origin, const ImVec2& sz, const CanvasSettings& s) {
  if (!c.drag_readout.empty() && c.cursor) {
    const V2 q = c.view.to_pixel(*c.cursor);
    const ImVec2 ts = ImGui::CalcTextSize(c.drag_readout.c_str());
    ImVec2 at(origin.x + static_cast<float>(q.x()) + 16 * s.ui_scale, origin.y + static_cast<float>(q.y()) + 12 * s.ui_scale);
    at.x = std::min(at.x, origin.x + sz.x - ts.x - 6 * s.ui_scale);
    at.y = std::min(at.y, origin.y + sz.y - ts.y - 6 * s.ui_scale);
    dl->AddRectFilled(ImVec2(at.x - 3, at.y - 2), ImVec2(at.x + ts.x + 3, at.y + ts.y + 2), IM_COL32(255, 255, 255, 230),
                      3.0f);
    dl->AddText(at, IM_COL32(20, 20, 20, 255), c.drag_readout.c_str());
  }
  const auto bar = scale_bar_box(c.scene.current);
  float bottom = origin.y + sz.y - 6 * s.ui_scale;
  auto readout = [&](const std::string& text, ImU32 colour) {
    const ImVec2 ts = ImGui::CalcTextSize(text.c_str());
    ImVec2 at(origin.x + sz.x - ts.x - 10 * s.ui_scale, bottom - ts.y);
    if (bar && at.x - 4 < origin.x + (*bar)[2] && at.y + ts.y + 2 > origin.y + (*bar)[1])
      at.y = origin.y + static_cast<float>((*bar)[1]) - ts.y - 6 * s.ui_scale;
    dl->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + ts.x + 4, at.y + ts.y + 2),
                      IM_COL32(255, 255, 255, 210));
    dl->AddText(at, colour, text.c_str());
    bottom = at.y - 6 * s.ui_scale;
  };
  if (c.cursor) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "x %.3f m  y %.3f m", c.cursor->x(), c.cursor->y());
    readout(buf, IM_COL32(30, 30, 30, 255));
  }
  // What the label placer left out, so that a missing label is not mistaken for a missing thing.
  if (const int n = c.scene.current.labels_left_out; n > 0)
    readout(std::to_string(n) + (n == 1 ? " label" : " labels") + " left out where they would overlap: zoom in",
            IM_COL32(90, 90, 90, 255));
}

}  // namespace

void draw_canvas(Canvas& c, document::Document& doc, const session::Results* results, const CanvasSettings& s,
                 Eigen::Vector2f size) {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 sz(std::max(size.x(), 16.0f), std::max(size.y(), 16.0f));
  ImGui::InvisibleButton(
      "##canvas", sz,
      ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  follow_size(c, doc, sz, s);
  const V2 mouse_px(io.MousePos.x - origin.x, io.MousePos.y - origin.y);
  const V2 world = c.view.to_world(mouse_px);
  c.cursor = hovered ? std::optional<V2>(world) : std::nullopt;
  const bool zooming = pan_and_zoom(c, hovered, mouse_px);
  use_tools(c, doc, world, hovered, s);
  follow_robot_drag(c, results, doc.project().p_min);
  // Draw: the scene, then the live overlay on top.
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin, ImVec2(origin.x + sz.x, origin.y + sz.y), true);
  draw_scene(c, doc, results, s, dl, origin, sz, c.panning || zooming);
  draw_overlay(c, doc, dl, origin, s.ui_scale);
  draw_readouts(c, dl, origin, sz, s);
  dl->PopClipRect();
}

}  // namespace waymark::canvas
