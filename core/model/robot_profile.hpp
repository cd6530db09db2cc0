#pragma once
// A robot profile: every parameter of docs/model.md's reference robot, editable.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

namespace waymark::model {

// The papers' planar sensors, and camera_marker: an upward camera reading square fiducials (ArUco,
// AprilTag) that measures the marker's position in the robot frame (docs/model.md, Hardware sensors).
enum class SensorType { range, bearing, range_bearing, camera_marker };

std::string_view to_string(SensorType s);
// Throws waymark::Error for an unknown name.
SensorType sensor_from_string(std::string_view name);

struct RobotProfile {
  std::string name = "reference";
  double dt = 0.1;                                           // s
  double sigma_v = 0.10;                                     // m/s
  double sigma_omega = 0.20;                                 // rad/s
  double sigma_r = 0.20;                                     // m
  double sigma_b = 0.17453292519943295;                      // rad (10 deg)
  double fov = 2.0;                                          // m, radius of the circular field of view
  Eigen::Vector3d sigma0{0.01, 0.01, 0.017453292519943295};  // std devs of Sigma_0: m, m, rad (1 deg)
  Eigen::Vector3d lqr_c{1.0, 1.0, 1.0};                      // diagonal of C
  Eigen::Vector2d lqr_d{1.0, 1.0};                           // diagonal of D
  double cruise_speed = 0.5;                                 // m/s
  double max_turn_rate = 1.0;                                // rad/s, bound on |omega*| of generated trajectories
  double path_tolerance = 0.25;  // m, how far the driven path may leave the drawn one in a corner
  // m, the clearance the robot keeps from walls, racks and an area's edge: free-navigation areas drive only
  // where a disc of this radius fits (docs/model.md, Free navigation).
  double radius = 0.3;
  // Hardware (docs/model.md, Hardware sensors). The reference values keep the papers' planar models.
  double r_min = 0.0;          // m, inner radius of the annulus field of view (r_max is fov)
  double sensor_height = 0.0;  // m, h_s above the floor
  // The probability that a landmark in view is detected at a step (docs/model.md, Line of sight): the Monte
  // Carlo loop draws every detection with it; the a-priori recursion assumes every p-visible one is measured.
  double p_detect = 1.0;
  // The fewest landmarks that must be in view at once for the sensor to give a fix (a NAV350 in navigation
  // mode needs 3): a step with fewer is no update in either recursion or the real loop, and the guarantee
  // fails there (docs/model.md, Line of sight). 0: no such requirement.
  int min_visible = 0;
  // Landmarks mount on walls, columns and rack uprights (reflectors, anchors): placement takes its
  // candidates along the floor plan's mounting surfaces when the project has them.
  bool surface_mounted = false;
  std::optional<double> landmark_height;   // m, of landmarks without their own (else the project's ceiling)
  double opening_angle = 0.0;              // rad, camera-marker lens; 0: the visible radius is fov
  double marker_size = 0.0;                // m, camera-marker: the side of a fiducial
  double sigma_p = 0.02;                   // m, camera-marker: position noise per axis
  double sigma_psi = 0.03490658503988659;  // rad (2 deg), camera-marker: yaw noise
  bool marker_yaw = false;                 // camera-marker: the marker's yaw is measured too
  bool paper_visibility = false;           // 000's p-visibility: no inside-the-ellipse rule (to reproduce 000)
  std::string source;                      // where the figures come from: a datasheet, a measurement, "assumed"
  bool operator==(const RobotProfile&) const = default;

  Eigen::Matrix3d Sigma0() const { return sigma0.cwiseAbs2().asDiagonal(); }
  Eigen::Matrix3d C() const { return lqr_c.asDiagonal(); }
  Eigen::Matrix2d D() const { return lqr_d.asDiagonal(); }
  Eigen::Matrix2d Q() const { return Eigen::Vector2d(sigma_v * sigma_v, sigma_omega * sigma_omega).asDiagonal(); }
};

// docs/model.md's reference profile.
RobotProfile reference_profile();

// Throws waymark::Error naming the first parameter that is out of range.
void validate(const RobotProfile& p);

// fov of a camera looking up at ceiling markers (docs/model.md, reference sensors).
double ceiling_camera_fov(double ceiling_height, double camera_height, double opening_angle);

// The camera-marker's visible radius of a marker dz above the camera: dz tan(alpha / 2) less the
// marker's half diagonal, so that the whole marker is in the image (docs/model.md, Hardware sensors);
// fov when the profile gives no opening angle. Negative: never visible.
double camera_visible_radius(const RobotProfile& p, double dz);

}  // namespace waymark::model
