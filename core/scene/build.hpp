#pragma once
// Builds the scene: (project, results, view, layer choice) -> primitives. No drawing API here.
#include "core/scene/input.hpp"
#include "core/scene/layers.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/view.hpp"

namespace waymark::scene {

// The world rectangle of what the scene shows: the hall, paths, landmarks, regions, floor plan and
// formation robots (not the ellipses, which grow without bound where the guarantee fails).
Eigen::Vector4d content_bounds(const SceneInput& in);

// That content as points and lines, gathered once to ask of many rectangles (a sheet's tiles) whether
// anything lies in them: a landmark, a line of a path, region or floor plan through it, a region around it,
// a formation robot, or a raster plan under it. A rectangle with none of these holds at most empty floor.
class ContentIndex {
 public:
  explicit ContentIndex(const SceneInput& in);
  bool meets(const Eigen::Vector4d& rect) const;  // world x0, y0, x1, y1

 private:
  std::vector<Point> points_;
  std::vector<std::vector<Point>> lines_, rings_;  // open lines; closed outlines, also met from inside
};

// The width in px of the legend and title panel (0 when neither layer is on).
double panel_width(const SceneInput& in, const LayerSet& layers, const BuildOptions& o);

// The view that fits the content into width x height, keeping a strip at the right for the panel
// when that costs the drawing less than a fifth of its scale (otherwise the panel overlays a corner).
View default_view(const SceneInput& in, const LayerSet& layers, const BuildOptions& o, int width, int height);

// The scene for this view: grid, scale bar and panel depend on it; everything else is world geometry.
Scene build_scene(const SceneInput& in, const View& view, const LayerSet& layers, const BuildOptions& o = {});

}  // namespace waymark::scene
