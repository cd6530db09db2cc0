#include "core/estimation/point_grid.hpp"

#include <algorithm>
#include <cmath>

namespace waymark::estimation {

PointGrid::PointGrid(std::span<const Eigen::Vector2d> points, double radius, const Eigen::Vector4d* area,
                     bool area_holds_queries)
    : radius_(radius > 0.0 && std::isfinite(radius) ? radius : 1.0) {
  Eigen::Vector4d box(0.0, 0.0, 0.0, 0.0);
  if (area) {
    box = *area;
  } else if (!points.empty()) {
    box << points[0].x(), points[0].y(), points[0].x(), points[0].y();
    for (const auto& p : points)
      box << std::min(box[0], p.x()), std::min(box[1], p.y()), std::max(box[2], p.x()), std::max(box[3], p.y());
  }
  const double w = (box[2] - box[0]) / radius_ + 1.0, h = (box[3] - box[1]) / radius_ + 1.0;
  if (std::isfinite(w) && std::isfinite(h) && w > 0.0 && h > 0.0 && w * h <= static_cast<double>(max_cells)) {
    x0_ = box[0], y0_ = box[1];
    nx_ = static_cast<long>(w), ny_ = static_cast<long>(h);
    cells_.resize(static_cast<size_t>(nx_ * ny_));
    drop_outside_ = area && area_holds_queries;
  }
  points_.reserve(points.size());
  for (const auto& p : points) push_back(p);
}

long PointGrid::column(double x) const {
  const double c = std::floor((x - x0_) / radius_);
  return std::isfinite(c) ? static_cast<long>(std::clamp(c, -2.0, static_cast<double>(nx_ + 1))) : -2;
}

long PointGrid::row(double y) const {
  const double c = std::floor((y - y0_) / radius_);
  return std::isfinite(c) ? static_cast<long>(std::clamp(c, -2.0, static_cast<double>(ny_ + 1))) : -2;
}

void PointGrid::push_back(const Eigen::Vector2d& p) {
  const int i = static_cast<int>(points_.size());
  points_.push_back(p);
  const long cx = column(p.x()), cy = row(p.y());
  if (cx >= 0 && cx < nx_ && cy >= 0 && cy < ny_)
    cells_[static_cast<size_t>(cy * nx_ + cx)].push_back(i);  // ascending within each cell
  else if (!drop_outside_)
    outside_.push_back(i);
}

void PointGrid::near(const Eigen::Vector2d& x, std::vector<int>& out) const {
  out.clear();
  const double r2 = radius_ * radius_;
  if (size() < linear_below) {
    for (int i = 0; i < size(); ++i)
      if ((points_[i] - x).squaredNorm() <= r2) out.push_back(i);
    return;
  }
  const long cx = column(x.x()), cy = row(x.y());
  if (cx <= 1 && cx >= nx_ - 2 && cy <= 1 && cy >= ny_ - 2) {
    // The 3x3 cells around x are all the cells (a long reach over a small site): every point is a
    // candidate, and a scan in index order needs no sort.
    for (int i = 0; i < size(); ++i)
      if ((points_[i] - x).squaredNorm() <= r2) out.push_back(i);
    return;
  }
  for (long j = std::max(cy - 1, 0L); j <= std::min(cy + 1, ny_ - 1); ++j)
    for (long i = std::max(cx - 1, 0L); i <= std::min(cx + 1, nx_ - 1); ++i)
      for (int k : cells_[static_cast<size_t>(j * nx_ + i)])
        if ((points_[k] - x).squaredNorm() <= r2) out.push_back(k);
  for (int k : outside_)
    if ((points_[k] - x).squaredNorm() <= r2) out.push_back(k);
  std::sort(out.begin(), out.end());
}

}  // namespace waymark::estimation
