#pragma once
// Routes from a VDMA Layout Interchange Format (LIF) file, the layout an AGV fleet runs on. Read: LIF
// 1.0.0 (layouts[], nodes[] with nodePosition, edges[] with vehicleTypeEdgeProperties[] and their NURBS
// trajectory, stations[]) and the LIF 2 draft (VDMA's dev/V2: origins[].layouts, layoutLevelId, properties
// for vehicleTypeIds[] or a vehicleTypeId, maxSpeed, corridor, allowedDeviationXY). The names earlier
// Waymark versions read and no LIF document uses (mobileRobotType..., maximumSpeed) are refused, naming
// the draft's.
//
// One level is imported as one site: every layout of that level (layoutLevelId, within one origin) with
// the edges between them joined. An edge to a node on another level is a transition (a lift, a ramp):
// left out, with a note. Edges become routes: NURBS trajectories evaluated exactly (sampled so the
// polyline stays within a millimetre), straight edges where there is none; chains of edges become one
// trajectory, a loop a closed one, maximumSpeed the cruise speed, stations pick-and-place zones, and
// corridors zones whose d_max is what the corridor leaves the robot on its narrower side, or (asked for)
// free-navigation areas: the band the corridor allows, driven freely. LIF carries
// no localization data, so nothing is written back into it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/imports/nurbs.hpp"
#include "core/model/area.hpp"
#include "core/model/region.hpp"
#include "core/model/trajectory.hpp"
#include "core/project/project.hpp"

namespace waymark::imports {

struct LayoutImportOptions {
  std::optional<std::string> layout_id = {};  // a layout: it and every other layout of its level
  std::optional<std::string> level = {};      // a layoutLevelId: every layout of that level
  // Whose edge properties: a vehicleTypeId (LIF 1.0), or "manufacturer/seriesName", or a seriesName or
  // manufacturer that names one type alone (LIF 2.0). Needed when the edges name several.
  std::optional<std::string> vehicle_type = {};
  std::optional<double> vehicle_width = {};  // m; a corridor given for the robot's contour needs it
  double zone_d_max = 0.2;                   // m, the d_max of a station's zone
  double zone_size = 1.0;                    // m, the side of the square zone around a station
  double chord_tolerance = 0.001;            // m, NURBS polyline to curve
  // --corridors area: a corridor becomes a free-navigation area (its band, driven freely) instead of a zone.
  bool corridors_as_areas = false;
  // m, the project's robot.radius: an area's drivable part keeps that far from its outline, so the band of a
  // corridor for the kinematic centre is widened by it (one for the contour is the outline as it stands).
  double robot_radius = 0.3;
  // --ignore-allowed-deviation: a node's or edge's allowedDeviationXY sets no d_max zone.
  bool ignore_allowed_deviation = false;
};

// What a layout import reads at most: larger files are refused before the work they would cause.
inline constexpr size_t lif_max_edges = 100'000;
inline constexpr size_t lif_max_control_points = 10'000;           // of one trajectory
inline constexpr size_t lif_max_total_control_points = 1'000'000;  // of all
inline constexpr size_t lif_max_path_points = 2'000'000;           // sampled, of all edges

struct ImportedLayout {
  std::string layout_id;  // the layouts imported, "A + B" when a level has several
  std::string level;      // their layoutLevelId, "" when none
  std::string vehicle_type;
  std::string where;  // "<source>: <JSON pointer>" of the (first) layout, for messages
  std::vector<model::TrajectorySpec> trajectories;
  std::vector<model::Region> zones;      // around the stations
  std::vector<model::Region> corridors;  // along the edges that have one, with the d_max it leaves
  std::vector<model::Area> areas;        // with corridors_as_areas: the corridors' bands instead
  // allowedDeviationXY: an ellipse around each node that has one, a band along each edge, d_max its
  // semi-minor axis (the deviation allowed in every direction)
  std::vector<model::Region> deviations;
  std::vector<std::string> notes;
};

// Throws waymark::Error "<source>: <JSON pointer>: ..." for a missing node, a dangling edge, a bad NURBS,
// an ambiguous choice of level or vehicle type, or more than the limits above.
ImportedLayout read_lif(const nlohmann::json& j, const std::string& source, const LayoutImportOptions& o = {});
ImportedLayout import_lif(const std::filesystem::path& file, const LayoutImportOptions& o = {});

// The layout's routes replace the project's trajectories; its zones and corridors replace regions of
// the same name and are added otherwise, its areas likewise areas; the bounds grow to hold everything. A route of a single point
// is left out, with a note.
void apply_layout(project::Project& p, ImportedLayout& layout);

}  // namespace waymark::imports
