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
  // `area` (x0, y0, x1, y1): where the points and the queries mostly are; the cells cover it densely.
  // Points outside it still count (they are kept in a list of their own), unless `area_holds_queries`:
  // every query lies at least `radius` inside the area, so points outside can never be near one.
  // Empty: the points' box.
  PointGrid(std::span<const Eigen::Vector2d> points, double radius, const Eigen::Vector4d* area = nullptr,
            bool area_holds_queries = false);

  void push_back(const Eigen::Vector2d& p);
  int size() const { return static_cast<int>(points_.size()); }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  double radius() const { return radius_; }

  // The indices of the points within `radius()` of x, ascending, into `out` (cleared first).
  void near(const Eigen::Vector2d& x, std::vector<int>& out) const;

 private:
  // Below this many points a scan of all of them is faster than the cells.
  static constexpr int linear_below = 24;
  // More cells than this (a huge area for a small radius) are not allocated: those points go outside.
  static constexpr long max_cells = 1L << 22;
  long column(double x) const;
  long row(double y) const;

  std::vector<Eigen::Vector2d> points_;
  double radius_ = 1.0;
  double x0_ = 0.0, y0_ = 0.0;
  long nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;  // nx_ * ny_, row-major
  std::vector<int> outside_;             // points beyond the cells, scanned on every query
  bool drop_outside_ = false;
};

}  // namespace waymark::estimation
