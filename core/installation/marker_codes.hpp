#pragma once
// Marker codes: each landmark gets a code from a fiducial family (ArUco, AprilTag) that the installer
// prints. Where the family has a code for every marker, codes are unique. On a site with more markers
// than codes, a code is reused, as installers do, but never by two markers that can be seen together
// from any point of any route (the field of view around every point of the p_min ellipse): code plus
// map identify a marker. Codes follow from the landmark's id deterministically (a hash, then the next
// code allowed), and the table is kept in the project ("installation"), so markers that stay
// keep their code when the plan changes around them.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/project/project.hpp"

namespace waymark::installation {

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
  bool reused = false;               // some codes serve several markers (never seen together)
};

// The rule the codes follow, in one sentence for the installation list and the plan.
std::string code_rule(const CodeTable& t);

// For every landmark (by index), the landmarks that can be seen together with it: both within the
// field of view of some point of the p_min ellipse around the same desired state x*_t of a route.
// With `fam`, throws waymark::Error where more markers are seen at once than it has codes (no sharing
// can tell them apart), before the pairs are counted.
std::vector<std::vector<int>> seen_together(const project::Project& p, const MarkerFamily* fam = nullptr);

// Keeps the project's codes for landmarks that stay (same family, still allowed), drops those of removed
// landmarks and gives new landmarks hash(id) mod size, probing to the next code allowed: unused while the
// family has a code for every marker, else not used by any marker seen together with it. Throws, naming
// the codes the plan needs and the families that fit, when even reuse cannot code the plan.
CodeTable assign_marker_codes(const project::Project& p, const std::string& family);

// The documents' readers that detect only some families. The printed tags, the lists, the plans and the
// worlds carry any family; the localizers' maps are read by these.
enum class MarkerReader { apriltag_ros, aruco_detect };
inline constexpr MarkerReader marker_readers[] = {MarkerReader::apriltag_ros, MarkerReader::aruco_detect};
const char* reader_name(MarkerReader r);  // "apriltag_ros", "fiducial_slam (aruco_detect)"
// apriltag_ros links libapriltag's eight families; aruco_detect takes OpenCV 4.6's predefined dictionaries
// (ArUco and the four AprilTag 2 families).
bool reads(MarkerReader r, const std::string& family);

// The families with a code for each of `markers` markers that `reader` detects (null: every reader),
// preferred first: AprilTag 36h11 (the one family both read), the larger AprilTag 3 families, then
// OpenCV's 4x4 ArUco grids and AprilTag 36h10.
std::vector<std::string> families_with_unique_codes(int markers, const MarkerReader* reader = nullptr);

// The family every document of a plan uses when none is asked for, decided once: the one its stored code
// table has, else the first family every reader detects with a code for each marker, else (more markers
// than any such family has codes) the first that apriltag_ros detects. Codes are reused only when asked for
// (--family) or stored.
std::string default_marker_family(const project::Project& p);

// The name libapriltag and apriltag_ros give an AprilTag family: "tag36h11", "tagStandard41h12"; empty
// for a family that is not AprilTag.
std::string apriltag_library_name(const std::string& family);

// OpenCV's cv::aruco::PREDEFINED_DICTIONARY_NAME for a family (DICT_4X4_50 = 0 ... DICT_APRILTAG_36h11 = 20),
// the number aruco_detect takes; -1 for a family OpenCV 4.6 does not have.
int opencv_dictionary(const std::string& family);

// The landmarks whose code another landmark uses too, by id.
std::vector<std::string> markers_sharing_codes(const CodeTable& t);

// The table into the project (project::MarkerCodes, "installation").
void store_code_table(project::Project& p, const CodeTable& t);

}  // namespace waymark::installation
