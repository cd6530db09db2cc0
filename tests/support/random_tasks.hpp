#pragma once
// 001 V-A's protocol: trajectories through random goal points in a 15 m x 15 m area, with random landmarks.
#include <random>
#include <vector>

#include "core/estimation/linearization.hpp"
#include "core/model/trajectory.hpp"

namespace waymark::test_support {

inline model::TrajectorySpec random_spec(std::mt19937_64& rng, double length_m) {
  std::uniform_real_distribution<double> u(0.5, 14.5);
  model::TrajectorySpec spec;
  spec.name = "random";
  double len = 0.0;
  spec.waypoints.push_back({model::Point(u(rng), u(rng)), 0.0});
  while (len < length_m) {
    model::Point p(u(rng), u(rng));
    const double d = (p - spec.waypoints.back().p).norm();
    if (d < 1.0) continue;
    if (len + d > length_m) p = spec.waypoints.back().p + (p - spec.waypoints.back().p) * ((length_m - len) / d);
    if ((p - spec.waypoints.back().p).norm() < 0.1) break;
    len += (p - spec.waypoints.back().p).norm();
    spec.waypoints.push_back({p, 0.0});
  }
  return spec;
}

inline std::vector<Eigen::Vector2d> random_landmarks(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 15.0);
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) out.emplace_back(u(rng), u(rng));
  return out;
}

inline estimation::Linearization random_linearization(std::mt19937_64& rng, double length_m,
                                                      model::SensorType sensor = model::SensorType::range_bearing) {
  const auto profile = model::reference_profile();
  const auto traj = model::generate_trajectory(random_spec(rng, length_m), profile);
  return estimation::linearize(traj, profile, sensor, 0.99, {}, 0.5);
}

}  // namespace waymark::test_support
