#include "core/formation/trace_gradient.hpp"

#include <Eigen/Dense>

#include "core/base/error.hpp"
#include "core/formation/information.hpp"
#include "core/formation/rpmg.hpp"
#include "core/formation/steady_state.hpp"

namespace waymark::formation {

namespace {

// d trace(P_inf) / dY. With P = Q^1/2 U diag(x) U' Q^1/2 (003 eq. 21) and S = (P^-1 + Y)^-1, differentiating
// eq. 20 gives dP = A dP A' - S dY S with A = S P^-1, so d trace P = -trace(S Lambda S dY) where
// Lambda = A' Lambda A + I. In U's basis A is diagonal, d_k = (x_k - 1) / x_k, which solves the Stein equation
// elementwise: the result is -(Q^1/2 U) M (Q^1/2 U)', M_kl = (x_k-1)(x_l-1) (U'QU)_kl / (1 - d_k d_l).
Eigen::MatrixXd trace_sensitivity(const ClosedForm& cf) {
  const Eigen::MatrixXd UQU = cf.QhU.transpose() * cf.QhU;
  const Eigen::ArrayXd& x = cf.x.array();
  const Eigen::ArrayXd xm1 = x - 1.0;
  Eigen::MatrixXd M(UQU.rows(), UQU.cols());
  for (int l = 0; l < M.cols(); ++l)
    for (int k = 0; k < M.rows(); ++k)  // 1 - d_k d_l = (x_k + x_l - 1) / (x_k x_l)
      M(k, l) = xm1[k] * xm1[l] * x[k] * x[l] * UQU(k, l) / (x[k] + x[l] - 1.0);
  return -cf.QhU * M * cf.QhU.transpose();
}

// Adds d trace(G Y_i) / dX for Y_i = H_i' R_i^-1 H_i: d trace = -trace(Z dR_i), Z = R_i^-1 H_i G H_i' R_i^-1,
// with R_i = D + sigma_phi^2 b b' (003 eq. 15) and every block of D and b a function of dp_a = X_j - X_i.
void add_robot_gradient(const Team& team, const RobotMeasurements& t, const Eigen::MatrixXd& G, Eigen::VectorXd& grad) {
  const int M = static_cast<int>(t.j.size());
  const int i = t.i;
  const Robot& r = team.robots[i];
  Eigen::MatrixXd W(2 * M, 2 * M);  // H_i G H_i'
  for (int b = 0; b < M; ++b)
    for (int a = 0; a < M; ++a) {
      const int ja = t.j[a], jb = t.j[b];
      W.block<2, 2>(2 * a, 2 * b) = G.block<2, 2>(2 * ja, 2 * jb) - G.block<2, 2>(2 * ja, 2 * i) -
                                    G.block<2, 2>(2 * i, 2 * jb) + G.block<2, 2>(2 * i, 2 * i);
    }
  Eigen::VectorXd c(2 * M);
  for (int a = 0; a < M; ++a) c.segment<2>(2 * a) = t.c[a];
  // T = R^-1 W with R^-1 = D^-1 - gamma c c'; then Z = T R^-1.
  Eigen::MatrixXd T(2 * M, 2 * M);
  for (int a = 0; a < M; ++a) T.middleRows<2>(2 * a).noalias() = t.D_inv[a] * W.middleRows<2>(2 * a);
  T.noalias() -= t.gamma * c * (c.transpose() * W);
  Eigen::MatrixXd Z(2 * M, 2 * M);
  for (int a = 0; a < M; ++a) Z.middleCols<2>(2 * a).noalias() = T.middleCols<2>(2 * a) * t.D_inv[a];
  Z.noalias() -= t.gamma * (T * c) * c.transpose();
  Eigen::VectorXd bvec(2 * M);
  for (int a = 0; a < M; ++a) bvec.segment<2>(2 * a) = J * t.dp[a];
  const Eigen::VectorXd Zb = Z * bvec;
  const double s_rho2 = r.sigma_rho * r.sigma_rho, s_theta2 = r.sigma_theta * r.sigma_theta;
  const double s_phi2 = r.sigma_phi * r.sigma_phi;
  for (int a = 0; a < M; ++a) {
    const Eigen::Matrix2d Zaa = 0.5 * (Z.block<2, 2>(2 * a, 2 * a) + Z.block<2, 2>(2 * a, 2 * a).transpose());
    const Eigen::Vector2d& dp = t.dp[a];
    const double rho2 = dp.squaredNorm();
    // d/d dp of trace(Zaa D_a), D_a = sigma_rho^2 dp dp' / rho^2 + sigma_theta^2 J dp dp' J', and of
    // sigma_phi^2 b' Z b with b_a = J dp_a.
    const Eigen::Vector2d dtrZR = s_rho2 * (2.0 * Zaa * dp / rho2 - 2.0 * dp.dot(Zaa * dp) * dp / (rho2 * rho2)) +
                                  2.0 * s_theta2 * J.transpose() * Zaa * J * dp +
                                  2.0 * s_phi2 * J.transpose() * Zb.segment<2>(2 * a);
    grad.segment<2>(2 * t.j[a]) -= dtrZR;
    grad.segment<2>(2 * i) += dtrZR;
  }
}

}  // namespace

std::optional<double> trace_objective(const Team& team, const Eigen::VectorXd& X, Eigen::VectorXd* gradient) {
  const std::vector<Edge> edges = rpmg_edges(team, X);
  try {
    require_localizable(team, X, edges);
  } catch (const Error&) {
    return std::nullopt;
  }
  const auto terms = measurement_terms(team, X, edges);
  const ClosedForm cf = closed_form(process_noise_sqrt_blocks(team), information(team, terms));
  if (!cf.valid) return std::nullopt;
  const double trace = cf.trace();
  if (!std::isfinite(trace)) return std::nullopt;
  if (gradient) {
    const Eigen::MatrixXd G = trace_sensitivity(cf);
    gradient->setZero(X.size());
    for (const RobotMeasurements& t : terms) add_robot_gradient(team, t, G, *gradient);
  }
  return trace;
}

}  // namespace waymark::formation
