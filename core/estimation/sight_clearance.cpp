#include "core/estimation/sight_clearance.hpp"

#include <algorithm>

#include "core/estimation/sight.hpp"

namespace waymark::estimation {

LandmarkSight::LandmarkSight(const Linearization& lin, const PointGrid& steps, const Eigen::Vector2d& l, double l_z,
                             double cap) {
  if (!lin.occluders || lin.occluders->empty()) return;
  std::vector<int> near;
  steps.near(l, near);
  clearance_.reserve(near.size());
  for (size_t i = 0; i < near.size(); ++i) {
    const int t = near[i];
    if (i == 0 || t != near[i - 1] + 1) {
      first_.push_back(t);
      last_.push_back(t);
      offset_.push_back(static_cast<int>(clearance_.size()));
    }
    last_.back() = t;
    clearance_.push_back(clearance_as_float(
        sight_clearance(*lin.occluders, lin.x[t].head<2>(), lin.profile.sensor_height, l, l_z, cap)));
  }
}

float LandmarkSight::at(int t) const {
  for (size_t k = 0; k < first_.size(); ++k)
    if (t <= last_[k]) {
      if (t < first_[k]) break;
      return clearance_[static_cast<size_t>(offset_[k] + t - first_[k])];
    }
  return std::numeric_limits<float>::quiet_NaN();
}

}  // namespace waymark::estimation
