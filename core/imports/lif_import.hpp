#pragma once
// Routes from a VDMA Layout Interchange Format (LIF) file, the layout an AGV fleet runs on. Read: LIF
// 1.0.0 (layouts[], nodes[] with nodePosition, edges[] with vehicleTypeEdgeProperties[] and their NURBS
// trajectory, stations[]) and the 2.0 draft's names (origins[].layouts, mobileRobotType...Properties,
// maximumSpeed, corridor, ...Description or ...Descriptor). Edges become routes: NURBS trajectories
// evaluated exactly (sampled so the polyline stays within a millimetre), straight edges where there is
// none; chains of edges become one trajectory, a loop a closed one, maxSpeed the cruise speed, stations
// pick-and-place zones. LIF carries no localization data, so nothing is written back into it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/model/region.hpp"
#include "core/model/trajectory.hpp"
#include "core/project/project.hpp"

namespace waymark::imports {

struct LayoutImportOptions {
  std::optional<std::string> layout_id;     // which layout; needed when the file has several
  std::optional<std::string> vehicle_type;  // whose edge properties; needed when edges name several
  double zone_d_max = 0.2;                  // m, the d_max of a station's zone
  double zone_size = 1.0;                   // m, the side of the square zone around a station
  double chord_tolerance = 0.001;           // m, NURBS polyline to curve
};

struct ImportedLayout {
  std::string layout_id, vehicle_type;
  std::string where;  // "<source>: <JSON pointer>" of the layout, for messages
  std::vector<model::TrajectorySpec> trajectories;
  std::vector<model::Region> zones;
  std::vector<std::string> notes;
};

// Throws waymark::Error "<source>: <JSON pointer>: ..." for a missing node, a dangling edge, a bad NURBS.
ImportedLayout read_lif(const nlohmann::json& j, const std::string& source, const LayoutImportOptions& o = {});
ImportedLayout import_lif(const std::filesystem::path& file, const LayoutImportOptions& o = {});

// A NURBS curve point: degree p, knots (size = points + p + 1), control points with weights.
Eigen::Vector2d nurbs_point(int degree, const std::vector<double>& knots, const std::vector<Eigen::Vector2d>& points,
                            const std::vector<double>& weights, double u);

// The layout's routes replace the project's trajectories; its zones replace regions of the same name and
// are added otherwise; the bounds grow to hold everything. A route of a single point is left out, with
// a note.
void apply_layout(project::Project& p, ImportedLayout& layout);

}  // namespace waymark::imports
