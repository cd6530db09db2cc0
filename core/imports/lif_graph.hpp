#pragma once
// What the LIF reader (lif_import.cpp) hands to the route builder (lif_routes.cpp): the edges of the
// imported level that the chosen vehicle drives, with their paths in metres.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/imports/lif_import.hpp"

namespace waymark::imports::detail {

struct LifCorridor {
  double left = 0.0, right = 0.0;  // m, LIF maximumLeftWidth / maximumRightWidth
  bool contour = false;            // the widths bound the robot's contour, not its kinematic centre
};

struct LifDeviation {
  double a = 0.0, b = 0.0, theta = 0.0;  // m, m, rad: LIF allowedDeviationXY's ellipse
};

struct LifEdge {
  std::string id, from, to, layout;
  std::vector<Eigen::Vector2d> path;  // from the start node to the end node
  std::optional<double> max_speed;    // m/s
  std::optional<LifCorridor> corridor;
  std::optional<LifDeviation> deviation;  // the property's allowedDeviationXY: a d_max band along the edge
  bool curved = false;
};

// A node's allowedDeviationXY (its vehicle type's node property, else its nodePosition's).
struct LifNodeDeviation {
  std::string node;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  LifDeviation deviation;
};

// The d_max zones of the allowed deviations (out.deviations): an ellipse around each node, a band along each
// edge with one, d_max the semi-minor axis; a zero axis ("as precisely as the vehicle can") sets none and
// is counted in a note.
void deviation_zones(const std::vector<LifNodeDeviation>& nodes, const std::vector<LifEdge>& edges,
                     ImportedLayout& out);

// Chains of edges become routes (named after their layouts), corridors zones with their d_max.
void build_routes(std::vector<LifEdge> edges, const LayoutImportOptions& o, ImportedLayout& out);

}  // namespace waymark::imports::detail
