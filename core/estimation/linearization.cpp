#include "core/estimation/linearization.hpp"

#include <Eigen/Cholesky>

#include "core/estimation/deviation.hpp"
#include "core/model/motion.hpp"

namespace waymark::estimation {

void lqr_gains(Linearization& lin) {
  const int T = lin.T();
  const Eigen::Matrix3d C = lin.profile.C();
  const Eigen::Matrix2d D = lin.profile.D();
  lin.L.assign(T + 1, Matrix23::Zero());
  Eigen::Matrix3d P = C;
  for (int t = T; t >= 1; --t) {
    const auto& A = lin.A[t];
    const auto& B = lin.B[t];
    const Eigen::Matrix2d G = B.transpose() * P * B + D;
    lin.L[t] = -G.ldlt().solve(B.transpose() * P * A);
    P = C + A.transpose() * P * (A + B * lin.L[t]);
    P = 0.5 * (P + P.transpose()).eval();
  }
  lin.ABL.assign(T + 1, Eigen::Matrix3d::Identity());
  lin.BQB.assign(T + 1, Eigen::Matrix3d::Zero());
  for (int t = 1; t <= T; ++t) {
    lin.ABL[t] = lin.A[t] + lin.B[t] * lin.L[t];
    lin.BQB[t] = lin.B[t] * lin.Q * lin.B[t].transpose();
  }
}

Linearization linearize(const model::Trajectory& traj, const model::RobotProfile& profile, model::SensorType sensor,
                        double p_min, const std::vector<model::Region>& regions, double global_d_max, double dz) {
  Linearization lin;
  lin.profile = profile;
  lin.sensor = sensor;
  lin.dz = dz;
  lin.view = lin.view_at(dz);
  lin.c = confidence_scale(p_min);
  lin.x = traj.x;
  lin.heading.reserve(lin.x.size());
  for (const auto& q : lin.x) lin.heading.emplace_back(std::cos(q[2]), std::sin(q[2]));
  lin.u = traj.u;
  const int T = lin.T();
  lin.A.assign(T + 1, Eigen::Matrix3d::Identity());
  lin.B.assign(T + 1, Matrix32::Zero());
  for (int t = 1; t <= T; ++t) {
    lin.A[t] = model::motion_jacobian_state(traj.x[t - 1], traj.u[t], profile.dt);
    lin.B[t] = model::motion_jacobian_control(traj.x[t - 1], profile.dt);
  }
  lin.d_max.resize(T + 1);
  for (int t = 0; t <= T; ++t) lin.d_max[t] = model::d_max_at(traj.x[t].head<2>(), regions, global_d_max);
  lin.Q = profile.Q();
  lin.Sigma0 = profile.Sigma0();
  lqr_gains(lin);  // after Q: it also gives BQB
  return lin;
}

}  // namespace waymark::estimation
