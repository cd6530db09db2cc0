#pragma once
// The canvas: pan/zoom view of the scene and the editing tools. Drawn inside the current ImGui window
// with an invisible button covering it, so ImGui's own hover and active logic decides who gets the mouse.
#include <Eigen/Core>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "core/session/picture_cache.hpp"
#include "core/session/worker.hpp"
#include "core/scene/layers.hpp"
#include "core/scene/view.hpp"
#include "ui/canvas/canvas_scene.hpp"
#include "ui/document/document.hpp"
#include "ui/render/canvas_cache.hpp"
#include "ui/render/texture_cache.hpp"

namespace waymark::canvas {

enum class Tool {
  select,
  trajectory,
  region_rect,
  region_polygon,
  landmark,
  allowed,
  forbidden,
  area,  // a free-navigation area's outline
  measure,
  robot,
  floorplan,
  sight
};
const char* tool_name(Tool t);

struct CanvasSettings {
  bool snap = false;
  bool snap_robots = false;   // a formation's robots snap only when asked: a grid left on for routes does not
  double grid_step = 0.5;     // m
  double region_d_max = 0.2;  // the region tool's d_max: the pick and place preset by default
  bool new_landmark_fixed = false;
  int ellipse_every = 10;
  scene::LayerSet layers = scene::LayerSet::defaults().set(scene::LayerId::title, false);
  float ui_scale = 1.0f;
  float stale_alpha = 0.35f;  // results of an older revision
};

struct Canvas {
  Tool tool = Tool::select;
  scene::View view;
  bool fit_pending = true;     // fit on the next frame (first frame, F, a newly opened file)
  bool fitted = false;         // the view is still the fit (no pan or zoom since): it refits when the canvas resizes
  int active_trajectory = -1;  // the path the trajectory tool extends
  std::vector<Eigen::Vector2d> polygon;                 // a polygon being drawn (region, mounting area, forbidden zone)
  std::optional<Eigen::Vector2d> drag_start, drag_now;  // rectangle and measuring tool
  std::optional<Eigen::Vector2d> measure_a, measure_b;
  std::optional<Eigen::Vector2d> sight_point;  // the sight tool's point: which landmarks it sees
  bool dragging = false;                       // moving a handle
  bool drag_moved = false;                     // the drag has changed the document (Escape then undoes it)
  document::Selection drag_target;
  Eigen::Vector2d drag_offset{0, 0};  // handle minus cursor at press
  Eigen::Vector2d drag_last{0, 0};    // last cursor (world), for moving whole polygons
  bool panning = false;
  int edge_from = -1;  // formation: the robot an edge starts at
  // A robot being dragged (issue 47 point 6): its ellipse and the team's trace(P_inf) when the drag began,
  // the outline drawn faint under the live ellipses, and the change as text beside the cursor.
  std::optional<scene::FormationInput::Before> robot_before;
  double trace_before = 0.0;
  std::string drag_readout;  // "trace(P_inf) 3.173e-03 -> 3.285e-03 m^2 (+3.53 %)"; empty: no robot dragged
  // The floor-plan tool's drag: the plan and its centre at the press, and where the press was.
  std::optional<project::Floorplan> plan_start;
  Eigen::Vector2d plan_pivot{0, 0}, plan_press{0, 0};
  std::optional<Eigen::Vector2d> cursor;     // world position under the mouse (for the status bar)
  std::optional<Eigen::Vector2d> locate;     // a point a plot asks to show (hover-to-locate)
  std::vector<Eigen::Vector2d> provisional;  // landmarks of an auto-place still running, as they are added

  // A raster floor plan's pixels, decoded in the background once per document revision that names them.
  std::optional<scene::Picture> picture;
  std::uint64_t picture_revision = ~0ull;
  bool picture_pending = false;
  session::PictureCache pictures;
  std::shared_ptr<render::TextureCache> textures = std::make_shared<render::TextureCache>();

  // Scene cache: rebuilt when the view, the document or the results change.
  CanvasScene scene;
  std::uint64_t scene_revision = 0;
  // What of the results the scene shows: a new Monte Carlo batch alone changes nothing on the canvas
  // unless the title block (which prints p_MC) is on.
  struct ResultsKey {
    const void* analysis = nullptr;
    const void* formation = nullptr;
    const void* team = nullptr;
    const void* montecarlo = nullptr;
    std::uint64_t revision = 0;
    friend bool operator==(const ResultsKey&, const ResultsKey&) = default;
  };
  ResultsKey scene_results;
  scene::View scene_view;
  scene::LayerSet scene_layers;
  int scene_every = 0;
  scene::Sight scene_sight;
  bool scene_before = false;  // the scene holds a dragged robot's old outline
  std::uint64_t scene_serial = 0;  // counts rebuilds: the key of the drawn picture
  // When the scene was last rebuilt: after an edit the last picture stays (the overlay shows the edited
  // item) until the new revision's results come, or hold_after_edit passes (issue 33 point 3).
  std::chrono::steady_clock::time_point scene_built_at{};
  float scene_alpha = -1.0f;  // the stale results' alpha it was drawn with
  std::shared_ptr<render::CanvasCache> cache = std::make_shared<render::CanvasCache>();

  void fit() { fit_pending = true; }
};

// Draws the canvas in a region of `size` at the cursor position of the current window and handles its
// input. `results`: the newest the worker published (may be older than the document).
// The canvas's bottom-right corner where its readouts go, in view px: labels keep clear of it.
std::vector<Eigen::Vector4d> readout_corner(const scene::View& v, float ui);

// The change a robot drag makes, beside the cursor: "trace(P_inf) 3.173e-03 -> 3.285e-03 m^2 (+3.53 %)".
std::string drag_readout(double trace_before, double trace_now);

void draw_canvas(Canvas& c, document::Document& doc, const session::Results* results, const CanvasSettings& s,
                 Eigen::Vector2f size);

// Zoom by `factor` keeping the world point under `pixel` fixed.
void zoom_at(scene::View& v, const Eigen::Vector2d& pixel, double factor);

}  // namespace waymark::canvas
