#pragma once
// Labels that never overlap (issue 33 point 7): one pass over the scene's world-space texts, most
// important first (failures, then routes and dwells, regions, the formation, markers), each put where it
// covers no label placed before it: at its own spot, else mirrored to the other side of its point (left,
// right, above, below), else left out. Screen-space text (legend, title, scale bar) keeps its place and is
// avoided. Every sink draws the same scene, so the canvas, the PNG, the SVG and the PDF agree.
#include <vector>

#include "core/scene/input.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/view.hpp"

namespace waymark::scene {

// Returns how many labels were left out. `o.reserved`: boxes (view px) kept clear as well; `o.text_box`:
// how a text is measured.
int place_labels(Scene& s, const View& v, const BuildOptions& o = {});

}  // namespace waymark::scene
