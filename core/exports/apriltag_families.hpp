#pragma once
// The AprilTag families as libapriltag owns them (Debian's libapriltag-dev): the printed tags are drawn
// from its code tables and the tests detect them with its detector.
#include <apriltag/apriltag.h>

#include <memory>
#include <optional>
#include <string>

#include "core/exports/tag_families.hpp"

namespace waymark::exports {

using AprilTagFamily = std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)>;

// libapriltag's family for one of Waymark's names ("apriltag_36h11", "apriltag_standard41h12", ...); empty
// (null) for a family libapriltag does not have (ArUco).
AprilTagFamily apriltag_family(const std::string& family);

// The same family as a printable one; nullopt where libapriltag does not have it.
std::optional<TagFamily> apriltag_tag_family(const std::string& family);

}  // namespace waymark::exports
