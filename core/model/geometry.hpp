#pragma once
// Plane geometry on polygons in world metres.
#include <Eigen/Core>
#include <vector>

namespace waymark::model {

using Point = Eigen::Vector2d;
using Polygon = std::vector<Point>;

// Even-odd rule; points on the boundary count as inside.
bool contains(const Polygon& poly, const Point& p);
double distance_to_segment(const Point& p, const Point& a, const Point& b);
// Whether the segment a-b has a point in the closed rectangle x0, y0, x1, y1 (Liang-Barsky clipping).
bool segment_meets_rectangle(const Point& a, const Point& b, const Eigen::Vector4d& rect);
Polygon rectangle(double x0, double y0, double x1, double y1);
double polyline_length(const std::vector<Point>& pts);
// Enclosed area (shoelace formula, absolute) and boundary length of a simple polygon.
double polygon_area(const Polygon& poly);
double polygon_perimeter(const Polygon& poly);

}  // namespace waymark::model
