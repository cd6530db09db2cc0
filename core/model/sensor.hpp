#pragma once
// The measurement of one uniquely identified landmark (docs/model.md, Reference sensors and Hardware
// sensors): range (slant when the landmark's height above the sensor dz is not 0), bearing, both, or
// the camera-marker's marker position in the robot frame (and optionally its yaw), with the Jacobians
// and the annulus field of view each sees.
#include <Eigen/Core>
#include <cmath>

#include "core/model/angles.hpp"
#include "core/model/robot_profile.hpp"

namespace waymark::model {

// Rows of one landmark's measurement: 1 (range, bearing), 2 (range-bearing, camera-marker) or 3
// (camera-marker with the marker's yaw).
inline int measurement_rows(SensorType s, const RobotProfile& p) {
  switch (s) {
    case SensorType::range:
    case SensorType::bearing: return 1;
    case SensorType::range_bearing: return 2;
    case SensorType::camera_marker: return p.marker_yaw ? 3 : 2;
  }
  return 1;
}

// Whether a row is undefined with the landmark at the robot's horizontal position: a bearing row, or a
// planar range row (docs/model.md, p-visibility). Such a landmark inside or on the ellipse is never
// p-visible, and is not measured from where it lies exactly overhead.
inline bool singular_at_zero(SensorType s, double dz) {
  switch (s) {
    case SensorType::range: return dz == 0.0;
    case SensorType::bearing:
    case SensorType::range_bearing: return true;
    case SensorType::camera_marker: return false;
  }
  return true;
}

// The field of view as an annulus of horizontal distances [r_min, r_max] around the robot's position.
struct Annulus {
  double r_min = 0.0, r_max = 0.0;
  bool exclude_inside = false;  // a landmark inside or on the deviation ellipse is never p-visible
  // Placement only: every boundary moved inwards by this much (m), so that a marker installed within it
  // of its planned position is seen where the plan counts on it.
  double margin = 0.0;
};

// The annulus of a landmark dz above the sensor. `exclude_inside` follows singular_at_zero unless the
// profile asks for 000's rule (paper_visibility).
inline Annulus field_of_view(SensorType s, const RobotProfile& p, double dz) {
  Annulus a;
  a.r_min = p.r_min;
  a.r_max = s == SensorType::camera_marker ? camera_visible_radius(p, dz) : p.fov;
  a.exclude_inside = singular_at_zero(s, dz) && !p.paper_visibility;
  return a;
}

// One landmark's measurement and its Jacobian; rows beyond `rows` are unused.
struct Measurement {
  int rows = 0;
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // dh/dx
  Eigen::Vector3d r = Eigen::Vector3d::Zero();  // noise variances (diagonal of R)
};

// h(x, l) (when `with_z`) and H = dh/dx at x for a landmark dz above the sensor. No clamp: a row that is
// singular at zero (singular_at_zero) must not be asked for with the landmark at the robot's position;
// callers decide visibility first (docs/model.md, p-visibility).
// `heading` (may be null): cos and sin of x's heading, where the caller keeps them.
inline Measurement measure(SensorType sensor, const RobotProfile& p, const Eigen::Vector3d& x, const Eigen::Vector2d& l,
                           double dz = 0.0, bool with_z = true, const Eigen::Vector2d* heading = nullptr) {
  const double dx = l[0] - x[0], dy = l[1] - x[1];
  const double q = dx * dx + dy * dy;
  Measurement m;
  auto put_range = [&](int row) {
    const double range = std::sqrt(q + dz * dz);  // MODEL.md: slant range; planar when dz = 0
    if (with_z) m.z[row] = range;
    m.H.row(row) << -dx / range, -dy / range, 0.0;
    m.r[row] = p.sigma_r * p.sigma_r;
  };
  auto put_bearing = [&](int row) {
    if (with_z) m.z[row] = wrap_angle(std::atan2(dy, dx) - x[2]);
    m.H.row(row) << dy / q, -dx / q, -1.0;
    m.r[row] = p.sigma_b * p.sigma_b;
  };
  switch (sensor) {
    case SensorType::range:
      m.rows = 1;
      put_range(0);
      break;
    case SensorType::bearing:
      m.rows = 1;
      put_bearing(0);
      break;
    case SensorType::range_bearing:
      m.rows = 2;
      put_range(0);
      put_bearing(1);
      break;
    case SensorType::camera_marker: {
      // docs/model.md, camera-marker: z_p = R(theta)' (l - p), rows [-c, -s, -s dx + c dy], [s, -c, -c dx - s dy].
      const double c = heading ? (*heading)[0] : std::cos(x[2]), s = heading ? (*heading)[1] : std::sin(x[2]);
      if (with_z) m.z.head<2>() << c * dx + s * dy, -s * dx + c * dy;
      m.H.row(0) << -c, -s, -s * dx + c * dy;
      m.H.row(1) << s, -c, -c * dx - s * dy;
      m.r.head<2>().setConstant(p.sigma_p * p.sigma_p);
      m.rows = 2;
      if (p.marker_yaw) {
        // z_psi = wrap(psi_l - theta), H = [0, 0, -1]. The marker's own yaw psi_l cancels in every
        // innovation (truth and prediction share it), so it is taken as 0 here.
        if (with_z) m.z[2] = wrap_angle(-x[2]);
        m.H.row(2) << 0.0, 0.0, -1.0;
        m.r[2] = p.sigma_psi * p.sigma_psi;
        m.rows = 3;
      }
      break;
    }
  }
  return m;
}

// H = dh/dx and the noise variances only (what the a-priori recursions need; no angles computed).
inline Measurement measurement_jacobian(SensorType sensor, const RobotProfile& p, const Eigen::Vector3d& x,
                                        const Eigen::Vector2d& l, double dz = 0.0,
                                        const Eigen::Vector2d* heading = nullptr) {
  return measure(sensor, p, x, l, dz, false, heading);
}

// Whether a landmark row measures an angle (its innovation must be wrapped).
inline bool row_is_angle(SensorType sensor, int row) {
  switch (sensor) {
    case SensorType::range: return false;
    case SensorType::bearing: return true;
    case SensorType::range_bearing: return row == 1;
    case SensorType::camera_marker: return row == 2;
  }
  return false;
}

}  // namespace waymark::model
