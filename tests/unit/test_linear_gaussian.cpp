// The a-priori S_t against the sample covariance of the linearized closed loop (000 eq. 14-15),
// sampled 20,000 times with a fixed seed.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <random>

#include "core/estimation/apriori.hpp"
#include "support/random_tasks.hpp"

using namespace waymark;

TEST(LinearGaussian, SampleCovarianceMatchesApriori) {
  std::mt19937_64 rng(7);
  const auto lin = test_support::random_linearization(rng, 15.0);
  auto landmarks = test_support::random_landmarks(rng, 40);
  const auto ap = estimation::apriori_covariances(lin, landmarks, true);
  const int T = lin.T();
  const int N = 20000;
  // Independent re-statement of the loop: the filter gains K_t from Sigma with the recorded visible sets.
  std::vector<Eigen::MatrixXd> K(T + 1), H(T + 1);
  std::vector<Eigen::VectorXd> R(T + 1);
  Eigen::Matrix3d Sigma = lin.Sigma0;
  for (int t = 1; t <= T; ++t) {
    const int rows = model::measurement_rows(lin.sensor, lin.profile);
    const int m = rows * static_cast<int>(ap.visible[t].size());
    H[t].resize(m, 3);
    R[t].resize(m);
    for (size_t k = 0; k < ap.visible[t].size(); ++k) {
      const auto meas = model::measure(lin.sensor, lin.profile, lin.x[t], landmarks[ap.visible[t][k]]);
      H[t].middleRows(rows * k, rows) = meas.H.topRows(rows);
      R[t].segment(rows * k, rows) = meas.r.head(rows);
    }
    const Eigen::Matrix3d Sbar = lin.A[t] * Sigma * lin.A[t].transpose() + lin.B[t] * lin.Q * lin.B[t].transpose();
    if (m == 0) {
      K[t] = Eigen::MatrixXd::Zero(3, 0);
      Sigma = Sbar;
      continue;
    }
    const Eigen::MatrixXd Sinn = H[t] * Sbar * H[t].transpose() + Eigen::MatrixXd(R[t].asDiagonal());
    K[t] = Sbar * H[t].transpose() * Sinn.inverse();
    Sigma = (Eigen::Matrix3d::Identity() - K[t] * H[t]) * Sbar;
  }
  std::normal_distribution<double> n01(0.0, 1.0);
  const Eigen::Matrix3d L0 = lin.Sigma0.llt().matrixL();
  std::vector<Eigen::Matrix3d> sample(T + 1, Eigen::Matrix3d::Zero());
  for (int e = 0; e < N; ++e) {
    Eigen::Vector3d dx = L0 * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
    Eigen::Vector3d dmu = Eigen::Vector3d::Zero();
    sample[0] += dx * dx.transpose();
    for (int t = 1; t <= T; ++t) {
      const Eigen::Vector2d noise(std::sqrt(lin.Q(0, 0)) * n01(rng), std::sqrt(lin.Q(1, 1)) * n01(rng));
      const Eigen::Vector3d dmu_bar = (lin.A[t] + lin.B[t] * lin.L[t]) * dmu;
      dx = lin.A[t] * dx + lin.B[t] * lin.L[t] * dmu + lin.B[t] * noise;
      if (H[t].rows() > 0) {
        Eigen::VectorXd z = H[t] * dx;
        for (int i = 0; i < z.size(); ++i) z[i] += std::sqrt(R[t][i]) * n01(rng);
        dmu = dmu_bar + K[t] * (z - H[t] * dmu_bar);
      } else {
        dmu = dmu_bar;
      }
      sample[t] += dx * dx.transpose();
    }
  }
  double worst = 0.0;
  int observed_steps = 0;
  for (int t = 0; t <= T; ++t) {
    if (!ap.visible[t].empty()) ++observed_steps;
    const Eigen::Matrix3d C = sample[t] / N;
    // Each entry's sampling std is sqrt((S_ii S_jj + S_ij^2) / N); allow 5 of them.
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double sd = std::sqrt((ap.S[t](i, i) * ap.S[t](j, j) + ap.S[t](i, j) * ap.S[t](i, j)) / N);
        worst = std::max(worst, std::abs(C(i, j) - ap.S[t](i, j)) / sd);
      }
  }
  EXPECT_GT(observed_steps, T / 4);
  EXPECT_LT(worst, 5.5);
}
