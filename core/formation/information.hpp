#pragma once
#include <cmath>
// The constant coefficients of 003's Riccati recursion: Q_o (eq. 4-5) and the information of one update
// step, Y = H_o' R_o^-1 H_o (eq. 17), with the orientation error correlating each robot's measurements.
#include <Eigen/Core>
#include <vector>

#include "core/formation/team.hpp"

namespace waymark::formation {

// J, the rotation by 90 degrees (003 eq. 8).
inline const Eigen::Matrix2d J = (Eigen::Matrix2d() << 0.0, -1.0, 1.0, 0.0).finished();

// C(phi), the rotation by phi (003 eq. 4).
inline Eigen::Matrix2d rotation(double phi) {
  Eigen::Matrix2d C;
  C << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  return C;
}

// 003 eq. 4: Q_i_o = C(phi_o) diag(dt^2 sigma_V^2, dt^2 V_o^2 sigma_phi^2) C(phi_o)'.
Eigen::Matrix2d process_noise_block(const Robot& r, const Motion& m);
// Its symmetric square root C(phi_o) diag(dt sigma_V, dt V_o sigma_phi) C(phi_o)'.
Eigen::Matrix2d process_noise_sqrt_block(const Robot& r, const Motion& m);
Eigen::MatrixXd process_noise(const Team& team);  // 003 eq. 5, 2N x 2N

// The measurements robot i records in one step, in the form R_o_i = D + sigma_phi_i^2 b b'
// (003 eq. 15 with B_o_i 1 1' B_o_i' = b b', b = stacked J dp_ij; D = blockdiag of the range-bearing terms).
struct RobotMeasurements {
  int i = 0;
  std::vector<int> j;                  // the robots i measures
  std::vector<Eigen::Vector2d> dp;     // dp_o_ij = X_j - X_i
  std::vector<Eigen::Matrix2d> D_inv;  // inverse of each 2x2 block of D, from its eigenbasis
  std::vector<Eigen::Vector2d> c;      // D^-1 b, per block
  double gamma = 0.0;                  // sigma_phi^2 / (1 + sigma_phi^2 b' D^-1 b) (Sherman-Morrison)
};
std::vector<RobotMeasurements> measurement_terms(const Team& team, const Eigen::VectorXd& X,
                                                 const std::vector<Edge>& edges);

// 003 eq. 17: Y = sum_i H_o_i' R_o_i^-1 H_o_i + sum_l H_a_l' R_a_l^-1 H_a_l, 2N x 2N.
Eigen::MatrixXd information(const Team& team, const Eigen::VectorXd& X, const std::vector<Edge>& edges);
Eigen::MatrixXd information(const Team& team, const std::vector<RobotMeasurements>& terms);

// The dense forms, as the paper writes them (tests check `information` against them).
Eigen::MatrixXd relative_covariance(const Team& team, const Eigen::VectorXd& X, int i,
                                    const std::vector<int>& measured);                        // R_o_i, 003 eq. 15
Eigen::MatrixXd relative_measurement_matrix(int n, int i, const std::vector<int>& measured);  // H_o_i, 003 eq. 8/14

}  // namespace waymark::formation
