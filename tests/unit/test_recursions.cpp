// Decoupled (001 Alg. 1) against joint (van den Berg) recursion on 001 V-A's random protocol.
#include <gtest/gtest.h>

#include <random>
#include <span>

#include "core/estimation/apriori.hpp"
#include "support/random_tasks.hpp"

using namespace waymark;

namespace {

double relative_difference(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

// Both recursions over one trajectory: every S_t and visible set must agree; adds the largest relative
// difference of S_t to `worst` and the landmarks seen to `visible_total`.
void expect_agreement(const estimation::Linearization& lin, std::span<const Eigen::Vector2d> landmarks,
                      std::span<const double> dz, double& worst, long& visible_total) {
  const auto d = estimation::apriori_covariances(lin, landmarks, true, dz);
  const auto j = estimation::apriori_covariances_joint(lin, landmarks, true, dz);
  ASSERT_EQ(d.S.size(), j.S.size());
  for (size_t t = 0; t < d.S.size(); ++t) {
    worst = std::max(worst, relative_difference(d.S[t], j.S[t]));
    ASSERT_EQ(d.visible[t], j.visible[t]) << "t " << t;
    visible_total += static_cast<long>(d.visible[t].size());
  }
  EXPECT_EQ(d.t_max, j.t_max);
}

class Recursions : public ::testing::TestWithParam<model::SensorType> {};

TEST_P(Recursions, DecoupledAgreesWithJointOnRandomTrajectories) {
  std::mt19937_64 rng(20240611 + static_cast<int>(GetParam()));
  std::uniform_real_distribution<double> length(25.0, 300.0);
  double worst = 0.0;
  long visible_total = 0;
  for (int k = 0; k < 40; ++k) {  // 3 sensors x 40 = 120 trajectories
    const auto lin = test_support::random_linearization(rng, length(rng), GetParam());
    const auto landmarks = test_support::random_landmarks(rng, 20);
    expect_agreement(lin, landmarks, {}, worst, visible_total);
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT(visible_total, 1000);  // the landmarks were really used
  RecordProperty("worst_relative_difference", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(AllSensors, Recursions,
                         ::testing::Values(model::SensorType::range, model::SensorType::bearing,
                                           model::SensorType::range_bearing));

// The hardware sensors (docs/model.md): slant range and the camera-marker with its yaw, landmarks at their
// own heights, an annulus with r_min; the two recursions must still agree step by step.
TEST(Recursions, HardwareSensorsAgreeWithTheirOwnHeights) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> length(25.0, 200.0), height(2.5, 4.5);
  double worst = 0.0;
  long visible_total = 0;
  for (model::SensorType sensor : {model::SensorType::range, model::SensorType::camera_marker}) {
    auto profile = model::reference_profile();
    profile.sensor_height = 0.4;
    profile.r_min = sensor == model::SensorType::range ? 0.5 : 0.0;
    profile.opening_angle = sensor == model::SensorType::camera_marker ? 1.2 : 0.0;
    profile.marker_size = 0.15;
    profile.marker_yaw = true;
    for (int k = 0; k < 20; ++k) {
      const auto traj = model::generate_trajectory(test_support::random_spec(rng, length(rng)), profile);
      const auto lin = estimation::linearize(traj, profile, sensor, 0.99, {}, 0.5, 3.6);
      const auto landmarks = test_support::random_landmarks(rng, 20);
      std::vector<double> dz;
      for (size_t i = 0; i < landmarks.size(); ++i) dz.push_back(height(rng) - profile.sensor_height);
      expect_agreement(lin, landmarks, dz, worst, visible_total);
    }
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT(visible_total, 1000);
}

TEST(Recursions, NoLandmarksIsOpenLoopPropagation) {
  // Without observations the estimate never moves (M_t = 0), so S_t = A S_{t-1} A' + V Q V'.
  std::mt19937_64 rng(5);
  const auto lin = test_support::random_linearization(rng, 30.0);
  const auto r = estimation::apriori_covariances(lin, {});
  Eigen::Matrix3d S = lin.Sigma0;
  for (int t = 1; t <= lin.T(); ++t) {
    S = lin.A[t] * S * lin.A[t].transpose() + lin.B[t] * lin.Q * lin.B[t].transpose();
    ASSERT_LE(relative_difference(r.S[t], S), 1e-12);
  }
  EXPECT_GT(r.a.back(), 10 * r.a.front());
}

TEST(Recursions, TmaxDefinition) {
  EXPECT_EQ(estimation::t_max({0.1, 0.2, 0.6, 0.1}, {0.5, 0.5, 0.5, 0.5}), 1);
  EXPECT_EQ(estimation::t_max({0.6, 0.2}, {0.5, 0.5}), -1);
  EXPECT_EQ(estimation::t_max({0.1, 0.2}, {0.5, 0.5}), 1);
}

TEST(Deviation, ConfidenceScale) {
  EXPECT_NEAR(estimation::confidence_scale(0.99), 3.0349, 1e-4);
  // a_t of a known covariance: lambda_max of [[4, 0], [0, 1]] is 4.
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  S(0, 0) = 1, S(1, 1) = 4, S(2, 2) = 9;
  EXPECT_NEAR(estimation::deviation_bound(S, 2.0), 4.0, 1e-12);
}

}  // namespace

// The prediction's structured A S A' gives the dense product's doubles, bit for bit, at every step of random
// trajectories (every A_t there comes from the motion model), from covariances a real recursion reaches.
TEST(Prediction, TheUnicycleCongruenceIsTheDenseProductExactly) {
  std::mt19937_64 rng(77);
  for (int k = 0; k < 5; ++k) {
    const auto lin = test_support::random_linearization(rng, 100.0);
    const auto set = test_support::random_landmarks(rng, 20);
    const auto r = estimation::apriori_covariances(lin, set);
    for (int t = 1; t <= lin.T(); ++t) {
      const Eigen::Matrix3d& S = r.S[t - 1];
      const Eigen::Matrix3d dense = lin.A[t] * S * lin.A[t].transpose();
      ASSERT_TRUE((estimation::unicycle_congruence(lin.A[t], S).array() == dense.array()).all()) << "t " << t;
    }
  }
}
