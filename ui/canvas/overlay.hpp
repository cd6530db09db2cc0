#pragma once
// What the canvas draws over the scene: the selection's handles, the shape a tool is drawing, the
// measuring tape, auto-place's landmarks so far, and the hover-to-locate mark.
#include <imgui.h>

#include "ui/canvas/canvas.hpp"
#include "ui/document/document.hpp"

namespace waymark::canvas {

void draw_overlay(const Canvas& c, const document::Document& doc, ImDrawList* dl, const ImVec2& origin, float ui);

}  // namespace waymark::canvas
