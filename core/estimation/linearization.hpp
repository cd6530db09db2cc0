#pragma once
// Everything the a-priori recursions need about one trajectory, computed once: the Jacobians at the
// desired states, the finite-horizon LQR gains, d_max along the path, and the noise models.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/model/occluders.hpp"
#include "core/model/region.hpp"
#include "core/model/robot_profile.hpp"
#include "core/model/sensor.hpp"
#include "core/model/trajectory.hpp"

namespace waymark::estimation {

using Matrix32 = Eigen::Matrix<double, 3, 2>;
using Matrix23 = Eigen::Matrix<double, 2, 3>;

struct Linearization {
  model::RobotProfile profile;
  model::SensorType sensor = model::SensorType::range_bearing;
  double c = 0.0;                  // c(p_min)
  std::vector<model::State> x;     // x*_0..x*_T
  std::vector<model::Control> u;   // u*_t, t = 1..T (u[0] unused)
  std::vector<Eigen::Matrix3d> A;  // index t = 1..T (0 unused)
  std::vector<Matrix32> B;         // = V_t
  std::vector<Matrix23> L;         // LQR gains
  // Per step, what every run of the recursions needs unchanged: A + B L and B Q B' (by lqr_gains).
  std::vector<Eigen::Matrix3d> ABL, BQB;
  std::vector<double> d_max;       // d_max(x*_t), t = 0..T
  Eigen::Matrix2d Q;
  Eigen::Matrix3d Sigma0;
  // (cos, sin) of x*_t's heading, t = 0..T: a camera's rows rotate by it at every observation of every trial.
  std::vector<Eigen::Vector2d> heading;
  // A lane of a free-navigation area (docs/model.md, Free navigation): its area (a drawn route: -1), and its
  // entry covariance Sigma0 = entry_scale diag(entry_sd)^2, within which the filter covariance must stay.
  int area = -1;
  bool turn = false;  // one of its turns at a crossing (docs/model.md, Free navigation, Turns), not a lane
  Eigen::Vector3d entry_sd = Eigen::Vector3d::Ones();
  double entry_scale = 0.0;
  double dz = 0.0;      // height above the sensor of a landmark without its own (0: planar)
  model::Annulus view;  // the field of view of such a landmark
  // Walls and racks that block the view (docs/model.md, Line of sight); null: nothing does.
  std::shared_ptr<const model::Occluders> occluders;
  model::Annulus view_at(double landmark_dz) const { return model::field_of_view(sensor, profile, landmark_dz); }
  int T() const { return static_cast<int>(x.size()) - 1; }
};

// Finite-horizon LQR, backward (docs/model.md): P_T = C; L_t = -(B'PB + D)^-1 B'PA; P_{t-1} = C + A'P(A + BL).
// Then ABL and BQB from the gains and Q.
void lqr_gains(Linearization& lin);

// `dz`: the height above the sensor of landmarks without their own (docs/model.md, Hardware sensors).
Linearization linearize(const model::Trajectory& traj, const model::RobotProfile& profile, model::SensorType sensor,
                        double p_min, const std::vector<model::Region>& regions, double global_d_max, double dz = 0.0);

}  // namespace waymark::estimation
