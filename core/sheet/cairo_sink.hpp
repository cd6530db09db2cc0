#pragma once
// The cairo sink: draws scene primitives, nothing else. World items go through the view (world metres ->
// the context's user units, pt on an SVG or PDF page); screen items are already in those units.
#include <cairo.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/scene/scene.hpp"
#include "core/scene/view.hpp"

namespace waymark::sheet {

void draw_items(cairo_t* cr, const std::vector<scene::Item>& items, const scene::View& view);
void draw_scene(cairo_t* cr, const scene::Scene& s, const scene::View& view);

// Text as the sink sets it (its font and metrics), for wrapping, fitting and checking what a sheet prints.
class TextMeasure {
 public:
  TextMeasure();
  ~TextMeasure();
  TextMeasure(const TextMeasure&) = delete;
  TextMeasure& operator=(const TextMeasure&) = delete;
  double width(const std::string& s, float size) const;
  // x0, y0, x1, y1 in the view's units (pt on a sheet), as drawn.
  Eigen::Vector4d box(const scene::Text& t, const scene::View& v) const;

 private:
  const Eigen::Vector3d& metrics_of(const std::string& s, float size) const;  // advance, height, ascent
  cairo_surface_t* surface_;
  cairo_t* cr_;
  mutable std::map<std::pair<std::string, float>, Eigen::Vector3d> cache_;
};

}  // namespace waymark::sheet
