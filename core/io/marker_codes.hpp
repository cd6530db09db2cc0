#pragma once
// Marker codes: each landmark gets a unique id from a fiducial family (ArUco, AprilTag) that the installer
// prints. A code follows from the landmark's id deterministically (a hash, then the next free code), and the
// table is kept in the project ("floorplan"/"installation"), so markers that stay keep their code when the
// plan changes around them.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/project/project.hpp"

namespace waymark::io {

struct MarkerFamily {
  std::string name;  // "aruco_4x4_50", "apriltag_36h11", ...
  int size = 0;      // number of codes
};

// Known families (OpenCV's ArUco dictionaries and the AprilTag families); names case-insensitive,
// "DICT_4X4_50" and "tag36h11" accepted too. Throws waymark::Error listing the known names.
MarkerFamily marker_family(const std::string& name);
std::vector<std::string> marker_family_names();

struct CodeTable {
  std::string family;
  std::map<std::string, int> codes;  // landmark id -> code
  bool changed = false;              // differs from what the project held
};

// Keeps the project's codes for landmarks that stay (same family), drops those of removed landmarks and
// gives new landmarks hash(id) mod size, probing to the next free code. Throws when the family is too small.
CodeTable assign_marker_codes(const project::Project& p, const std::string& family);

// The table as the project stores it, and back into the project (the rest of the section untouched).
nlohmann::json code_table_json(const CodeTable& t);
void store_code_table(project::Project& p, const CodeTable& t);

}  // namespace waymark::io
