#include "core/model/area.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

namespace waymark::model {
namespace {

using Interval = std::pair<double, double>;

// The lattice line p(s) = s d + o n, in its own coordinates: (s, t) with t the signed distance off the line.
struct Line {
  Point d, n;
  double o = 0.0;
  Point local(const Point& p) const { return {d.dot(p), n.dot(p) - o}; }
  Point at(double s) const { return s * d + o * n; }
};

// Where the line crosses the rings' edges (half-open in t, so that a vertex on the line counts once).
void crossings(const Line& line, const Polygon& ring, std::vector<double>& out) {
  for (size_t i = 0, n = ring.size(); i < n; ++i) {
    const Point u = line.local(ring[i]), v = line.local(ring[(i + 1) % n]);
    if ((u.y() > 0.0) != (v.y() > 0.0)) out.push_back(u.x() + (0.0 - u.y()) * (v.x() - u.x()) / (v.y() - u.y()));
  }
}

// The even-odd inside of a group of rings along the line.
std::vector<Interval> inside(const Line& line, const std::vector<Polygon>& rings) {
  std::vector<double> s;
  for (const auto& r : rings) crossings(line, r, s);
  std::sort(s.begin(), s.end());
  std::vector<Interval> out;
  for (size_t i = 0; i + 1 < s.size(); i += 2)
    if (s[i + 1] > s[i]) out.emplace_back(s[i], s[i + 1]);
  return out;
}

// The points of the line within r of the segment u-v: the line's chord of the capsule, an interval since the
// capsule is convex (the hull of its chords of the two end discs and of the rectangle between them).
std::optional<Interval> near_segment(const Line& line, const Point& pu, const Point& pv, double r) {
  const Point u = line.local(pu), v = line.local(pv);
  double lo = INFINITY, hi = -INFINITY;
  auto disc = [&](const Point& c) {
    if (std::abs(c.y()) >= r) return;
    const double h = std::sqrt(r * r - c.y() * c.y());
    lo = std::min(lo, c.x() - h), hi = std::max(hi, c.x() + h);
  };
  disc(u), disc(v);
  const Point e = v - u;
  if (e.norm() > 0.0) {
    const Point m = Point(-e.y(), e.x()).normalized() * r;
    const Point q[4] = {u + m, v + m, v - m, u - m};
    for (int i = 0; i < 4; ++i) {
      const Point& a = q[i];
      const Point& b = q[(i + 1) % 4];
      if ((a.y() > 0.0) != (b.y() > 0.0)) {
        const double s = a.x() + (0.0 - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        lo = std::min(lo, s), hi = std::max(hi, s);
      }
    }
  }
  if (!(hi > lo)) return std::nullopt;
  return Interval{lo, hi};
}

std::vector<Interval> subtract(const std::vector<Interval>& keep, std::vector<Interval> cut) {
  std::sort(cut.begin(), cut.end());
  std::vector<Interval> out;
  for (auto [lo, hi] : keep) {
    for (const auto& [c0, c1] : cut) {
      if (c1 <= lo) continue;
      if (c0 >= hi) break;
      if (c0 > lo) out.emplace_back(lo, c0);
      lo = std::max(lo, c1);
      if (lo >= hi) break;
    }
    if (hi > lo) out.emplace_back(lo, hi);
  }
  return out;
}

void for_ring_edges(const Polygon& ring, const auto& f) {
  for (size_t i = 0, n = ring.size(); i < n; ++i) f(ring[i], ring[(i + 1) % n]);
}

}  // namespace

Obstacles obstacles_of(const std::vector<Occluder>& occluders) {
  Obstacles out;
  for (const auto& o : occluders) {
    const size_t n = o.points.size();
    for (size_t i = 0; i + 1 < n; ++i) out.edges.emplace_back(o.points[i], o.points[i + 1]);
    if (o.closed && n > 2 && o.points.front() != o.points.back())
      out.edges.emplace_back(o.points.back(), o.points.front());
    if (!o.solid) continue;
    if (static_cast<int>(out.solids.size()) <= o.layer) out.solids.resize(o.layer + 1);
    out.solids[o.layer].push_back(o.points);
  }
  return out;
}

std::vector<Lane> lane_lattice(const Area& area, const Obstacles& obstacles, double radius) {
  std::vector<Lane> out;
  if (area.outline.size() < 3 || !(area.lane_spacing > 0.0) || area.headings < 1) return out;
  std::vector<std::pair<Point, Point>> edges = obstacles.edges;
  for_ring_edges(area.outline, [&](const Point& a, const Point& b) { edges.emplace_back(a, b); });
  for (const auto& h : area.holes) for_ring_edges(h, [&](const Point& a, const Point& b) { edges.emplace_back(a, b); });
  for (int j = 0; j < area.headings; ++j) {
    const double deg = 360.0 * j / area.headings;
    const double rad = deg * std::numbers::pi / 180.0;
    Line line{{std::cos(rad), std::sin(rad)}, {-std::sin(rad), std::cos(rad)}};
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : area.outline) lo = std::min(lo, line.n.dot(p)), hi = std::max(hi, line.n.dot(p));
    for (int k = static_cast<int>(std::ceil(lo / area.lane_spacing));
         k <= static_cast<int>(std::floor(hi / area.lane_spacing)); ++k) {
      line.o = k * area.lane_spacing;
      std::vector<Interval> free = inside(line, {area.outline});
      std::vector<Interval> cut;
      for (const auto& h : area.holes)
        for (const auto& i : inside(line, {h})) cut.push_back(i);
      for (const auto& group : obstacles.solids)
        for (const auto& i : inside(line, group)) cut.push_back(i);
      if (radius > 0.0)
        for (const auto& [a, b] : edges)
          if (auto i = near_segment(line, a, b, radius)) cut.push_back(*i);
      for (const auto& [s0, s1] : subtract(free, std::move(cut)))
        if (s1 - s0 >= min_lane_length) out.push_back({j, deg, k, line.at(s0), line.at(s1)});
    }
  }
  return out;
}

bool drivable(const Area& area, const Obstacles& obstacles, double radius, const Point& p) {
  if (!contains(area.outline, p)) return false;
  for (const auto& h : area.holes)
    if (contains(h, p)) return false;
  for (const auto& group : obstacles.solids) {
    bool in = false;
    for (const auto& r : group) in = in != contains(r, p);
    if (in) return false;
  }
  auto near = [&](const Point& a, const Point& b) { return distance_to_segment(p, a, b) < radius; };
  for (const auto& [a, b] : obstacles.edges)
    if (near(a, b)) return false;
  bool hit = false;
  for_ring_edges(area.outline, [&](const Point& a, const Point& b) { hit = hit || near(a, b); });
  for (const auto& h : area.holes) for_ring_edges(h, [&](const Point& a, const Point& b) { hit = hit || near(a, b); });
  return !hit;
}

}  // namespace waymark::model
