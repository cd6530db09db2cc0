#include "core/formation/steady_state.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "core/base/error.hpp"
#include "core/formation/information.hpp"
#include "core/formation/rpmg.hpp"

namespace waymark::formation {

std::vector<Eigen::Matrix2d> process_noise_sqrt_blocks(const Team& team) {
  std::vector<Eigen::Matrix2d> out;
  out.reserve(team.robots.size());
  for (const Robot& r : team.robots) out.push_back(process_noise_sqrt_block(r, team.motion));
  return out;
}

Eigen::MatrixXd ClosedForm::P() const {
  Eigen::MatrixXd P = QhU * x.asDiagonal() * QhU.transpose();  // 003 eq. 21
  return 0.5 * (P + P.transpose());
}

double ClosedForm::trace() const { return QhU.colwise().squaredNorm().dot(x); }

ClosedForm closed_form(const std::vector<Eigen::Matrix2d>& Qh, const Eigen::MatrixXd& Y) {
  const int n = static_cast<int>(Y.rows());
  // C = Q^1/2 Y Q^1/2, with Q^1/2 block diagonal.
  Eigen::MatrixXd C(n, n);
  for (int a = 0; a < n / 2; ++a) C.middleRows<2>(2 * a).noalias() = Qh[a] * Y.middleRows<2>(2 * a);
  for (int b = 0; b < n / 2; ++b) C.middleCols<2>(2 * b) = C.middleCols<2>(2 * b) * Qh[b];
  C = 0.5 * (C + C.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  ClosedForm cf;
  if (eig.info() != Eigen::Success) return cf;
  cf.lambda = eig.eigenvalues();
  const double lambda_max = std::max(cf.lambda.maxCoeff(), 0.0);
  cf.valid = std::isfinite(lambda_max) && lambda_max > 0.0 && cf.lambda.minCoeff() > 1e-13 * lambda_max;
  cf.x = (0.25 + cf.lambda.array().max(1e-300).inverse()).sqrt() + 0.5;  // 003 eq. 21
  cf.QhU.resize(n, n);
  const Eigen::MatrixXd& U = eig.eigenvectors();
  for (int a = 0; a < n / 2; ++a) cf.QhU.middleRows<2>(2 * a).noalias() = Qh[a] * U.middleRows<2>(2 * a);
  return cf;
}

Eigen::MatrixXd updated_covariance(const Eigen::MatrixXd& P, const Eigen::MatrixXd& Y) {
  const int n = static_cast<int>(P.rows());
  Eigen::LLT<Eigen::MatrixXd> llt(P);
  if (llt.info() != Eigen::Success)
    throw Error(
        "/formation/robots: the Riccati iteration's covariance (003 eq. 19) lost positive definiteness: the robots' "
        "noise figures (sigma_V, sigma_phi, sigma_rho, sigma_theta, sigma_alpha) are too many orders of magnitude "
        "apart for double precision");
  const Eigen::MatrixXd L = llt.matrixL();
  const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(n, n) + L.transpose() * Y * L;  // >= I: well conditioned
  const Eigen::MatrixXd S = L * M.llt().solve(L.transpose());
  return 0.5 * (S + S.transpose());
}

double riccati_residual(const Eigen::MatrixXd& P, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& Y) {
  return (updated_covariance(P, Y) + Q - P).norm() / P.norm();  // 003 eq. 20
}

RiccatiIteration riccati_iteration(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& Y, const Eigen::MatrixXd& P0,
                                   int max_iterations, double tol) {
  RiccatiIteration it;
  it.P = P0;
  for (it.iterations = 1; it.iterations <= max_iterations; ++it.iterations) {
    Eigen::MatrixXd next = updated_covariance(it.P, Y) + Q;  // 003 eq. 19
    const double step = (next - it.P).norm();
    it.P = std::move(next);
    if (step <= tol * it.P.norm()) {
      it.converged = true;
      break;
    }
  }
  return it;
}

SteadyState steady_state(const Team& team) { return steady_state(team, team.stacked_positions()); }

SteadyState steady_state(const Team& team, const Eigen::VectorXd& X) {
  validate(team);
  SteadyState out;
  out.edges = rpmg_edges(team, X);
  require_localizable(team, X, out.edges);
  const Eigen::MatrixXd Y = information(team, X, out.edges);
  const Eigen::MatrixXd Q = process_noise(team);
  const ClosedForm cf = closed_form(process_noise_sqrt_blocks(team), Y);
  constexpr double accepted_residual = 1e-9;
  if (cf.valid) {
    out.P_inf = cf.P();
    if (out.P_inf.allFinite() && riccati_residual(out.P_inf, Q, Y) <= accepted_residual) {
      out.trace = out.P_inf.trace();
      return out;
    }
  }
  // Fallback: eq. 19 from the closed form where it is usable (it is then close), else from Q.
  const bool warm = cf.valid && out.P_inf.allFinite();
  const RiccatiIteration it = riccati_iteration(Q, Y, warm ? out.P_inf : Q);
  if (!it.converged || !it.P.allFinite() || riccati_residual(it.P, Q, Y) > 1e3 * accepted_residual)
    throw Error(
        "the steady-state covariance did not converge: the team is barely observable "
        "(check sigma_alpha, the sensor noises and the RPMG)");
  out.P_inf = it.P;
  out.trace = out.P_inf.trace();
  out.by_iteration = true;
  return out;
}

}  // namespace waymark::formation
