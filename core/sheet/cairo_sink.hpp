#pragma once
// The cairo sink: draws scene primitives, nothing else. World items go through the view (world metres ->
// the context's user units, pt on an SVG or PDF page); screen items are already in those units.
#include <cairo.h>

#include <vector>

#include "core/scene/scene.hpp"
#include "core/scene/view.hpp"

namespace waymark::sheet {

void draw_items(cairo_t* cr, const std::vector<scene::Item>& items, const scene::View& view);
void draw_scene(cairo_t* cr, const scene::Scene& s, const scene::View& view);

}  // namespace waymark::sheet
