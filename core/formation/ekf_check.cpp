#include "core/formation/ekf_check.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/base/error.hpp"
#include "core/formation/information.hpp"
#include "core/formation/steady_state.hpp"
#include "core/model/angles.hpp"

namespace waymark::formation {

namespace {

// One step's measurements in the world frame: robot i's range and bearing z_ij, taken in its true
// frame (heading phi_o) and turned into the world by its own orientation estimate phi_hat_i, set
// against the estimates. In the world frame they have the steady state's form (003 eq. 7-8 with
// H_i = (I (x) C') H_o_i and R_i = (I (x) C') R_o_i (I (x) C), so H_i' R_i^-1 = H_o_i' R_o_i^-1 (I (x) C')),
// and the update needs only the information of 003 eq. 17, never a matrix of all the measurements.
struct Innovation {
  std::vector<Eigen::Vector2d> relative;  // C(phi_hat_i) z_ij - (X_hat_j - X_hat_i), per edge
  std::vector<Eigen::Vector2d> absolute;  // z_l - X_hat_l, per robot with an absolute sensor
};

Innovation measure(const Team& team, const std::vector<Edge>& edges, const Eigen::VectorXd& X,
                   const Eigen::VectorXd& X_hat, const Eigen::VectorXd& phi_hat, std::mt19937_64& rng) {
  std::normal_distribution<double> N01(0.0, 1.0);
  Innovation out;
  for (const Edge& e : edges) {
    const Robot& r = team.robots[e.i];
    const Eigen::Vector2d dp = X.segment<2>(2 * e.j) - X.segment<2>(2 * e.i);
    const double rho = dp.norm() + r.sigma_rho * N01(rng);
    const double theta = model::wrap_angle(std::atan2(dp.y(), dp.x()) - team.motion.phi_o) + r.sigma_theta * N01(rng);
    const Eigen::Vector2d z(rho * std::cos(theta), rho * std::sin(theta));
    const Eigen::Vector2d dp_hat = X_hat.segment<2>(2 * e.j) - X_hat.segment<2>(2 * e.i);
    out.relative.push_back(rotation(phi_hat[e.i]) * z - dp_hat);  // 003 eq. 7 with the estimates
  }
  for (int l = 0; l < team.size(); ++l)
    if (const auto& sa = team.robots[l].sigma_alpha) {
      const Eigen::Vector2d z = X.segment<2>(2 * l) + *sa * Eigen::Vector2d(N01(rng), N01(rng));
      out.absolute.push_back(z - X_hat.segment<2>(2 * l));
    }
  return out;
}

// H' R^-1 (z - z_hat): per robot R_o_i^-1 = D^-1 - gamma c c' (Sherman-Morrison on 003 eq. 15), then
// H_o_i' puts -w at i and +w at j (003 eq. 8); R_a^-1 = I / sigma_alpha^2 (003 eq. 16).
Eigen::VectorXd weighted_innovation(const Team& team, const std::vector<RobotMeasurements>& terms,
                                    const Innovation& in) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * team.size());
  size_t e = 0;
  for (const RobotMeasurements& t : terms) {
    double ctr = 0.0;
    for (size_t a = 0; a < t.j.size(); ++a) ctr += t.c[a].dot(in.relative[e + a]);
    for (size_t a = 0; a < t.j.size(); ++a) {
      const Eigen::Vector2d w = t.D_inv[a] * in.relative[e + a] - t.gamma * ctr * t.c[a];
      g.segment<2>(2 * t.j[a]) += w;
      g.segment<2>(2 * t.i) -= w;
    }
    e += t.j.size();
  }
  size_t k = 0;
  for (int l = 0; l < team.size(); ++l)
    if (const auto& sa = team.robots[l].sigma_alpha) g.segment<2>(2 * l) += in.absolute[k++] / (*sa * *sa);
  return g;
}

}  // namespace

double ekf_check_work(int robots, int steps) {
  const double n2 = 2.0 * robots;
  return static_cast<double>(steps) * 2.0 * n2 * n2 * n2;  // two 2N x 2N inversions per step
}

void check_ekf_work(int robots, const EkfCheckOptions& options) {
  if (const double work = ekf_check_work(robots, options.steps); work > max_ekf_check_work) {
    char buf[320];
    std::snprintf(
        buf, sizeof buf,
        "/formation/ekf: the EKF check of %d robots over %d steps is about %.2g operations, more than the %.2g it may "
        "take (about a minute): lower formation.ekf.steps to %d or check a smaller team",
        robots, options.steps, work, max_ekf_check_work,
        std::max(2, static_cast<int>(max_ekf_check_work / ekf_check_work(robots, 1))));
    throw Error(buf);
  }
}

EkfCheck ekf_check(const Team& team, const EkfCheckOptions& options, const base::CancelToken* cancel) {
  if (options.steps < 2) throw Error("the EKF check needs at least 2 steps");
  if (!(options.sigma_0 > 0.0)) throw Error("the EKF check needs a positive initial standard deviation");
  check_ekf_work(team.size(), options);
  const SteadyState ss = steady_state(team);  // validates and names unlocalizable robots
  const int n = team.size();
  const Motion& m = team.motion;
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> N01(0.0, 1.0);

  Eigen::VectorXd X = team.stacked_positions();
  Eigen::VectorXd X_hat = X;
  for (int k = 0; k < 2 * n; ++k) X_hat[k] += options.sigma_0 * N01(rng);
  Eigen::MatrixXd P = options.sigma_0 * options.sigma_0 * Eigen::MatrixXd::Identity(2 * n, 2 * n);
  const Eigen::Vector2d heading(std::cos(m.phi_o), std::sin(m.phi_o));

  EkfCheck out;
  out.trace_P_inf = ss.trace;
  Eigen::VectorXd phi_hat(n);
  for (int k = 0; k < options.steps; ++k) {
    if (k % 64 == 0) base::check(cancel);
    // Each robot's orientation estimate, from its absolute orientation sensor (003 III).
    for (int i = 0; i < n; ++i) phi_hat[i] = m.phi_o + team.robots[i].sigma_phi * N01(rng);

    // Update (003 eq. 18) in information form: P+ = (P^-1 + Y(X_hat))^-1 with Y of 003 eq. 17 at the
    // estimates, X_hat+ = X_hat + P+ H' R^-1 (z - z_hat). The measurement noise is set at the estimates too.
    const auto terms = measurement_terms(team, X_hat, ss.edges);
    const Innovation innovation = measure(team, ss.edges, X, X_hat, phi_hat, rng);
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2 * n, 2 * n);
    const Eigen::MatrixXd Y_post = P.llt().solve(I) + information(team, terms);
    P = Y_post.llt().solve(I);
    X_hat += P * weighted_innovation(team, terms, innovation);

    // Propagation (003 eq. 1-3): the truth moves at V_o along phi_o; the filter integrates the measured
    // velocity along its orientation estimate and adds G W G' at those values (003 eq. 4 before its approximation).
    for (int i = 0; i < n; ++i) {
      const Robot& r = team.robots[i];
      const double V_m = m.V_o + r.sigma_V * N01(rng);
      X.segment<2>(2 * i) += m.V_o * m.dt * heading;
      X_hat.segment<2>(2 * i) += V_m * m.dt * Eigen::Vector2d(std::cos(phi_hat[i]), std::sin(phi_hat[i]));
      const Eigen::Matrix2d C = rotation(phi_hat[i]);
      const Eigen::Vector2d d(m.dt * m.dt * r.sigma_V * r.sigma_V, m.dt * m.dt * V_m * V_m * r.sigma_phi * r.sigma_phi);
      P.block<2, 2>(2 * i, 2 * i) += C * d.asDiagonal() * C.transpose();
    }
    P = 0.5 * (P + P.transpose());
    out.trace_P.push_back(P.trace());
    out.squared_error.push_back((X_hat - X).squaredNorm());
  }
  const int from = options.steps / 2;
  double sum_t = 0.0, sum_e = 0.0;
  for (int k = from; k < options.steps; ++k) sum_t += out.trace_P[k], sum_e += out.squared_error[k];
  out.settled_trace = sum_t / (options.steps - from);
  out.settled_squared_error = sum_e / (options.steps - from);
  out.relative_difference = out.settled_trace / out.trace_P_inf - 1.0;
  return out;
}

}  // namespace waymark::formation
