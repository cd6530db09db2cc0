#pragma once
// The plan's first sheet as SVG, written by hand rather than by cairo (whose SVG turns text into glyph
// outlines): text stays text a reader can search and edit, each scene layer is a <g> named after it, and
// each marker is a <g id="marker-N"> with its symbol and label.
#include <string>

#include "core/sheet/plan_sheet.hpp"

namespace waymark::sheet {

std::string sheet_svg(const Sheet& sheet, size_t page = 0);

}  // namespace waymark::sheet
