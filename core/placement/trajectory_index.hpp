#pragma once
// Which trajectories a landmark at a point can change: those whose steps' box, grown by the field of view,
// holds it (TrajectoryEvaluator::reaches). A free-navigation area has thousands of lanes and turns, each near
// few of the landmarks, so a trial asks only these instead of every trajectory.
#include <Eigen/Core>
#include <span>
#include <vector>

namespace waymark::placement {

class TrajectoryIndex {
 public:
  TrajectoryIndex() = default;
  // boxes: per trajectory (x0, y0, x1, y1).
  explicit TrajectoryIndex(std::span<const Eigen::Vector4d> boxes);
  // Appends the trajectories whose box holds p, ascending.
  void near(const Eigen::Vector2d& p, std::vector<int>& out) const;

 private:
  std::vector<Eigen::Vector4d> boxes_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;  // row-major, each ascending
};

}  // namespace waymark::placement
