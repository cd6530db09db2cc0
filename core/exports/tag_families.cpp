#include "core/exports/tag_families.hpp"

#include "core/exports/apriltag_families.hpp"
#include "core/exports/aruco_dictionaries.hpp"

namespace waymark::exports {

std::optional<TagFamily> tag_family(const std::string& family) {
  if (auto f = apriltag_tag_family(family)) return f;
  return aruco_tag_family(family);
}

// The black runs of a row as one rectangle each, all in one path, so that neighbouring cells leave no
// seam when a printer rasterises them.
void draw_tag(cairo_t* cr, const TagFamily& fam, int code, double x, double y, double cell) {
  const std::vector<bool> im = fam.image(code);
  const int w = fam.total_width;
  cairo_new_path(cr);
  for (int r = 0; r < w; ++r)
    for (int c = 0; c < w;) {
      if (!im[static_cast<size_t>(r * w + c)]) {
        ++c;
        continue;
      }
      int e = c;
      while (e < w && im[static_cast<size_t>(r * w + e)]) ++e;
      cairo_rectangle(cr, x + c * cell, y + r * cell, (e - c) * cell, cell);
      c = e;
    }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_fill(cr);
}

}  // namespace waymark::exports
