#pragma once
// One landmark's plain-rule clearance (sight_clearance) from every desired state near it, computed once and
// read by every recursion that observes the landmark: placement tries thousands of changes to a landmark
// set, and each one's steps would otherwise repeat the same sight tests with an ellipse only slightly
// changed. With the clearance, the exact hull test runs only where the ellipse's major semi-axis reaches it.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "core/estimation/linearization.hpp"
#include "core/estimation/point_grid.hpp"

namespace waymark::estimation {

class LandmarkSight {
 public:
  LandmarkSight() = default;
  // The landmark at (l, l_z above the floor) from the desired states of `lin` that `steps` (a PointGrid of
  // them) holds within its radius of l; clearances capped at `cap`.
  LandmarkSight(const Linearization& lin, const PointGrid& steps, const Eigen::Vector2d& l, double l_z, double cap);
  // The clearance from x*_t, rounded down to a float; NaN where t is not near (the exact test decides).
  float at(int t) const;

 private:
  // The near steps come in runs (each pass of a route by the landmark): run k covers the steps
  // [first_[k], first_[k] + length) at clearance_[offset_[k]...].
  std::vector<int> first_, last_, offset_;
  std::vector<float> clearance_;
};

}  // namespace waymark::estimation
