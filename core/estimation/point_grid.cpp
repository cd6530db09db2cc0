#include "core/estimation/point_grid.hpp"

#include <algorithm>
#include <cmath>

namespace waymark::estimation {

PointGrid::PointGrid(std::span<const Eigen::Vector2d> points, double radius) : radius_(radius > 0.0 ? radius : 1.0) {
  points_.reserve(points.size());
  for (const auto& p : points) push_back(p);
}

long PointGrid::cell_of(double v) const {
  // Coordinates are bounded by the project limits; the clamp keeps a NaN or an absurd value in range.
  const double c = std::floor(v / radius_);
  return static_cast<long>(std::clamp(std::isfinite(c) ? c : 0.0, -1e9, 1e9));
}

void PointGrid::push_back(const Eigen::Vector2d& p) {
  const int i = static_cast<int>(points_.size());
  points_.push_back(p);
  cells_[key(cell_of(p.x()), cell_of(p.y()))].push_back(i);  // ascending within each cell
}

void PointGrid::near(const Eigen::Vector2d& x, std::vector<int>& out) const {
  out.clear();
  const double r2 = radius_ * radius_;
  if (size() < linear_below) {
    for (int i = 0; i < size(); ++i)
      if ((points_[i] - x).squaredNorm() <= r2) out.push_back(i);
    return;
  }
  const long cx = cell_of(x.x()), cy = cell_of(x.y());
  for (long i = cx - 1; i <= cx + 1; ++i)
    for (long j = cy - 1; j <= cy + 1; ++j) {
      const auto it = cells_.find(key(i, j));
      if (it == cells_.end()) continue;
      for (int k : it->second)
        if ((points_[k] - x).squaredNorm() <= r2) out.push_back(k);
    }
  std::sort(out.begin(), out.end());
}

}  // namespace waymark::estimation
