#pragma once
// The AprilTag families as libapriltag owns them (Debian's libapriltag-dev): the printed tags are drawn
// from its code tables and the tests detect them with its detector, so no table is copied here.
#include <apriltag/apriltag.h>
#include <cairo.h>

#include <memory>
#include <string>

namespace waymark::exports {

using AprilTagFamily = std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)>;

// The family for one of Waymark's names ("apriltag_36h11", "apriltag_standard41h12", ...); empty (null)
// for a family libapriltag does not have (ArUco).
AprilTagFamily apriltag_family(const std::string& family);

// The tag `code` of `fam` as cairo paths filled black at (x, y), `cell` units a cell: its whole image
// (white border, black border, data), the white left unpainted. Shared by the printed tags and the
// simulation world's textures.
void draw_tag(cairo_t* cr, apriltag_family_t* fam, int code, double x, double y, double cell);

}  // namespace waymark::exports
