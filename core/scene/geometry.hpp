#pragma once
// Geometry the scene builder needs: confidence ellipses of 2x2 covariances, polygon triangulation.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/scene/primitives.hpp"
#include "core/scene/view.hpp"

namespace waymark::scene {

// The c-scaled ellipse of a 2x2 covariance S: semi-axes c sqrt(lambda_1) >= c sqrt(lambda_2) and the
// direction of the first eigenvector (000 eq. 16 uses its major axis as a_t).
Ellipse covariance_ellipse(const Eigen::Vector2d& centre, const Eigen::Matrix2d& S, double c);

// Ear clipping of a simple polygon (either orientation); indices into `pts`. Degenerate input gives
// fewer triangles, never a crash.
std::vector<std::array<int, 3>> triangulate(const std::vector<Point>& pts);

// The points of a polyline that keep every dropped point within `tolerance` of the line through those
// kept (Douglas-Peucker; the first and the last always stay). A straight run becomes its two ends.
std::vector<Point> simplify_polyline(const std::vector<Point>& pts, double tolerance);

// Points on an ellipse's outline, `n` of them (counter-clockwise, world).
std::vector<Point> ellipse_points(const Ellipse& e, int n);

// Where a text will sit on screen, x0, y0, x1, y1 in pixels, estimated without font metrics (DejaVu Sans
// averages 0.56 of the line height per character): enough to keep labels from covering symbols.
Eigen::Vector4d estimated_text_box(const Text& t, const View& v);

inline bool boxes_overlap(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

}  // namespace waymark::scene
