#pragma once
// Walls and racks that block the view (docs/model.md, Line of sight): vertical prisms on the floor, each a
// footprint (a closed polygon: a rack, a column; or an open polyline: a wall of no thickness) and a height
// (infinite: full height, blocking every sight line). The edges are kept in a uniform grid, so that a sight
// test looks only at the edges near its line.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace waymark::model {

inline constexpr double full_height = std::numeric_limits<double>::infinity();
// A crossing this close to the landmark does not block: the landmark is mounted on that face.
inline constexpr double face_tolerance = 1e-3;  // m

struct Occluder {
  std::vector<Eigen::Vector2d> points;  // world m
  bool closed = false;                  // its last point joins its first
  bool solid = false;                   // closed and filled: a footprint (a rack, a column), not walls around a room
  double height = full_height;          // m above the floor
  // The plan layer it comes from. One layer's footprints may nest (a ROS map's walls: an outer boundary with
  // a boundary inside it around each room): a point is in the material where an odd number of them hold it.
  int layer = 0;
};

// Where a route crosses an occluder's edge: the step it crosses on, the point, and the occluder.
struct Crossing {
  int t = 0;  // between the desired states t and t + 1
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  int occluder = 0;
  friend bool operator==(const Crossing&, const Crossing&) = default;
};

struct OccluderEdge {
  Eigen::Vector2d a, b;
  double height = full_height;
  int occluder = 0;  // index into the list
};

class Occluders {
 public:
  Occluders() = default;
  // `cell`: the grid's cell side, m.
  explicit Occluders(std::vector<Occluder> list, double cell = 2.0);

  bool empty() const { return edges_.empty(); }
  const std::vector<Occluder>& list() const { return list_; }
  std::size_t edge_count() const { return edges_.size(); }
  // A hash of the edges and heights: equal for equal occluders (the Monte Carlo memo keys a route by it).
  std::uint64_t fingerprint() const { return fingerprint_; }

  // The plain rule: the sight line from the sensor at (p, h_s) to the landmark at (l, l_z) is blocked by
  // an edge its projection crosses at s in [0, 1] (more than face_tolerance from l) where the line's height
  // h_s + s (l_z - h_s) is below the edge's height. A footprint that contains p blocks nothing (a route
  // through a rack is a modelling error, warned about elsewhere).
  // `hint`: an edge to try first (the one that blocked a line from nearby; -1: none). The answer is the same.
  bool blocks(const Eigen::Vector2d& p, double h_s, const Eigen::Vector2d& l, double l_z, int hint = -1) const;
  // The index of an edge that blocks that sight line by the plain rule, or -1.
  int blocking_edge(const Eigen::Vector2d& p, double h_s, const Eigen::Vector2d& l, double l_z, int hint = -1) const;

  // The closed footprints that contain p.
  bool inside_footprint(const Eigen::Vector2d& p, int occluder) const;
  std::vector<int> footprints_containing(const Eigen::Vector2d& p) const;
  // Whether p stands in solid material (a rack, a column, an occupied cell): an odd number of one layer's
  // footprints contain it; a room inside a ROS map's walls is inside two and so free.
  bool in_material(const Eigen::Vector2d& p) const;
  // Of the footprints `containing` a point (footprints_containing), whether k is one whose material holds it.
  bool in_material_of(const std::vector<int>& containing, int k) const;
  // The first crossing of the segment a -> b with any edge (whatever its height: the robot drives into
  // it); false when there is none. `s`: the fraction of the way from a.
  bool first_crossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double& s, int& occluder) const;

  // Calls f(edge) once for every edge whose cell range meets the box [lo, hi] (a superset of the edges that
  // meet it); f returns true to stop. Returns whether it stopped.
  template <class F>
  bool for_edges_near(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, F&& f) const;
  // The same for the edges in the cells that the segment a -> b grown by r passes through: a sight line's
  // corridor, not its whole box where that box is large.
  template <class F>
  bool for_edges_along(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, F&& f) const;

 private:
  // Calls cell(index) for every cell that the segment a -> b grown by r meets (a superset: per row of cells,
  // the columns its part in that row's band spans).
  template <class F>
  void for_cells_along(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, F&& cell) const;
  // Calls f for the edges of the cells [x0, x1] x [y0, y1], each once; f returns true to stop.
  template <class F>
  bool scan_cells(int x0, int x1, int y0, int y1, F&& f) const;
  // A stamp per call so that an edge met in several cells is visited once.
  static unsigned next_visit(std::size_t edges, std::vector<unsigned>*& stamp);
  std::vector<Occluder> list_;
  std::vector<OccluderEdge> edges_;
  double cell_ = 2.0, inv_cell_ = 0.5;
  std::uint64_t fingerprint_ = 0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;            // edge indices per cell
  std::vector<std::vector<int>> footprint_cells_;  // closed occluders whose box covers the cell
  // Inline: every sight test asks for four. Clamped as doubles, so a far point cannot overflow the int.
  int cell_x(double x) const {
    return static_cast<int>(std::clamp(std::floor((x - origin_.x()) * inv_cell_), 0.0, nx_ - 1.0));
  }
  int cell_y(double y) const {
    return static_cast<int>(std::clamp(std::floor((y - origin_.y()) * inv_cell_), 0.0, ny_ - 1.0));
  }
};

inline unsigned Occluders::next_visit(std::size_t edges, std::vector<unsigned>*& stamp) {
  thread_local std::vector<unsigned> stamps;
  thread_local unsigned tick = 0;
  if (stamps.size() < edges) stamps.assign(edges, 0);
  if (++tick == 0) std::fill(stamps.begin(), stamps.end(), 0), tick = 1;
  stamp = &stamps;
  return tick;
}

template <class F>
bool Occluders::scan_cells(int x0, int x1, int y0, int y1, F&& f) const {
  std::vector<unsigned>* stamp = nullptr;
  const unsigned tick = next_visit(edges_.size(), stamp);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (int e : cells_[static_cast<std::size_t>(y) * nx_ + x]) {
        if ((*stamp)[e] == tick) continue;
        (*stamp)[e] = tick;
        if (f(edges_[e])) return true;
      }
  return false;
}

template <class F>
bool Occluders::for_edges_near(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, F&& f) const {
  if (edges_.empty()) return false;
  return scan_cells(cell_x(lo.x()), cell_x(hi.x()), cell_y(lo.y()), cell_y(hi.y()), f);
}

template <class F>
void Occluders::for_cells_along(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, F&& cell) const {
  const double ylo = std::min(a.y(), b.y()) - r, yhi = std::max(a.y(), b.y()) + r;
  const double dy = b.y() - a.y();
  for (int y = cell_y(ylo), y1 = cell_y(yhi); y <= y1; ++y) {
    // The part of the segment whose height lies in this row's band grown by r (the whole segment when flat).
    const double band0 = origin_.y() + y * cell_ - r, band1 = band0 + cell_ + 2.0 * r;
    double u0 = 0.0, u1 = 1.0;
    if (std::abs(dy) > 1e-12) {
      const double s0 = (band0 - a.y()) / dy, s1 = (band1 - a.y()) / dy;
      u0 = std::max(0.0, std::min(s0, s1));
      u1 = std::min(1.0, std::max(s0, s1));
      if (u0 > u1) continue;
    }
    const double xa = a.x() + u0 * (b.x() - a.x()), xb = a.x() + u1 * (b.x() - a.x());
    for (int x = cell_x(std::min(xa, xb) - r), x1 = cell_x(std::max(xa, xb) + r); x <= x1; ++x)
      cell(static_cast<std::size_t>(y) * nx_ + x);
  }
}

template <class F>
bool Occluders::for_edges_along(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, F&& f) const {
  if (edges_.empty()) return false;
  // A box of up to 400 cells (a 40 m line in 2 m cells) is scanned whole: a long edge that blocks the line is
  // met in its first row, where the walk would reach it only at the crossing. Beyond (clutter's small
  // cells), the walk visits far fewer edges.
  const int x0 = cell_x(std::min(a.x(), b.x()) - r), x1 = cell_x(std::max(a.x(), b.x()) + r);
  const int y0 = cell_y(std::min(a.y(), b.y()) - r), y1 = cell_y(std::max(a.y(), b.y()) + r);
  if ((x1 - x0 + 1) * (y1 - y0 + 1) <= 400) return scan_cells(x0, x1, y0, y1, f);
  std::vector<unsigned>* stamp = nullptr;
  const unsigned tick = next_visit(edges_.size(), stamp);
  bool stopped = false;
  for_cells_along(a, b, r, [&](std::size_t c) {
    if (stopped) return;
    for (int e : cells_[c]) {
      if ((*stamp)[e] == tick) continue;
      (*stamp)[e] = tick;
      if (f(edges_[e])) {
        stopped = true;
        return;
      }
    }
  });
  return stopped;
}

}  // namespace waymark::model
