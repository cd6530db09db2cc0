// Marker maps for the localizers that read the markers back: apriltag_ros (ROS 1 tags.yaml, ROS 2
// parameters) and UbiquityRobotics' fiducial_slam (map.txt). Each marker's pose comes from the plan: its
// position, its height and, for a marker above the sensor (on the ceiling), a face turned down, with the
// marker's yaw when the plan has one.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <unordered_map>

#include "core/base/error.hpp"
#include "core/exports/export_plan.hpp"

namespace waymark::exports {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", v);
  std::string s = b;
  if (s == "-0.0000") s = "0.0000";
  return s;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

// The codes a localizer reads: the family must be one it detects.
void check_family(const installation::InstallationList& list, ExportFormat f) {
  const std::string& fam = list.family;
  if (f == ExportFormat::fiducial_slam) return;  // aruco_detect takes every OpenCV dictionary
  for (const char* ok : {"apriltag_36h11", "apriltag_25h9", "apriltag_16h5"})
    if (fam == ok) return;
  throw Error("apriltag_ros detects the AprilTag families 36h11, 25h9 and 16h5, not \"" + fam +
              "\": choose --family apriltag_36h11");
}

}  // namespace

std::vector<MarkerPose> marker_poses(const project::Project& p, const installation::InstallationList& list) {
  std::vector<MarkerPose> out;
  const double sensor_z = p.robot.sensor_height;
  std::unordered_map<std::string, double> yaw_of;
  for (const auto& l : p.landmarks)
    if (l.yaw) yaw_of[l.id] = *l.yaw;
  for (const auto& r : list.rows) {
    MarkerPose m;
    m.code = r.code;
    m.name = r.id;
    m.position = {r.x, r.y, r.height.value_or(p.default_landmark_height().value_or(0.0))};
    const auto it = yaw_of.find(r.id);
    const double yaw = it == yaw_of.end() ? 0.0 : it->second;
    m.facing_down = m.position.z() > sensor_z;
    // A tag's z axis leaves its printed face. Facing down: R = Rz(yaw) Rx(pi); else R = Rz(yaw).
    m.rpy_deg = {m.facing_down ? 180.0 : 0.0, 0.0, yaw * 180.0 / std::numbers::pi};
    const double c = std::cos(0.5 * yaw), s = std::sin(0.5 * yaw);
    m.q = m.facing_down ? Eigen::Quaterniond(0.0, c, s, 0.0) : Eigen::Quaterniond(c, 0.0, 0.0, s);
    out.push_back(m);
  }
  return out;
}

std::string localizer_map(const project::Project& p, const installation::InstallationList& list, ExportFormat f,
                          const LocalizerOptions& o) {
  const double marker_size = list.marker_size.value_or(0.0);
  check_family(list, f);
  if (f != ExportFormat::fiducial_slam && !(marker_size > 0.0))
    throw Error("/robot/marker_size: apriltag_ros needs the tags' size: set it in the project or give --marker-size");
  const auto poses = marker_poses(p, list);
  std::string s;
  switch (f) {
    case ExportFormat::apriltag_ros: {
      // ROS 1 apriltag_ros config/tags.yaml: each tag alone, and the whole map as one bundle whose frame
      // is the plan's (x east, y north, z up; metres).
      s += "# apriltag_ros tags.yaml from Waymark: family " + list.family + ", " + std::to_string(poses.size()) +
           " tags of " + num(marker_size) + " m\nstandalone_tags:\n  [\n";
      for (const auto& m : poses)
        s +=
            "    {id: " + std::to_string(m.code) + ", size: " + num(marker_size) + ", name: " + quoted(m.name) + "},\n";
      s += "  ]\ntag_bundles:\n  [\n    {\n      name: " + quoted(p.name.empty() ? "waymark" : p.name) +
           ",\n      layout:\n        [\n";
      for (const auto& m : poses)
        s += "          {id: " + std::to_string(m.code) + ", size: " + num(marker_size) +
             ", x: " + num(m.position.x()) + ", y: " + num(m.position.y()) + ", z: " + num(m.position.z()) +
             ", qw: " + num(m.q.w()) + ", qx: " + num(m.q.x()) + ", qy: " + num(m.q.y()) + ", qz: " + num(m.q.z()) +
             "},\n";
      s += "        ]\n    }\n  ]\n";
      break;
    }
    case ExportFormat::apriltag_ros2: {
      // ROS 2 apriltag_ros parameters: the family without its prefix, one frame per tag.
      std::string ids, frames, sizes;
      for (const auto& m : poses) {
        ids += (ids.empty() ? "" : ", ") + std::to_string(m.code);
        frames += (frames.empty() ? "" : ", ") + quoted(m.name);
        sizes += (sizes.empty() ? "" : ", ") + num(marker_size);
      }
      s += "# apriltag_ros (ROS 2) parameters from Waymark\napriltag:\n  ros__parameters:\n    family: " +
           list.family.substr(std::string("apriltag_").size()) + "\n    size: " + num(marker_size) +
           "\n    tag:\n      ids: [" + ids + "]\n      frames: [" + frames + "]\n      sizes: [" + sizes + "]\n";
      break;
    }
    default: {
      // fiducial_slam map.txt: id x y z rx ry rz variance numObs, angles in degrees (roll, pitch, yaw as
      // tf composes them), the variance of an installed marker's position (the installation tolerance).
      const double variance = o.position_sd * o.position_sd;
      for (const auto& m : poses) {
        char b[256];
        std::snprintf(b, sizeof b, "%d %.4f %.4f %.4f %.3f %.3f %.3f %.6g 1\n", m.code, m.position.x(), m.position.y(),
                      m.position.z(), m.rpy_deg.x(), m.rpy_deg.y(), m.rpy_deg.z(), variance);
        s += b;
      }
      break;
    }
  }
  return s;
}

}  // namespace waymark::exports
