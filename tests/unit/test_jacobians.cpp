// Jacobians of the motion and sensor models against central finite differences.
#include <gtest/gtest.h>

#include <random>

#include "core/base/error.hpp"
#include "core/model/motion.hpp"
#include "core/model/sensor.hpp"

using namespace waymark::model;

namespace {
constexpr double h = 1e-6;

TEST(Jacobians, MotionStateAndControlMatchFiniteDifferences) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    const State x(u(rng), u(rng), u(rng));
    const Control c(u(rng), u(rng));
    const double dt = 0.1;
    const Eigen::Matrix3d A = motion_jacobian_state(x, c, dt);
    const auto B = motion_jacobian_control(x, dt);
    for (int k = 0; k < 3; ++k) {
      State xp = x, xm = x;
      xp[k] += h, xm[k] -= h;
      const Eigen::Vector3d col = (motion(xp, c, dt) - motion(xm, c, dt)) / (2 * h);
      EXPECT_LT((A.col(k) - col).norm(), 1e-8);
    }
    for (int k = 0; k < 2; ++k) {
      Control cp = c, cm = c;
      cp[k] += h, cm[k] -= h;
      const Eigen::Vector3d col = (motion(x, cp, dt) - motion(x, cm, dt)) / (2 * h);
      EXPECT_LT((B.col(k) - col).norm(), 1e-8);
      // V_t = df/dm: noise enters like the control.
      Eigen::Vector2d mp = Eigen::Vector2d::Zero(), mm = mp;
      mp[k] = h, mm[k] = -h;
      const Eigen::Vector3d vcol = (motion(x, c, mp, dt) - motion(x, c, mm, dt)) / (2 * h);
      EXPECT_LT((B.col(k) - vcol).norm(), 1e-8);
    }
  }
}

class SensorJacobian : public ::testing::TestWithParam<SensorType> {};

TEST_P(SensorJacobian, MatchesFiniteDifferences) {
  const SensorType sensor = GetParam();
  const auto p = reference_profile();
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    const State x(u(rng), u(rng), u(rng));
    const Eigen::Vector2d l(u(rng), u(rng));
    if ((l - x.head<2>()).norm() < 0.2) continue;
    const auto m = measure(sensor, p, x, l);
    ASSERT_EQ(m.rows, measurement_rows(sensor, p));
    for (int k = 0; k < 3; ++k) {
      State xp = x, xm = x;
      xp[k] += h, xm[k] -= h;
      const auto mp = measure(sensor, p, xp, l), mm = measure(sensor, p, xm, l);
      for (int row = 0; row < m.rows; ++row) {
        double dz = mp.z[row] - mm.z[row];
        if (row_is_angle(sensor, row)) dz = wrap_angle(dz);
        EXPECT_NEAR(m.H(row, k), dz / (2 * h), 1e-6) << "row " << row << " col " << k;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllSensors, SensorJacobian,
                         ::testing::Values(SensorType::range, SensorType::bearing, SensorType::range_bearing,
                                           SensorType::camera_marker));

// docs/model.md, Hardware sensors: slant range with a landmark dz above the sensor, and the camera-marker
// with the marker's yaw; finite differences everywhere, straight overhead included (no singularity).
TEST(HardwareSensorJacobian, SlantRangeAndCameraWithYawMatchFiniteDifferences) {
  auto p = reference_profile();
  p.marker_yaw = true;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    const State x(u(rng), u(rng), u(rng));
    const Eigen::Vector2d l = trial % 10 == 0 ? Eigen::Vector2d(x.head<2>()) : Eigen::Vector2d(u(rng), u(rng));
    const double dz = 3.0 + 0.3 * u(rng);
    for (SensorType sensor : {SensorType::range, SensorType::camera_marker}) {
      const auto m = measure(sensor, p, x, l, dz);
      ASSERT_EQ(m.rows, sensor == SensorType::range ? 1 : 3);
      ASSERT_TRUE(m.H.allFinite() && m.z.allFinite()) << "defined straight overhead";
      for (int k = 0; k < 3; ++k) {
        State xp = x, xm = x;
        xp[k] += h, xm[k] -= h;
        const auto mp = measure(sensor, p, xp, l, dz), mm = measure(sensor, p, xm, l, dz);
        for (int row = 0; row < m.rows; ++row) {
          double d = mp.z[row] - mm.z[row];
          if (row_is_angle(sensor, row)) d = wrap_angle(d);
          EXPECT_NEAR(m.H(row, k), d / (2 * h), 1e-6) << to_string(sensor) << " row " << row << " col " << k;
        }
      }
    }
    const auto slant = measure(SensorType::range, p, x, l, dz);
    EXPECT_NEAR(slant.z[0], std::sqrt((l - x.head<2>()).squaredNorm() + dz * dz), 1e-12);
  }
  // The camera's z_p is the marker in the robot frame: a marker 1 m ahead of a robot facing +y is at (1, 0).
  const auto ahead = measure(SensorType::camera_marker, p, State(2.0, 3.0, M_PI / 2), Eigen::Vector2d(2.0, 4.0), 3.0);
  EXPECT_NEAR(ahead.z[0], 1.0, 1e-12);
  EXPECT_NEAR(ahead.z[1], 0.0, 1e-12);
  EXPECT_EQ(ahead.r[0], p.sigma_p * p.sigma_p);
  EXPECT_EQ(ahead.r[2], p.sigma_psi * p.sigma_psi);
}

TEST(HardwareSensor, TheFieldOfViewIsAnAnnulusAndTheCameraSeesByHeight) {
  auto p = reference_profile();
  p.r_min = 0.5;
  auto a = field_of_view(SensorType::range_bearing, p, 0.0);
  EXPECT_EQ(a.r_min, 0.5);
  EXPECT_EQ(a.r_max, p.fov);
  EXPECT_TRUE(a.exclude_inside);
  EXPECT_FALSE(field_of_view(SensorType::range, p, 3.0).exclude_inside) << "slant range is defined overhead";
  EXPECT_TRUE(field_of_view(SensorType::range, p, 0.0).exclude_inside) << "planar range is not";
  EXPECT_TRUE(field_of_view(SensorType::bearing, p, 3.0).exclude_inside) << "bearing never is";
  p.paper_visibility = true;
  EXPECT_FALSE(field_of_view(SensorType::bearing, p, 0.0).exclude_inside) << "000's rule on request";
  // 60 deg lens, marker 0.2 m: dz tan(30 deg) - 0.2 / sqrt(2).
  p.opening_angle = M_PI / 3;
  p.marker_size = 0.2;
  const auto cam = field_of_view(SensorType::camera_marker, p, 3.6);
  EXPECT_NEAR(cam.r_max, 3.6 * std::tan(M_PI / 6) - 0.2 / std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(cam.exclude_inside);
  EXPECT_NEAR(field_of_view(SensorType::camera_marker, p, 1.8).r_max, 1.8 * std::tan(M_PI / 6) - 0.2 / std::sqrt(2.0),
              1e-12)
      << "a lower marker is seen from less far";
}

TEST(Angles, WrapIsInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrap_angle(-M_PI), M_PI);
  EXPECT_NEAR(wrap_angle(3 * M_PI + 0.1), -M_PI + 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * M_PI, 1e-12);
}

TEST(CeilingCamera, FovFromGeometry) {
  // 4 m ceiling, camera at 0.5 m, 90 deg opening: (4 - 0.5) tan(45 deg) = 3.5 m.
  EXPECT_NEAR(ceiling_camera_fov(4.0, 0.5, M_PI / 2), 3.5, 1e-12);
  EXPECT_THROW(ceiling_camera_fov(1.0, 2.0, 1.0), waymark::Error);
  EXPECT_THROW(ceiling_camera_fov(4.0, 0.5, M_PI), waymark::Error);
}

}  // namespace
