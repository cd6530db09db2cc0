#pragma once
// Geometry the scene builder needs: confidence ellipses of 2x2 covariances, polygon triangulation.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/scene/primitives.hpp"

namespace waymark::scene {

// The c-scaled ellipse of a 2x2 covariance S: semi-axes c sqrt(lambda_1) >= c sqrt(lambda_2) and the
// direction of the first eigenvector (000 eq. 16 uses its major axis as a_t).
Ellipse covariance_ellipse(const Eigen::Vector2d& centre, const Eigen::Matrix2d& S, double c);

// Ear clipping of a simple polygon (either orientation); indices into `pts`. Degenerate input gives
// fewer triangles, never a crash.
std::vector<std::array<int, 3>> triangulate(const std::vector<Point>& pts);

// Points on an ellipse's outline, `n` of them (counter-clockwise, world).
std::vector<Point> ellipse_points(const Ellipse& e, int n);

}  // namespace waymark::scene
