#pragma once
// The AprilTag families as libapriltag owns them (Debian's libapriltag-dev): the printed tags are drawn
// from its code tables and the tests detect them with its detector, so no table is copied here.
#include <apriltag/apriltag.h>

#include <memory>
#include <string>

namespace waymark::exports {

using AprilTagFamily = std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)>;

// The family for one of Waymark's names ("apriltag_36h11", "apriltag_standard41h12", ...); empty (null)
// for a family libapriltag does not have (ArUco).
AprilTagFamily apriltag_family(const std::string& family);

}  // namespace waymark::exports
