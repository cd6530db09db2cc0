#pragma once
// Points bucketed in square cells as wide as a search radius, so "which points lie within r of x" looks
// at the 3x3 cells around x instead of every point. Used for the landmarks a step can see and for the
// steps of a trajectory that can see a landmark. Indices always come out ascending, the order a linear
// scan gives, so the recursions observe landmarks in the same order (and give the same bits) either way.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace waymark::estimation {

class PointGrid {
 public:
  PointGrid() = default;
  PointGrid(std::span<const Eigen::Vector2d> points, double radius);

  void push_back(const Eigen::Vector2d& p);
  int size() const { return static_cast<int>(points_.size()); }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  double radius() const { return radius_; }

  // The indices of the points within `radius()` of x, ascending, into `out` (cleared first).
  void near(const Eigen::Vector2d& x, std::vector<int>& out) const;

 private:
  // Below this many points a scan of all of them is faster than the cells.
  static constexpr int linear_below = 24;
  std::int64_t key(long cx, long cy) const { return (static_cast<std::int64_t>(cx) << 32) ^ (cy & 0xffffffffLL); }
  long cell_of(double v) const;

  std::vector<Eigen::Vector2d> points_;
  double radius_ = 1.0;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

}  // namespace waymark::estimation
