#include "core/model/robot_profile.hpp"

#include <cmath>

#include "core/base/error.hpp"

namespace waymark::model {

std::string_view to_string(SensorType s) {
  switch (s) {
    case SensorType::range: return "range";
    case SensorType::bearing: return "bearing";
    case SensorType::range_bearing: return "range-bearing";
    case SensorType::camera_marker: return "camera-marker";
  }
  return "range-bearing";
}

SensorType sensor_from_string(std::string_view name) {
  if (name == "range") return SensorType::range;
  if (name == "bearing") return SensorType::bearing;
  if (name == "range-bearing") return SensorType::range_bearing;
  if (name == "camera-marker") return SensorType::camera_marker;
  throw Error("unknown sensor \"" + std::string(name) + "\" (expected range, bearing, range-bearing or camera-marker)");
}

RobotProfile reference_profile() { return RobotProfile{}; }

namespace {
void require(bool ok, const char* what) {
  if (!ok) throw Error(std::string("robot profile: ") + what);
}
bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }
bool finite_nonnegative(double v) { return std::isfinite(v) && v >= 0.0; }
}  // namespace

void validate(const RobotProfile& p) {
  // Upper bounds far beyond any robot, so that no product of them overflows to inf or NaN (issue 19:
  // sigma_v or lqr_c of 1e308 gave "a -nan m").
  require(finite_positive(p.dt) && p.dt <= 10.0, "dt must be in (0, 10] s");
  require(finite_nonnegative(p.sigma_v) && p.sigma_v <= 10.0, "sigma_v must be in [0, 10] m/s");
  require(finite_nonnegative(p.sigma_omega) && p.sigma_omega <= 10.0, "sigma_omega must be in [0, 10] rad/s");
  require(finite_positive(p.sigma_r) && p.sigma_r <= 1000.0, "sigma_r must be in (0, 1000] m");
  require(finite_positive(p.sigma_b) && p.sigma_b <= M_PI, "sigma_b must be in (0, 180] deg");
  require(finite_positive(p.fov) && p.fov <= 1e4, "fov must be in (0, 10 km]");
  for (int i = 0; i < 3; ++i)
    require(finite_nonnegative(p.sigma0[i]) && p.sigma0[i] <= 1000.0, "Sigma0 std devs must be in [0, 1000]");
  for (int i = 0; i < 3; ++i)
    require(finite_nonnegative(p.lqr_c[i]) && p.lqr_c[i] <= 1e6, "LQR weight C must be in [0, 1e6]");
  for (int i = 0; i < 2; ++i)
    require(finite_positive(p.lqr_d[i]) && p.lqr_d[i] <= 1e6, "LQR weight D must be in (0, 1e6]");
  require(finite_positive(p.cruise_speed) && p.cruise_speed <= 20.0, "cruise_speed must be in (0, 20] m/s");
  require(finite_positive(p.max_turn_rate) && p.max_turn_rate <= 100.0, "max_turn_rate must be in (0, 100] rad/s");
  require(finite_nonnegative(p.path_tolerance) && p.path_tolerance <= 100.0, "path_tolerance must be in [0, 100] m");
  require(finite_nonnegative(p.radius) && p.radius <= 10.0, "radius must be in [0, 10] m");
  require(finite_nonnegative(p.r_min) && p.r_min < p.fov, "r_min must be >= 0 and below fov");
  require(std::isfinite(p.sensor_height), "sensor_height must be finite");
  require(p.p_detect > 0.0 && p.p_detect <= 1.0, "p_detect must be in (0, 1]");
  require(p.min_visible >= 0 && p.min_visible <= 20, "min_visible must be in [0, 20]");
  require(!p.landmark_height || std::isfinite(*p.landmark_height), "landmark_height must be finite");
  require(finite_nonnegative(p.opening_angle) && p.opening_angle < M_PI, "opening_angle must be in [0, 180) deg");
  require(finite_nonnegative(p.marker_size) && p.marker_size <= 10.0, "marker_size must be in [0, 10] m");
  require(finite_positive(p.sigma_p) && p.sigma_p <= 1000.0, "sigma_p must be in (0, 1000] m");
  require(finite_positive(p.sigma_psi) && p.sigma_psi <= M_PI, "sigma_psi must be in (0, 180] deg");
}

double camera_visible_radius(const RobotProfile& p, double dz) {
  if (!(p.opening_angle > 0.0)) return p.fov;
  return dz * std::tan(0.5 * p.opening_angle) - p.marker_size / std::sqrt(2.0);
}

double ceiling_camera_fov(double ceiling_height, double camera_height, double opening_angle) {
  if (!(std::isfinite(ceiling_height) && std::isfinite(camera_height) && ceiling_height > camera_height))
    throw Error("ceiling camera: the ceiling must be above the camera");
  if (!(opening_angle > 0.0 && opening_angle < M_PI))
    throw Error("ceiling camera: the opening angle must be in (0, 180) degrees");
  return (ceiling_height - camera_height) * std::tan(0.5 * opening_angle);
}

}  // namespace waymark::model
