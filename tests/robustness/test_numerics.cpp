// Numerics: covariances stay symmetric positive semi-definite and finite, whatever the landmark layout.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "core/estimation/apriori.hpp"
#include "support/random_tasks.hpp"

using namespace waymark;

namespace {

void expect_spd(const Eigen::Matrix3d& S, const char* what, int t) {
  ASSERT_TRUE(S.allFinite()) << what << " t " << t;
  ASSERT_LE((S - S.transpose()).cwiseAbs().maxCoeff(), 1e-15 * std::max(1.0, S.norm())) << what << " t " << t;
  const double lo = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S).eigenvalues().minCoeff();
  ASSERT_GE(lo, -1e-12 * std::max(1.0, S.norm())) << what << " t " << t;
}

TEST(Numerics, CovariancesStaySymmetricPositiveSemiDefinite) {
  std::mt19937_64 rng(99);
  for (int k = 0; k < 12; ++k) {
    const auto sensor = static_cast<model::SensorType>(k % 3);
    auto lin = test_support::random_linearization(rng, 80.0, sensor);
    if (k % 4 == 0) lin.profile.sigma_r = lin.profile.sigma_b = 1e-6;  // nearly noise-free: near-singular updates
    auto landmarks = test_support::random_landmarks(rng, 60);
    if (k % 4 == 1) landmarks.assign(10, landmarks.front());  // ten markers at one spot
    estimation::FilterState st = estimation::FilterState::initial(lin);
    for (int t = 1; t <= lin.T(); ++t) {
      const Eigen::Matrix3d S = estimation::decoupled_step(lin, t, st, {landmarks}, nullptr);
      expect_spd(S, "S", t);
      expect_spd(st.Sigma, "Sigma", t);
      expect_spd(st.M, "M", t);
    }
  }
}

}  // namespace
