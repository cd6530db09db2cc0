#include "core/placement/constraints.hpp"

namespace waymark::placement {

Constraints Constraints::of(const project::Project& p) {
  return Constraints{p.bounds, p.mounting.allowed, p.mounting.forbidden, p.mounting.min_spacing};
}

bool Constraints::mountable(const Eigen::Vector2d& l) const {
  if (!(l.x() >= bounds[0] && l.x() <= bounds[2] && l.y() >= bounds[1] && l.y() <= bounds[3])) return false;
  if (!allowed.empty()) {
    bool in = false;
    for (const auto& poly : allowed) in = in || model::contains(poly, l);
    if (!in) return false;
  }
  for (const auto& poly : forbidden)
    if (model::contains(poly, l)) return false;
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
