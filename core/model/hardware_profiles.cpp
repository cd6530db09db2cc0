#include "core/model/hardware_profiles.hpp"

#include <numbers>

namespace waymark::model {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

HardwareProfile reference() {
  // Its source is the papers (000 VI, docs/model.md); left empty so that reference projects stay as written.
  return {reference_profile(), SensorType::range_bearing, "reference (000 VI)", std::nullopt};
}

// An upward camera on the robot reading square fiducials on the ceiling. The lens and the noise are
// assumed figures for a common global-shutter camera; measure yours.
HardwareProfile ceiling_camera(const char* name, const char* title, double marker_size, double sigma_p,
                               double sigma_psi, double p_detect, const char* markers) {
  RobotProfile p = reference_profile();
  p.name = name;
  p.sensor_height = 0.4;         // assumed: camera on the top deck of the robot
  p.opening_angle = 60.0 * deg;  // assumed: the narrow axis of the image
  p.marker_size = marker_size;
  p.sigma_p = sigma_p;
  p.sigma_psi = sigma_psi;
  p.marker_yaw = true;  // a square fiducial gives its own orientation
  p.fov = 4.0;          // unused while opening_angle is set: the visible radius follows each marker's height
  p.p_detect = p_detect;
  p.source = std::string("assumed: camera 0.4 m up, 60 deg opening angle (narrow image axis), ") + markers +
             "; sigma_p and sigma_psi assumed for a 3-4 m ceiling; p_detect " + std::to_string(p_detect).substr(0, 4) +
             " assumed (motion blur, glare, a marker cut by the image's edge); measure them on your robot";
  return {p, SensorType::camera_marker, title, 4.0};
}

HardwareProfile nav350() {
  RobotProfile p = reference_profile();
  p.name = "sick-nav350";
  p.r_min = 0.5;          // SICK NAV350 operating instructions: reflectors from 0.5 m
  p.fov = 30.0;           // assumed planning figure, well inside the datasheet's reflector range
  p.sigma_r = 0.015;      // assumed from the datasheet's systematic error class
  p.sigma_b = 0.1 * deg;  // assumed
  p.sensor_height = 2.0;  // reflectors are mounted in the scanner's plane (walls, posts): dz = 0
  p.landmark_height = 2.0;
  p.p_detect = 0.98;  // assumed: a reflector hidden by a passing person or a forklift mast
  p.min_visible = 3;  // SICK NAV350 operating instructions: navigation mode needs three reflectors in view
  p.surface_mounted = true;
  p.source =
      "SICK NAV350 operating instructions (reflectors from 0.5 m, three in view to navigate); 30 m range, sigma_r 15 "
      "mm, sigma_b 0.1 "
      "deg, the 2.0 m scan plane and p_detect 0.98 assumed";
  return {p, SensorType::range_bearing, "SICK NAV350 reflectors (range-bearing, 0.5-30 m)", std::nullopt};
}

HardwareProfile uwb() {
  RobotProfile p = reference_profile();
  p.name = "uwb-anchors";
  p.fov = 25.0;             // planners use 25-30 m for UWB anchors (docs/model.md)
  p.sigma_r = 0.10;         // assumed: two-way ranging, line of sight
  p.sensor_height = 0.5;    // assumed: the tag on the robot
  p.landmark_height = 3.5;  // anchors are mounted 3-4 m high (docs/model.md)
  p.p_detect = 0.95;        // assumed: a two-way ranging exchange lost to interference or a passing body
  p.surface_mounted = true;
  p.source =
      "docs/model.md: anchors 3-4 m high, 25-30 m planning range; sigma_r 0.10 m, the tag at 0.5 m and "
      "p_detect 0.95 assumed";
  return {p, SensorType::range, "UWB anchors (slant range, 25 m)", std::nullopt};
}

}  // namespace

const std::vector<HardwareProfile>& hardware_profiles() {
  static const std::vector<HardwareProfile> all = {
      reference(),
      ceiling_camera("ceiling-camera-apriltag", "ceiling camera, AprilTag 36h11 (200 mm)", 0.20, 0.02, 1.0 * deg, 0.95,
                     "AprilTag 36h11 markers of 200 mm"),
      ceiling_camera("ceiling-camera-aruco", "ceiling camera, ArUco 4x4 (150 mm)", 0.15, 0.03, 2.0 * deg, 0.95,
                     "ArUco 4x4 markers of 150 mm"),
      nav350(),
      uwb(),
  };
  return all;
}

std::optional<RobotProfile> hardware_profile(std::string_view name) {
  for (const auto& h : hardware_profiles())
    if (h.profile.name == name) return h.profile;
  return std::nullopt;
}

}  // namespace waymark::model
