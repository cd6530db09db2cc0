#include "core/formation/information.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace waymark::formation {

namespace {}  // namespace

Eigen::Matrix2d process_noise_block(const Robot& r, const Motion& m) {
  const Eigen::Matrix2d C = rotation(m.phi_o);
  const Eigen::Vector2d d(m.dt * m.dt * r.sigma_V * r.sigma_V,
                          m.dt * m.dt * m.V_o * m.V_o * r.sigma_phi * r.sigma_phi);  // 003 eq. 4
  return C * d.asDiagonal() * C.transpose();
}

Eigen::Matrix2d process_noise_sqrt_block(const Robot& r, const Motion& m) {
  const Eigen::Matrix2d C = rotation(m.phi_o);
  const Eigen::Vector2d d(m.dt * r.sigma_V, m.dt * m.V_o * r.sigma_phi);
  return C * d.asDiagonal() * C.transpose();
}

Eigen::MatrixXd process_noise(const Team& team) {
  const int n = team.size();
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  for (int i = 0; i < n; ++i) Q.block<2, 2>(2 * i, 2 * i) = process_noise_block(team.robots[i], team.motion);  // eq. 5
  return Q;
}

std::vector<RobotMeasurements> measurement_terms(const Team& team, const Eigen::VectorXd& X,
                                                 const std::vector<Edge>& edges) {
  std::vector<RobotMeasurements> out;
  for (size_t e = 0; e < edges.size();) {
    RobotMeasurements t;
    t.i = edges[e].i;
    const Robot& r = team.robots[t.i];
    const double s_rho2 = r.sigma_rho * r.sigma_rho, s_theta2 = r.sigma_theta * r.sigma_theta;
    for (; e < edges.size() && edges[e].i == t.i; ++e) {
      const int j = edges[e].j;
      const Eigen::Vector2d dp = X.segment<2>(2 * j) - X.segment<2>(2 * t.i);
      const double rho = dp.norm();
      const Eigen::Vector2d u = dp / rho, v = J * u;
      // 003 eq. 15, one diagonal block without its sigma_phi term:
      // sigma_rho^2 (I - J dp dp' J' / rho^2) + sigma_theta^2 J dp dp' J' = sigma_rho^2 u u' + rho^2 sigma_theta^2 v
      // v'. u, v are its orthonormal eigenvectors, so its inverse needs no solve.
      t.j.push_back(j);
      t.dp.push_back(dp);
      t.D_inv.push_back(u * u.transpose() / s_rho2 + v * v.transpose() / (rho * rho * s_theta2));
      t.c.push_back(v / (rho * s_theta2));  // D_a^-1 (J dp_a)
    }
    // b' D^-1 b = sum_a rho_a^2 / (rho_a^2 sigma_theta^2) = M / sigma_theta^2.
    const double s_phi2 = r.sigma_phi * r.sigma_phi;
    t.gamma = s_phi2 / (1.0 + s_phi2 * static_cast<double>(t.j.size()) / s_theta2);
    out.push_back(std::move(t));
  }
  return out;
}

Eigen::MatrixXd information(const Team& team, const std::vector<RobotMeasurements>& terms) {
  const int n = team.size();
  Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  Eigen::VectorXd g(2 * n);
  for (const RobotMeasurements& t : terms) {
    // H_o_i' D^-1 H_o_i: each block row of H_o_i is -I at i and I at j (003 eq. 8).
    g.setZero();
    const int i = t.i;
    for (size_t a = 0; a < t.j.size(); ++a) {
      const int j = t.j[a];
      const Eigen::Matrix2d& W = t.D_inv[a];
      Y.block<2, 2>(2 * i, 2 * i) += W;
      Y.block<2, 2>(2 * j, 2 * j) += W;
      Y.block<2, 2>(2 * i, 2 * j) -= W;
      Y.block<2, 2>(2 * j, 2 * i) -= W;
      g.segment<2>(2 * j) += t.c[a];
      g.segment<2>(2 * i) -= t.c[a];
    }
    // R_o_i^-1 = D^-1 - gamma c c' (Sherman-Morrison on 003 eq. 15), so H' R^-1 H = H' D^-1 H - gamma g g'.
    Y.noalias() -= t.gamma * g * g.transpose();
  }
  for (int l = 0; l < n; ++l)
    if (const auto& s = team.robots[l].sigma_alpha)
      Y.block<2, 2>(2 * l, 2 * l) += Eigen::Matrix2d::Identity() / (*s * *s);  // 003 eq. 16-17, R_a = sigma_alpha^2 I
  return 0.5 * (Y + Y.transpose());
}

Eigen::MatrixXd information(const Team& team, const Eigen::VectorXd& X, const std::vector<Edge>& edges) {
  return information(team, measurement_terms(team, X, edges));
}

Eigen::MatrixXd relative_covariance(const Team& team, const Eigen::VectorXd& X, int i,
                                    const std::vector<int>& measured) {
  const Robot& r = team.robots[i];
  const int M = static_cast<int>(measured.size());
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2 * M, M);  // B_o_i = Diag(J dp_o_ij)
  Eigen::VectorXd inv_rho2(M);
  for (int a = 0; a < M; ++a) {
    const Eigen::Vector2d dp = X.segment<2>(2 * measured[a]) - X.segment<2>(2 * i);
    B.block<2, 1>(2 * a, a) = J * dp;
    inv_rho2[a] = 1.0 / dp.squaredNorm();
  }
  const double s_rho2 = r.sigma_rho * r.sigma_rho;
  // 003 eq. 15
  return s_rho2 * Eigen::MatrixXd::Identity(2 * M, 2 * M) - B * (s_rho2 * inv_rho2).asDiagonal() * B.transpose() +
         r.sigma_theta * r.sigma_theta * B * B.transpose() +
         r.sigma_phi * r.sigma_phi * B * Eigen::MatrixXd::Ones(M, M) * B.transpose();
}

Eigen::MatrixXd relative_measurement_matrix(int n, int i, const std::vector<int>& measured) {
  const int M = static_cast<int>(measured.size());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2 * M, 2 * n);
  for (int a = 0; a < M; ++a) {  // 003 eq. 8: block row [0 .. -I (i) .. I (j) .. 0]
    H.block<2, 2>(2 * a, 2 * i) = -Eigen::Matrix2d::Identity();
    H.block<2, 2>(2 * a, 2 * measured[a]) = Eigen::Matrix2d::Identity();
  }
  return H;
}

}  // namespace waymark::formation
