#pragma once
// The installation list the installers carry up the ladder: one row per marker with its code, position,
// mounting height, zone and the distances to two reference points they can measure from.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/installation/marker_codes.hpp"
#include "core/project/project.hpp"

namespace waymark::installation {

struct ReferencePoint {
  std::string name;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
};

struct InstallationOptions {
  // none: the plan's one family (default_marker_family); empty: no codes (formats that carry none, NAV350)
  std::optional<std::string> family;
  // Default: the hall's lower-left (A) and lower-right (B) corners, which a tape reaches from a wall.
  std::optional<ReferencePoint> ref_a, ref_b;
  std::optional<double> marker_size;  // m, a marker's side; default the profile's marker_size
};

// How a marker's printed face is mounted (docs/model.md, Marker pose): a camera's fiducials face it (down from a
// ceiling above it, up from a floor below it); every other sensor's landmarks (reflectors, beacons) hang
// vertically on a wall, a column or a post, their face toward the nearest route or area.
enum class Facing { down, up, vertical };
const char* to_string(Facing f);  // "down", "up", "vertical"

struct InstallationRow {
  int number = 0;  // 1.., the number printed beside the marker on the plan
  std::string id;
  int code = -1;  // -1: no code (no family asked)
  double x = 0.0, y = 0.0;
  std::optional<double> height;  // the landmark's own, else mounting_height(); none: the plan states none
  // The marker's pose, the one every document writes: its reference point is the centre of the printed face,
  // at (x, y, z); z is the height, or the sensor's plane where the plan states none. The marker frame: x to
  // the right of the printed image, y to its top edge, z out of its face. yaw: the turn of x about the
  // vertical from the plan's +x, counter-clockwise seen from above, rad in (-pi, pi]. R = Rz(yaw) Rx(pi)
  // face down, Rz(yaw) face up, Rz(yaw) Rx(pi/2) vertical (its face toward yaw - 90 deg). The landmark's own
  // yaw where it has one; else 0 for a camera's fiducials (the localizer maps then assume it) and, for a
  // vertical plate, the turn that faces the nearest route or area.
  double z = 0.0;
  double yaw = 0.0;
  Facing facing = Facing::up;
  std::string label, zone;
  double dist_a = 0.0, dist_b = 0.0;
};

// The marker frame's axes in the plan's frame (columns x, y, z of R).
Eigen::Matrix3d marker_rotation(const InstallationRow& r);
// Where the printed image's top edge faces on the plan, rad counter-clockwise from +x in (-pi, pi]; for a
// vertical plate (whose top edge points up), where its face looks.
double top_edge(const InstallationRow& r);
// Degrees in (-180, 180], as every document prints them (0.1 deg).
double degrees(double rad);

struct InstallationList {
  std::string family;
  ReferencePoint ref_a, ref_b;
  std::optional<double> marker_size;  // m; none when neither the options nor the profile say
  std::vector<InstallationRow> rows;  // by number
  CodeTable codes;
};

InstallationList installation_list(const project::Project& p, const InstallationOptions& o = {});

// The ceiling height: the project's setting, else the imported floor plan's; none when neither says.
std::optional<double> ceiling_of(const project::Project& p);
// The height of a landmark without its own: the profile's landmark_height, else the ceiling, else the
// sensor's height (the model then measures in the sensor's plane); none for a planar model on the floor.
std::optional<double> mounting_height(const project::Project& p);

struct CsvOptions {
  bool excel = false;          // a UTF-8 byte order mark and CRLF, so Excel reads umlauts and line ends
  bool decimal_comma = false;  // ';' between fields and ',' in numbers, as a German or French Excel expects
  bool notes_beside = true;    // the notes in STEM_notes.txt beside the list; false (stdout): in the export's notes
};
// CSV: the header, then one row per marker by number; metres with millimetre precision; RFC 4180 quoting.
// Nothing precedes the header (readers take the first line as it): the notes go beside it.
std::string installation_csv(const InstallationList& list, const CsvOptions& o = {});
// What the columns mean, a line each (units and frame, the reference points, the yaw, the code rule): the
// CSV's companion STEM_notes.txt, or the export's notes when the list goes to stdout.
std::vector<std::string> installation_csv_notes(const InstallationList& list);
nlohmann::json installation_json(const project::Project& p, const InstallationList& list);

// Splits CSV text into rows of fields (RFC 4180: quotes, doubled quotes, CRLF); shared with the as-built reader.
std::vector<std::vector<std::string>> parse_csv(const std::string& text, char delimiter = ',');

}  // namespace waymark::installation
