#pragma once
// What lies under the cursor: the nearest handle (waypoint, landmark, robot, polygon corner), else a
// path segment, else the inside of a region or zone. Pure geometry on the project, no ImGui.
#include <Eigen/Core>

#include "core/project/project.hpp"
#include "ui/document/selection.hpp"

namespace waymark::canvas {

struct Hit {
  document::Selection what;      // kind none: nothing there
  Eigen::Vector2d handle{0, 0};  // the handle's world position (what a drag moves)
};

// `tolerance`: metres (the pick radius in pixels divided by the scale). Formation robots are looked up
// in the project's formation section.
Hit hit_test(const project::Project& p, const Eigen::Vector2d& at, double tolerance, bool formation_mode);

}  // namespace waymark::canvas
