#include "core/scene/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/estimation/deviation.hpp"

namespace waymark::scene {

Ellipse covariance_ellipse(const Eigen::Vector2d& centre, const Eigen::Matrix2d& S, double c) {
  const Eigen::Vector2d lambda = estimation::eigenvalues_sym2(S);
  Ellipse e;
  e.centre = centre;
  e.semi_major = c * std::sqrt(std::max(lambda[0], 0.0));
  e.semi_minor = c * std::sqrt(std::max(lambda[1], 0.0));
  // Major axis angle of a symmetric 2x2: 0.5 atan2(2 s_xy, s_xx - s_yy).
  const double sxy = 0.5 * (S(0, 1) + S(1, 0));
  e.angle = 0.5 * std::atan2(2.0 * sxy, S(0, 0) - S(1, 1));
  return e;
}

std::vector<Point> simplify_polyline(const std::vector<Point>& pts, double tolerance) {
  const size_t n = pts.size();
  if (n < 3) return pts;
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  // An explicit stack of spans: a path of 100,000 points must not recurse that deep.
  std::vector<std::pair<size_t, size_t>> spans{{0, n - 1}};
  const double tol2 = tolerance * tolerance;
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    if (b <= a + 1) continue;
    const Point d = pts[b] - pts[a];
    const double len2 = d.squaredNorm();
    double worst = -1.0;
    size_t at = a;
    for (size_t i = a + 1; i < b; ++i) {
      // The squared distance to the segment a-b (to the point a where a and b coincide: a closed loop),
      // inline rather than model::distance_to_segment: this runs on every redraw (the distribution
      // centre's routes in 1.9 ms so, 2.7 ms with the call and its square root per point).
      const Point v = pts[i] - pts[a];
      const double s = len2 > 0.0 ? std::clamp(v.dot(d) / len2, 0.0, 1.0) : 0.0;
      const double e = (v - s * d).squaredNorm();
      if (e > worst) worst = e, at = i;
    }
    if (worst <= tol2) continue;
    keep[at] = 1;
    spans.emplace_back(a, at);
    spans.emplace_back(at, b);
  }
  std::vector<Point> out;
  for (size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(pts[i]);
  return out;
}

std::vector<Point> ellipse_points(const Ellipse& e, int n) {
  std::vector<Point> pts;
  pts.reserve(static_cast<size_t>(n));
  const double ca = std::cos(e.angle), sa = std::sin(e.angle);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    const double u = e.semi_major * std::cos(t), v = e.semi_minor * std::sin(t);
    pts.emplace_back(e.centre.x() + ca * u - sa * v, e.centre.y() + sa * u + ca * v);
  }
  return pts;
}

namespace {

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool inside_triangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

}  // namespace

std::vector<std::array<int, 3>> triangulate(const std::vector<Point>& pts) {
  std::vector<std::array<int, 3>> tris;
  const int n = static_cast<int>(pts.size());
  if (n < 3) return tris;
  double area2 = 0.0;
  for (int i = 0; i < n; ++i) area2 += cross(Point::Zero(), pts[i], pts[(i + 1) % n]);
  std::vector<int> idx(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) idx[i] = area2 >= 0 ? i : n - 1 - i;  // counter-clockwise order
  // O(n^3) worst case; regions have a handful of corners.
  int guard = 2 * n * n;
  while (idx.size() > 3 && guard-- > 0) {
    const int m = static_cast<int>(idx.size());
    bool clipped = false;
    for (int i = 0; i < m; ++i) {
      const int ia = idx[(i + m - 1) % m], ib = idx[i], ic = idx[(i + 1) % m];
      if (cross(pts[ia], pts[ib], pts[ic]) <= 0) continue;  // reflex or flat corner
      bool empty = true;
      for (int k : idx)
        if (k != ia && k != ib && k != ic && inside_triangle(pts[k], pts[ia], pts[ib], pts[ic])) {
          empty = false;
          break;
        }
      if (!empty) continue;
      tris.push_back({ia, ib, ic});
      idx.erase(idx.begin() + i);
      clipped = true;
      break;
    }
    if (!clipped) break;  // self-intersecting or degenerate: keep what we have
  }
  if (idx.size() == 3 && cross(pts[idx[0]], pts[idx[1]], pts[idx[2]]) > 0) tris.push_back({idx[0], idx[1], idx[2]});
  return tris;
}

Eigen::Vector4d estimated_text_box(const Text& t, const View& v) {
  const double w = 0.56 * t.size * static_cast<double>(t.text.size()), h = t.size;
  Eigen::Vector2d p = t.space == Space::world ? v.to_pixel(t.position) : t.position;
  p += t.offset.cast<double>();
  using A = Anchor;
  if (t.anchor == A::top || t.anchor == A::centre || t.anchor == A::bottom) p.x() -= 0.5 * w;
  if (t.anchor == A::top_right || t.anchor == A::right || t.anchor == A::bottom_right) p.x() -= w;
  if (t.anchor == A::left || t.anchor == A::centre || t.anchor == A::right) p.y() -= 0.5 * h;
  if (t.anchor == A::bottom_left || t.anchor == A::bottom || t.anchor == A::bottom_right) p.y() -= h;
  return {p.x(), p.y(), p.x() + w, p.y() + h};
}

}  // namespace waymark::scene
