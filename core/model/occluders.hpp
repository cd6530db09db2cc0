#pragma once
// Walls and racks that block the view (docs/model.md, Line of sight): vertical prisms on the floor, each a
// footprint (a closed polygon: a rack, a column; or an open polyline: a wall of no thickness) and a height
// (infinite: full height, blocking every sight line). The edges are kept in a uniform grid, so that a sight
// test looks only at the edges near its line.
#include <Eigen/Core>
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
  bool blocks(const Eigen::Vector2d& p, double h_s, const Eigen::Vector2d& l, double l_z) const;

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

 private:
  std::vector<Occluder> list_;
  std::vector<OccluderEdge> edges_;
  double cell_ = 2.0;
  std::uint64_t fingerprint_ = 0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;            // edge indices per cell
  std::vector<std::vector<int>> footprint_cells_;  // closed occluders whose box covers the cell
  int cell_x(double x) const;
  int cell_y(double y) const;
};

template <class F>
bool Occluders::for_edges_near(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, F&& f) const {
  if (edges_.empty()) return false;
  // An edge lies in every cell its box covers: one edge can be met in several cells, so a stamp per
  // call keeps each to one visit.
  thread_local std::vector<unsigned> stamp;
  thread_local unsigned tick = 0;
  if (stamp.size() < edges_.size()) stamp.assign(edges_.size(), 0);
  if (++tick == 0) std::fill(stamp.begin(), stamp.end(), 0), tick = 1;
  const int x0 = cell_x(lo.x()), x1 = cell_x(hi.x()), y0 = cell_y(lo.y()), y1 = cell_y(hi.y());
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (int e : cells_[static_cast<std::size_t>(y) * nx_ + x]) {
        if (stamp[e] == tick) continue;
        stamp[e] = tick;
        if (f(edges_[e])) return true;
      }
  return false;
}

}  // namespace waymark::model
