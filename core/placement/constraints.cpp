#include "core/placement/constraints.hpp"

#include <algorithm>

namespace waymark::placement {

Constraints Constraints::of(const project::Project& p) {
  Constraints c{p.bounds, p.mounting.allowed, p.mounting.forbidden, p.mounting.min_spacing, {}, {}, 0.0};
  for (const auto& poly : c.forbidden) {
    Eigen::Vector4d box(1e300, 1e300, -1e300, -1e300);
    for (const auto& q : poly)
      box << std::min(box[0], q.x()), std::min(box[1], q.y()), std::max(box[2], q.x()), std::max(box[3], q.y());
    c.forbidden_boxes.push_back(box);
  }
  return c;
}

bool Constraints::mountable(const Eigen::Vector2d& l) const {
  if (!(l.x() >= bounds[0] && l.x() <= bounds[2] && l.y() >= bounds[1] && l.y() <= bounds[3])) return false;
  if (!allowed.empty()) {
    bool in = false;
    for (const auto& poly : allowed) in = in || model::contains(poly, l);
    if (!in) return false;
  }
  for (size_t i = 0; i < forbidden.size(); ++i) {
    if (i < forbidden_boxes.size()) {
      const auto& b = forbidden_boxes[i];
      if (l.x() < b[0] || l.x() > b[2] || l.y() < b[1] || l.y() > b[3]) continue;
    }
    if (model::contains(forbidden[i], l)) return false;
  }
  if (path_clearance > 0.0) {
    thread_local std::vector<int> near;
    path.near(l, near);
    if (!near.empty()) return false;
  }
  return true;
}

bool Constraints::admissible(const Eigen::Vector2d& l, std::span<const Eigen::Vector2d> others) const {
  if (!mountable(l)) return false;
  // Two landmarks at one spot are one landmark: never stack them even with no spacing asked.
  const double spacing = std::max(min_spacing, 1e-3);
  for (const auto& o : others)
    if ((o - l).squaredNorm() < spacing * spacing) return false;
  return true;
}

}  // namespace waymark::placement
