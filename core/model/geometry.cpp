#include "core/model/geometry.hpp"

#include <cmath>

#include <algorithm>

namespace waymark::model {

double distance_to_segment(const Point& p, const Point& a, const Point& b) {
  const Point ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

bool contains(const Polygon& poly, const Point& p) {
  const size_t n = poly.size();
  if (n < 3) return false;
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    if (distance_to_segment(p, poly[j], poly[i]) < 1e-12) return true;
    const Point& a = poly[i];
    const Point& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

bool segment_meets_rectangle(const Point& a, const Point& b, const Eigen::Vector4d& rect) {
  const Point d = b - a;
  double t0 = 0.0, t1 = 1.0;
  // Each side: the part of the segment on its inner side, p t <= q.
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - rect[0], rect[2] - a.x(), a.y() - rect[1], rect[3] - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;  // parallel to the side and outside it
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

Polygon rectangle(double x0, double y0, double x1, double y1) {
  return {Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)};
}

double polyline_length(const std::vector<Point>& pts) {
  double s = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) s += (pts[i] - pts[i - 1]).norm();
  return s;
}

double polygon_area(const Polygon& poly) {
  double twice = 0.0;
  for (size_t i = 0, n = poly.size(); i < n; ++i) {
    const Point& a = poly[i];
    const Point& b = poly[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(twice);
}

double polygon_perimeter(const Polygon& poly) {
  if (poly.size() < 2) return 0.0;
  return polyline_length(poly) + (poly.back() - poly.front()).norm();
}

}  // namespace waymark::model
