#include "core/placement/trajectory_index.hpp"

#include <algorithm>
#include <cmath>

namespace waymark::placement {
namespace {
// About this many cells per trajectory box side: few boxes per cell, few cells per box.
constexpr int max_cells_per_side = 512;
}  // namespace

TrajectoryIndex::TrajectoryIndex(std::span<const Eigen::Vector4d> boxes) : boxes_(boxes.begin(), boxes.end()) {
  if (boxes_.empty()) return;
  Eigen::Vector4d all = boxes_.front();
  double side = 0.0;
  for (const auto& b : boxes_) {
    all << std::min(all[0], b[0]), std::min(all[1], b[1]), std::max(all[2], b[2]), std::max(all[3], b[3]);
    side += std::max(b[2] - b[0], b[3] - b[1]);
  }
  origin_ = all.head<2>();
  const double extent = std::max({all[2] - all[0], all[3] - all[1], 1e-6});
  cell_ = std::max(side / static_cast<double>(boxes_.size()), extent / max_cells_per_side);
  nx_ = static_cast<int>(std::floor((all[2] - all[0]) / cell_)) + 1;
  ny_ = static_cast<int>(std::floor((all[3] - all[1]) / cell_)) + 1;
  cells_.assign(static_cast<size_t>(nx_) * ny_, {});
  for (int i = 0; i < static_cast<int>(boxes_.size()); ++i) {
    const auto& b = boxes_[i];
    const int x0 = static_cast<int>(std::floor((b[0] - origin_.x()) / cell_));
    const int y0 = static_cast<int>(std::floor((b[1] - origin_.y()) / cell_));
    const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((b[2] - origin_.x()) / cell_)));
    const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((b[3] - origin_.y()) / cell_)));
    for (int y = std::max(y0, 0); y <= y1; ++y)
      for (int x = std::max(x0, 0); x <= x1; ++x) cells_[static_cast<size_t>(y) * nx_ + x].push_back(i);
  }
}

void TrajectoryIndex::near(const Eigen::Vector2d& p, std::vector<int>& out) const {
  if (cells_.empty()) return;
  const double fx = std::floor((p.x() - origin_.x()) / cell_), fy = std::floor((p.y() - origin_.y()) / cell_);
  if (!(fx >= 0 && fy >= 0 && fx < nx_ && fy < ny_)) return;
  for (int i : cells_[static_cast<size_t>(fy) * nx_ + static_cast<size_t>(fx)]) {
    const auto& b = boxes_[i];
    if (p.x() >= b[0] && p.y() >= b[1] && p.x() <= b[2] && p.y() <= b[3]) out.push_back(i);
  }
}

}  // namespace waymark::placement
