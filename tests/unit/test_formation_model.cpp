// 003's model: Y against the paper's dense H_o' R_o^-1 H_o, the closed form (eq. 21) against the Riccati
// iteration (eq. 19), the analytic gradient against finite differences, and trace growth when spread.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>

#include "core/base/error.hpp"
#include "core/formation/formation_json.hpp"
#include "core/formation/information.hpp"
#include "core/formation/rpmg.hpp"
#include "core/formation/steady_state.hpp"
#include "core/formation/trace_gradient.hpp"
#include "core/project/project_file.hpp"
#include "support/examples.hpp"

using namespace waymark;
using namespace waymark::formation;

namespace {

Team random_team(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Team t;
  const int n = 2 + static_cast<int>(u(rng) * 6);  // 2..7
  t.motion = {0.2 + 1.5 * u(rng), 3.0 * u(rng) - 1.5, 0.05 + 0.2 * u(rng)};
  t.d_min = 0.5;
  while (t.size() < n) {
    Robot r;
    r.id = "r" + std::to_string(t.size() + 1);
    r.position = {4.0 * u(rng), 4.0 * u(rng)};
    bool apart = true;
    for (const Robot& o : t.robots) apart = apart && (o.position - r.position).norm() > 0.5;
    if (!apart) continue;
    r.sigma_V = 0.01 + 0.1 * u(rng);
    r.sigma_phi = 0.01 + 0.07 * u(rng);
    r.sigma_rho = 0.02 + 0.1 * u(rng);
    r.sigma_theta = 0.02 + 0.1 * u(rng);
    if (t.robots.empty() || u(rng) < 0.2) r.sigma_alpha = 0.1 + 0.5 * u(rng);
    t.robots.push_back(r);
  }
  // A random graph that reaches every robot: a random spanning tree (random direction) plus random edges.
  t.rpmg.preset = GraphPreset::free;
  for (int j = 1; j < n; ++j) {
    const int i = static_cast<int>(u(rng) * j);
    t.rpmg.edges.push_back(u(rng) < 0.5 ? Edge{i, j} : Edge{j, i});
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && u(rng) < 0.3 &&
          std::find(t.rpmg.edges.begin(), t.rpmg.edges.end(), Edge{i, j}) == t.rpmg.edges.end())
        t.rpmg.edges.push_back({i, j});
  return t;
}

}  // namespace

TEST(FormationModel, InformationMatchesDenseForm) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const Team t = random_team(rng);
    const Eigen::VectorXd X = t.stacked_positions();
    const auto edges = rpmg_edges(t, X);
    Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(2 * t.size(), 2 * t.size());
    for (int i = 0; i < t.size(); ++i) {
      std::vector<int> measured;
      for (const Edge& e : edges)
        if (e.i == i) measured.push_back(e.j);
      if (measured.empty()) continue;
      const Eigen::MatrixXd H = relative_measurement_matrix(t.size(), i, measured);  // 003 eq. 14
      const Eigen::MatrixXd R = relative_covariance(t, X, i, measured);              // 003 eq. 15
      Y += H.transpose() * R.ldlt().solve(H);
    }
    for (int l = 0; l < t.size(); ++l)
      if (t.robots[l].sigma_alpha)
        Y.block<2, 2>(2 * l, 2 * l) += Eigen::Matrix2d::Identity() / std::pow(*t.robots[l].sigma_alpha, 2);
    const Eigen::MatrixXd Ys = information(t, X, edges);
    EXPECT_LT((Ys - Y).norm() / Y.norm(), 1e-10) << "trial " << trial;
  }
}

TEST(FormationModel, ClosedFormMatchesRiccatiIteration) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 25; ++trial) {
    const Team t = random_team(rng);
    const SteadyState ss = steady_state(t);
    EXPECT_FALSE(ss.by_iteration);
    const Eigen::MatrixXd Q = process_noise(t);
    const Eigen::MatrixXd Y = information(t, t.stacked_positions(), ss.edges);
    const RiccatiIteration it = riccati_iteration(Q, Y, Q, 2000000, 1e-15);
    ASSERT_TRUE(it.converged) << "trial " << trial;
    EXPECT_LT((ss.P_inf - it.P).norm() / it.P.norm(), 1e-9) << "trial " << trial << " after " << it.iterations;
    EXPECT_LT(riccati_residual(ss.P_inf, Q, Y), 1e-12);
    EXPECT_NEAR(ss.trace, ss.P_inf.trace(), 1e-15);
  }
}

TEST(FormationModel, GradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const Team t = random_team(rng);
    const Eigen::VectorXd X = t.stacked_positions();
    Eigen::VectorXd g;
    ASSERT_TRUE(trace_objective(t, X, &g));
    for (int k = 0; k < X.size(); ++k) {
      const double h = 1e-4;  // smaller steps drown in the rounding of the eigen-decomposition
      Eigen::VectorXd Xp = X, Xm = X;
      Xp[k] += h, Xm[k] -= h;
      const double fd = (*trace_objective(t, Xp, nullptr) - *trace_objective(t, Xm, nullptr)) / (2 * h);
      EXPECT_NEAR(g[k], fd, 1e-5 * g.cwiseAbs().maxCoeff() + 1e-12) << "trial " << trial << " coordinate " << k;
    }
  }
}

TEST(FormationModel, TraceGrowsWhenSpread) {
  for (int n : {3, 6}) {
    Team t = test_support::fig1_team(n);
    const Eigen::VectorXd X = t.stacked_positions();
    double previous = 0.0;
    for (double s : {1.0, 1.5, 2.0, 3.0, 5.0}) {
      const double trace = steady_state(t, s * X).trace;
      EXPECT_GT(trace, previous * (1.0 + 1e-3)) << "N " << n << " scale " << s;
      previous = trace;
    }
  }
}

TEST(FormationModel, PerRobotBlocksAndGraphPresets) {
  Team t = test_support::fig1_team(6);
  const SteadyState ss = steady_state(t);
  double sum = 0.0;
  for (int r = 0; r < t.size(); ++r) {
    const Eigen::Matrix2d B = ss.block(r);
    EXPECT_GT(B.determinant(), 0.0);
    sum += B.trace();
  }
  EXPECT_NEAR(sum, ss.trace, 1e-15);
  EXPECT_EQ(rpmg_edges(t).size(), 30u);
  t.rpmg.preset = GraphPreset::ring;
  EXPECT_EQ(rpmg_edges(t).size(), 6u);
  t.rpmg.preset = GraphPreset::chain;
  EXPECT_EQ(rpmg_edges(t).size(), 5u);
  t.rpmg.preset = GraphPreset::nearest_k;
  t.rpmg.k = 2;
  const auto nk = rpmg_edges(t);
  EXPECT_EQ(nk.size(), 12u);
  // Fewer measurements, more uncertainty.
  t.rpmg.preset = GraphPreset::complete;
  const double complete = steady_state(t).trace;
  t.rpmg.preset = GraphPreset::chain;
  EXPECT_GT(steady_state(t).trace, complete);
  // A sensing range shorter than every edge leaves nothing.
  t.rpmg.sensing_range = 0.1;
  EXPECT_THROW(steady_state(t), Error);
}
