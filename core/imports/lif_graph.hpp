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

struct LifEdge {
  std::string id, from, to, layout;
  std::vector<Eigen::Vector2d> path;  // from the start node to the end node
  std::optional<double> max_speed;    // m/s
  std::optional<LifCorridor> corridor;
  bool curved = false;
};

// Chains of edges become routes (named after their layouts), corridors zones with their d_max.
void build_routes(std::vector<LifEdge> edges, const LayoutImportOptions& o, ImportedLayout& out);

}  // namespace waymark::imports::detail
