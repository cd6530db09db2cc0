#pragma once
// The ArUco dictionaries as OpenCV's ArUco module owns them (Debian's libopencv-contrib-dev, the module
// aruco_detect reads them with). OpenCV's headers stay inside the .cpp.
#include <optional>
#include <string>

#include "core/exports/tag_families.hpp"

namespace waymark::exports {

// The dictionary for one of Waymark's ArUco names ("aruco_4x4_50", ..., "aruco_original") as a printable
// family: OpenCV's marker image (its black border one cell wide) inside a white border one cell wide;
// nullopt for a name that is not an ArUco dictionary.
std::optional<TagFamily> aruco_tag_family(const std::string& family);

}  // namespace waymark::exports
