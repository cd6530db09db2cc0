#pragma once
// A printable marker family: each code's image as cells, drawn by the library that owns the codes
// (libapriltag for the AprilTag families, OpenCV's ArUco module for the ArUco dictionaries), so that no
// code table is copied here. The printed tags and the simulation world's textures both draw from it.
#include <cairo.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace waymark::exports {

struct TagFamily {
  std::string name;   // Waymark's name: "apriltag_36h11", "aruco_4x4_50", ...
  std::string owner;  // the library the images come from, for messages
  int codes = 0;
  int total_width = 0;      // cells across the whole image, its white border included
  int width_at_border = 0;  // cells across the black border's outer edge: the marker's size
  // The image of `code` (0 <= code < codes): total_width x total_width cells, row by row from the top
  // edge, true where black.
  std::function<std::vector<bool>(int code)> image;
};

// The family for one of Waymark's names; nullopt for a name neither library has.
std::optional<TagFamily> tag_family(const std::string& family);

// The tag `code` of `fam` as cairo paths filled black at (x, y), `cell` units a cell: its whole image
// (white border, black border, data), the white left unpainted.
void draw_tag(cairo_t* cr, const TagFamily& fam, int code, double x, double y, double cell);

}  // namespace waymark::exports
