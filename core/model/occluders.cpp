#include "core/model/occluders.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace waymark::model {
namespace {

// Whether the segments p -> l and a -> b cross; s: the fraction of the way from p to l.
bool crossing(const Eigen::Vector2d& p, const Eigen::Vector2d& l, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
              double& s) {
  const Eigen::Vector2d r = l - p, q = b - a, w = a - p;
  const double den = r.x() * q.y() - r.y() * q.x();
  if (std::abs(den) < 1e-15) return false;  // parallel: no single crossing (a measure-zero case)
  s = (w.x() * q.y() - w.y() * q.x()) / den;
  const double u = (w.x() * r.y() - w.y() * r.x()) / den;
  return s >= 0.0 && s <= 1.0 && u >= 0.0 && u <= 1.0;
}

bool point_in_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto &a = poly[i], &b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

}  // namespace

namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Whether b lies on the straight line a -> c, between them (a vertex a drawing tool left in a straight side).
bool straight_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - b;
  return u.dot(v) > 0.0 && std::abs(cross2(u, v)) <= 1e-9 * u.norm() * v.norm();
}

// One occluder's edges with every vertex in the middle of a straight side dropped.
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> straight_edges(const Occluder& o) {
  std::vector<Eigen::Vector2d> pts;
  for (const auto& q : o.points)
    if (pts.empty() || (q - pts.back()).norm() >= 1e-12) pts.push_back(q);
  const bool closed = o.closed && pts.size() > 2;
  if (closed && (pts.front() - pts.back()).norm() < 1e-12) pts.pop_back();
  std::vector<Eigen::Vector2d> kept;
  const size_t n = pts.size();
  for (size_t i = 0; i < n; ++i) {
    const bool ends = !closed && (i == 0 || i + 1 == n);
    if (ends || n < 3 || !straight_through(pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n])) kept.push_back(pts[i]);
  }
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> out;
  const size_t m = kept.size();
  for (size_t i = 0; i + 1 < m + (closed && m > 2 ? 1 : 0); ++i) out.emplace_back(kept[i], kept[(i + 1) % m]);
  return out;
}

// Open edges of one layer and height that lie on one line and touch or overlap become one edge: a wall
// drawn as a thousand short pieces is tested as the one edge it is. Closed footprints keep their own
// edges, which say whose material a point is in.
std::vector<OccluderEdge> merge_collinear(std::vector<OccluderEdge> open, const std::vector<Occluder>& list) {
  struct Keyed {
    int layer;
    double height, angle, offset, from, to;
    OccluderEdge e;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(open.size());
  for (const auto& e : open) {
    Eigen::Vector2d d = (e.b - e.a).normalized();
    if (d.x() < 0.0 || (d.x() == 0.0 && d.y() < 0.0)) d = -d;  // one direction per line
    const double u = d.dot(e.a), v = d.dot(e.b);
    keyed.push_back({list[static_cast<size_t>(e.occluder)].layer, e.height, std::atan2(d.y(), d.x()), cross2(d, e.a),
                     std::min(u, v), std::max(u, v), e});
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    return std::tie(a.layer, a.height, a.angle, a.offset, a.from) <
           std::tie(b.layer, b.height, b.angle, b.offset, b.from);
  });
  std::vector<OccluderEdge> out;
  for (size_t i = 0; i < keyed.size();) {
    const Keyed& first = keyed[i];
    const Eigen::Vector2d d(std::cos(first.angle), std::sin(first.angle)), n(-d.y(), d.x());
    double to = first.to;
    size_t j = i + 1;
    for (; j < keyed.size(); ++j) {
      const Keyed& k = keyed[j];
      const bool same_line = k.layer == first.layer && k.height == first.height &&
                             std::abs(k.angle - first.angle) <= 1e-9 && std::abs(k.offset - first.offset) <= 1e-9;
      if (!same_line || k.from > to + 1e-9) break;
      to = std::max(to, k.to);
    }
    if (j == i + 1) {
      out.push_back(first.e);
    } else {
      OccluderEdge e = first.e;
      e.a = first.offset * n + first.from * d;
      e.b = first.offset * n + to * d;
      out.push_back(e);
    }
    i = j;
  }
  return out;
}

}  // namespace

Occluders::Occluders(std::vector<Occluder> list, double cell) : list_(std::move(list)), cell_(cell) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::vector<OccluderEdge> open;
  for (size_t k = 0; k < list_.size(); ++k) {
    const auto& o = list_[k];
    if (o.points.size() < 2 || !(o.height > 0.0)) continue;
    for (const auto& [a, b] : straight_edges(o))
      (o.closed ? edges_ : open).push_back({a, b, o.height, static_cast<int>(k)});
  }
  for (const auto& e : merge_collinear(std::move(open), list_)) edges_.push_back(e);
  for (const auto& e : edges_) lo = lo.cwiseMin(e.a).cwiseMin(e.b), hi = hi.cwiseMax(e.a).cwiseMax(e.b);
  fingerprint_ = 1469598103934665603ull;  // FNV-1a over the edges' numbers
  auto mix = [&](double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    fingerprint_ = (fingerprint_ ^ bits) * 1099511628211ull;
  };
  for (const auto& e : edges_) mix(e.a.x()), mix(e.a.y()), mix(e.b.x()), mix(e.b.y()), mix(e.height);
  for (const auto& o : list_) mix(o.solid ? 1.0 : 0.0);
  if (edges_.empty()) return;
  // A site of 240 m x 160 m in 2 m cells is 9,600 cells; a plan far larger gets larger cells.
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(1e-9);
  const double least_cell = std::sqrt(extent.x() * extent.y() / 1e6);
  cell_ = std::max(cell_, least_cell);
  // Clutter (thousands of short pieces) gets smaller cells, about 8 edges to a cell where there are edges: a
  // test then looks at the pieces near its line, not at a few hundred in each 2 m cell.
  {
    std::vector<int> count;
    const int cx = static_cast<int>(extent.x() / cell_) + 1, cy = static_cast<int>(extent.y() / cell_) + 1;
    count.assign(static_cast<std::size_t>(cx) * cy, 0);
    for (const auto& e : edges_) {
      const Eigen::Vector2d m = 0.5 * (e.a + e.b) - lo;
      ++count[static_cast<std::size_t>(std::min(cy - 1, static_cast<int>(m.y() / cell_))) * cx +
              std::min(cx - 1, static_cast<int>(m.x() / cell_))];
    }
    const auto occupied = std::count_if(count.begin(), count.end(), [](int c) { return c > 0; });
    const double per_cell = static_cast<double>(edges_.size()) / std::max<long>(occupied, 1);
    if (per_cell > 32.0) cell_ = std::max({0.25, least_cell, cell_ * std::sqrt(8.0 / per_cell)});
  }
  origin_ = lo;
  inv_cell_ = 1.0 / cell_;
  nx_ = static_cast<int>(extent.x() / cell_) + 1;
  ny_ = static_cast<int>(extent.y() / cell_) + 1;
  cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  footprint_cells_.assign(cells_.size(), {});
  for (size_t k = 0; k < list_.size(); ++k) {
    const auto& o = list_[k];
    if (!o.closed || !o.solid || o.points.size() < 3) continue;
    Eigen::Vector2d a = o.points.front(), b = a;
    for (const auto& q : o.points) a = a.cwiseMin(q), b = b.cwiseMax(q);
    for (int y = cell_y(a.y()); y <= cell_y(b.y()); ++y)
      for (int x = cell_x(a.x()); x <= cell_x(b.x()); ++x)
        footprint_cells_[static_cast<std::size_t>(y) * nx_ + x].push_back(static_cast<int>(k));
  }
  // An edge goes into the cells it passes through (a long diagonal one not into its whole box).
  for (size_t e = 0; e < edges_.size(); ++e)
    for_cells_along(edges_[e].a, edges_[e].b, 1e-9, [&](std::size_t c) { cells_[c].push_back(static_cast<int>(e)); });
}


bool Occluders::inside_footprint(const Eigen::Vector2d& p, int occluder) const {
  const auto& o = list_[static_cast<size_t>(occluder)];
  return o.closed && o.solid && o.points.size() >= 3 && point_in_polygon(o.points, p);
}

std::vector<int> Occluders::footprints_containing(const Eigen::Vector2d& p) const {
  std::vector<int> out;
  if (edges_.empty()) return out;
  const Eigen::Vector2d far = origin_ + cell_ * Eigen::Vector2d(nx_, ny_);
  if (p.x() < origin_.x() || p.y() < origin_.y() || p.x() > far.x() || p.y() > far.y()) return out;
  for (int k : footprint_cells_[static_cast<std::size_t>(cell_y(p.y())) * nx_ + cell_x(p.x())])
    if (inside_footprint(p, k)) out.push_back(k);
  return out;
}

bool Occluders::in_material_of(const std::vector<int>& containing, int k) const {
  if (std::find(containing.begin(), containing.end(), k) == containing.end()) return false;
  const int layer = list_[static_cast<size_t>(k)].layer;
  return std::count_if(containing.begin(), containing.end(),
                       [&](int j) { return list_[static_cast<size_t>(j)].layer == layer; }) %
             2 ==
         1;
}

bool Occluders::in_material(const Eigen::Vector2d& p) const {
  const auto containing = footprints_containing(p);
  return std::any_of(containing.begin(), containing.end(), [&](int k) { return in_material_of(containing, k); });
}

bool Occluders::first_crossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double& s, int& occluder) const {
  s = std::numeric_limits<double>::infinity();
  for_edges_along(a, b, 0.0, [&](const OccluderEdge& e) {
    double f = 0.0;
    if (crossing(a, b, e.a, e.b, f) && f < s) s = f, occluder = e.occluder;
    return false;
  });
  return std::isfinite(s);
}

int Occluders::blocking_edge(const Eigen::Vector2d& p, double h_s, const Eigen::Vector2d& l, double l_z,
                             int hint) const {
  if (edges_.empty()) return -1;
  const double length = (l - p).norm();
  // Whether p stands in footprint k's material (not in a room its layer's walls enclose), looked up once.
  thread_local std::vector<int> containing;
  bool looked = false;
  auto stands_in = [&](int k) {
    if (!looked) containing = footprints_containing(p), looked = true;
    return in_material_of(containing, k);
  };
  auto blocks_by = [&](const OccluderEdge& e) {
    double s = 0.0;
    if (!crossing(p, l, e.a, e.b, s)) return false;
    if ((1.0 - s) * length <= face_tolerance) return false;  // on the landmark's own face
    if (!(h_s + s * (l_z - h_s) < e.height)) return false;   // the line passes above it
    return !(list_[static_cast<size_t>(e.occluder)].solid && stands_in(e.occluder));
  };
  // The edge that blocked a line from nearby most likely blocks this one too: one edge in place of a scan.
  if (hint >= 0 && hint < static_cast<int>(edges_.size()) && blocks_by(edges_[static_cast<size_t>(hint)])) return hint;
  int found = -1;
  for_edges_along(p, l, 0.0, [&](const OccluderEdge& e) {
    if (!blocks_by(e)) return false;
    found = static_cast<int>(&e - edges_.data());
    return true;
  });
  return found;
}

bool Occluders::blocks(const Eigen::Vector2d& p, double h_s, const Eigen::Vector2d& l, double l_z, int hint) const {
  return blocking_edge(p, h_s, l, l_z, hint) >= 0;
}

}  // namespace waymark::model
