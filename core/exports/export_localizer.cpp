// Marker maps for the localizers that read the markers back: apriltag_ros (ROS 1 tags.yaml with its
// settings.yaml, ROS 2 node parameters with a launch file of static transforms) and UbiquityRobotics'
// fiducial_slam (map.txt). Each marker's pose comes from the plan: its position, its height and, for a
// marker above the sensor (on the ceiling), a face turned down, with the marker's yaw when the plan has one.
// Every one of these readers keeps one marker per code, so a plan with shared codes is refused unless the
// user asks for it (a reader that tells markers apart by position).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>

#include "core/base/error.hpp"
#include "core/base/text_escape.hpp"
#include "core/exports/export_plan.hpp"

namespace waymark::exports {
namespace {

std::string num(double v, int digits = 4) {
  if (!std::isfinite(v)) throw Error("a marker pose is not finite: " + std::to_string(v));
  std::string s(static_cast<size_t>(std::snprintf(nullptr, 0, "%.*f", digits, v)), '\0');
  std::snprintf(s.data(), s.size() + 1, "%.*f", digits, v);
  if (s.find_first_not_of("-0.") == std::string::npos) s.erase(0, s[0] == '-' ? 1 : 0);
  return s;
}

installation::MarkerReader reader_of(ExportFormat f) {
  return f == ExportFormat::fiducial_slam ? installation::MarkerReader::aruco_detect
                                          : installation::MarkerReader::apriltag_ros;
}

const char* reader_name(ExportFormat f) { return installation::reader_name(reader_of(f)); }

// The families the reader detects with a code for each of `markers`, fewest codes first.
std::string readable_fits(ExportFormat f, int markers) {
  std::multimap<int, std::string> by_size;
  for (const auto& name : installation::marker_family_names()) {
    const auto fam = installation::marker_family(name);
    if (fam.size >= markers && installation::reads(reader_of(f), name)) by_size.emplace(fam.size, name);
  }
  std::string s;
  for (const auto& [size, name] : by_size) s += (s.empty() ? "" : ", ") + name + " (" + std::to_string(size) + ")";
  return s;
}

// A reader that cannot detect the plan's family is refused, naming the family that every document's reader
// detects (issue 46 point 3: one family in every document), else the one this reader does.
void check_family(const installation::InstallationList& list, ExportFormat f) {
  if (installation::reads(reader_of(f), list.family)) return;
  std::string known;
  for (const auto& name : installation::marker_family_names())
    if (installation::reads(reader_of(f), name)) known += (known.empty() ? "" : ", ") + name;
  const int n = static_cast<int>(list.rows.size());
  const auto all = installation::families_with_unique_codes(n);
  const auto reader = reader_of(f);
  const auto mine = installation::families_with_unique_codes(n, &reader);
  std::string suggest;
  if (!all.empty())
    suggest = ": choose --family " + all.front() + ", which every document's reader detects (with --save-codes so that "
              "every document uses it)";
  else if (!mine.empty())
    suggest = ": no family every reader detects has a code for each of the " + std::to_string(n) +
              " markers; for this map choose --family " + mine.front();
  // The pointer names where the plan's family is kept (--save-codes), so the message names the project too.
  throw Error("/installation/family: " + std::string(reader_name(f)) + " detects " + known + ", not \"" + list.family +
              "\"" + suggest);
}

// A localizer keeps one marker per code (fiducial_slam: fiducials[id]; apriltag_ros: one description per id).
void check_unique(const installation::InstallationList& list, ExportFormat f, const LocalizerOptions& o) {
  if (!list.codes.reused || o.reuse_codes) return;
  const int n = static_cast<int>(list.rows.size());
  const auto sharing = installation::markers_sharing_codes(list.codes);
  std::map<int, int> users;
  for (const auto& r : list.rows) ++users[r.code];
  const auto shared = std::count_if(users.begin(), users.end(), [](const auto& u) { return u.second > 1; });
  const std::string fits = readable_fits(f, n);
  throw Error(std::to_string(sharing.size()) + " of " + std::to_string(n) + " markers share " +
              std::to_string(shared) + (shared == 1 ? " code" : " codes") + " of " + list.family + " (" +
              std::to_string(users.size()) + " codes in use, e.g. by " + sharing.front() + "): " + reader_name(f) +
              " keeps one marker per code, so the others would be lost. " +
              (fits.empty() ? std::string("No family it reads has a code for every marker")
                            : "Families that give every marker its own code: " + fits +
                                  " (--family F, with --save-codes so that every document uses them)") +
              "; --reuse-codes writes the shared codes anyway, for a reader that tells markers apart by position");
}

// A TF frame name: letters, digits and '_' (tf2 rejects a leading '/', and spaces break launch arguments),
// made unique by a suffix where two ids map to the same name.
std::vector<std::string> frame_names(const std::vector<MarkerPose>& poses) {
  std::vector<std::string> out;
  std::set<std::string> used;
  for (const auto& m : poses) {
    std::string s = tf_frame_name(m.name);
    std::string unique = s;
    for (int k = 2; used.count(unique); ++k) unique = s + "_" + std::to_string(k);
    used.insert(unique);
    out.push_back(unique);
  }
  return out;
}

std::string apriltag_ros1(const project::Project& p, const installation::InstallationList& list,
                          const std::vector<MarkerPose>& poses, const std::vector<std::string>& frames,
                          double marker_size) {
  // ROS 1 apriltag_ros config/tags.yaml: each tag alone, and the whole map as one bundle whose frame
  // is the plan's (x east, y north, z up; metres).
  std::string s =
      "# apriltag_ros tags.yaml from Waymark: " + std::to_string(poses.size()) + " tags of " + num(marker_size) +
      " m; the family is in settings.yaml (tag_family: " + installation::apriltag_library_name(list.family) +
      ")\nstandalone_tags:\n  [\n";
  for (size_t k = 0; k < poses.size(); ++k)
    s += "    {id: " + std::to_string(poses[k].code) + ", size: " + num(marker_size) + ", name: " + base::yaml_quoted(frames[k]) +
         "},\n";
  s += "  ]\ntag_bundles:\n  [\n    {\n      name: " + base::yaml_quoted(tf_frame_name(p.name.empty() ? "waymark" : p.name)) +
       ",\n      layout:\n        [\n";
  for (const auto& m : poses)
    s += "          {id: " + std::to_string(m.code) + ", size: " + num(marker_size) + ", x: " + num(m.position.x()) +
         ", y: " + num(m.position.y()) + ", z: " + num(m.position.z()) + ", qw: " + num(m.q.w()) +
         ", qx: " + num(m.q.x()) + ", qy: " + num(m.q.y()) + ", qz: " + num(m.q.z()) + "},\n";
  return s + "        ]\n    }\n  ]\n";
}

// ROS 1 apriltag_ros config/settings.yaml: the detector reads its family here, not from tags.yaml.
std::string apriltag_ros1_settings(const installation::InstallationList& list) {
  return "# apriltag_ros settings.yaml from Waymark, beside tags.yaml\ntag_family: '" +
         installation::apriltag_library_name(list.family) +
         "'\ntag_threads: 2\ntag_decimate: 1.0\ntag_blur: 0.0\ntag_refine_edges: 1\ntag_debug: 0\n"
         "max_hamming_dist: 2\npublish_tf: true\ntransport_hint: \"raw\"\n";
}

std::string parameter_key(const std::string& node_name) {
  if (node_name.empty()) return "/**";
  const std::string n = node_name[0] == '/' ? node_name : "/" + node_name;
  // rcl's parameter file takes a fully qualified node name: /namespace/.../node, each token a ROS name.
  bool ok = n.size() > 1 && n.back() != '/';
  for (size_t i = 1; ok && i < n.size(); ++i) {
    const char c = n[i];
    ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || (c == '/' && n[i - 1] != '/');
    if (ok && std::isdigit(static_cast<unsigned char>(c)) && n[i - 1] == '/') ok = false;
  }
  if (!ok && n != "/**")
    throw Error("--node-name \"" + node_name +
                "\" is not a ROS node name: tokens of letters, digits and '_' separated by '/', none starting with a "
                "digit (e.g. /apriltag/apriltag)");
  return n;
}

std::string apriltag_ros2(const installation::InstallationList& list, const std::vector<MarkerPose>& poses,
                          const std::vector<std::string>& frames, double marker_size, const LocalizerOptions& o) {
  // ROS 2 apriltag_ros node parameters. The detector publishes camera -> FRAME_detected; the launch file
  // beside this one publishes map -> FRAME. (One frame with both parents would break TF.)
  std::string ids, names, sizes;
  for (size_t k = 0; k < poses.size(); ++k) {
    ids += (ids.empty() ? "" : ", ") + std::to_string(poses[k].code);
    names += (names.empty() ? "" : ", ") + base::yaml_quoted(frames[k] + "_detected");
    sizes += (sizes.empty() ? "" : ", ") + num(marker_size);
  }
  return "# apriltag_ros (ROS 2) parameters from Waymark: " + std::to_string(poses.size()) + " tags of " +
         num(marker_size) + " m\n" + parameter_key(o.node_name) + ":\n  ros__parameters:\n    family: \"" +
         installation::apriltag_library_name(list.family).substr(3) + "\"\n    size: " + num(marker_size) +
         "\n    tag:\n      ids: [" + ids + "]\n      frames: [" + names + "]\n      sizes: [" + sizes + "]\n";
}

// A ROS 2 launch file (XML) with a static transform map -> FRAME for every marker, from tf2_ros.
std::string static_transforms_launch(const std::vector<MarkerPose>& poses, const std::vector<std::string>& frames,
                                     const LocalizerOptions& o) {
  const std::string map = tf_frame_name(o.map_frame.empty() ? "map" : o.map_frame);
  std::string s = "<?xml version=\"1.0\"?>\n<!-- Waymark: " + map + " -> marker for each of " +
                  std::to_string(poses.size()) + " markers; ros2 launch this file -->\n<launch>\n";
  for (size_t k = 0; k < poses.size(); ++k) {
    const auto& m = poses[k];
    s += "  <node pkg=\"tf2_ros\" exec=\"static_transform_publisher\" name=\"" + base::xml_escape("tf_" + frames[k]) +
         "\" args=\"--x " + num(m.position.x()) + " --y " + num(m.position.y()) + " --z " + num(m.position.z()) +
         " --qx " + num(m.q.x(), 6) + " --qy " + num(m.q.y(), 6) + " --qz " + num(m.q.z(), 6) + " --qw " +
         num(m.q.w(), 6) + " --frame-id " + base::xml_escape(map) + " --child-frame-id " + base::xml_escape(frames[k]) +
         "\"/>\n";
  }
  return s + "</launch>\n";
}

std::string fiducial_slam(const std::vector<MarkerPose>& poses, const LocalizerOptions& o) {
  // fiducial_slam map.txt: id x y z rx ry rz variance numObs, angles in degrees (roll, pitch, yaw as
  // tf composes them), the variance of an installed marker's position (the installation tolerance).
  const double variance = o.position_sd * o.position_sd;
  std::string s;
  for (const auto& m : poses)
    s += std::to_string(m.code) + " " + num(m.position.x()) + " " + num(m.position.y()) + " " + num(m.position.z()) +
         " " + num(m.rpy_deg.x(), 3) + " " + num(m.rpy_deg.y(), 3) + " " + num(m.rpy_deg.z(), 3) + " " +
         num(variance, 8) + " 1\n";
  return s;
}

// A ROS 1 launch file beside map.txt: aruco_detect with the markers' dictionary and side (its fiducial_len,
// 0.14 m when not set, scales every pose it measures), and fiducial_slam reading this map. Without a known
// side the argument has no default, so roslaunch asks for it rather than assume 0.14 m.
std::string fiducial_slam_launch(const installation::InstallationList& list, const std::filesystem::path& map) {
  const double side = list.marker_size.value_or(0.0);
  const std::string len = side > 0.0 ? " default=\"" + num(side) + "\"" : std::string();
  return "<?xml version=\"1.0\"?>\n<!-- Waymark: aruco_detect and fiducial_slam for " + std::to_string(list.rows.size()) +
         " markers of " + list.family + (side > 0.0 ? ", " + num(side) + " m a side" : std::string(", side not known")) +
         "; roslaunch this file" + (side > 0.0 ? "" : " fiducial_len:=SIDE_IN_METRES") +
         " -->\n<launch>\n  <arg name=\"fiducial_len\"" + len +
         "/>\n  <node pkg=\"aruco_detect\" type=\"aruco_detect\" name=\"aruco_detect\">\n"
         "    <param name=\"dictionary\" value=\"" +
         std::to_string(installation::opencv_dictionary(list.family)) +
         "\"/>\n    <param name=\"fiducial_len\" value=\"$(arg fiducial_len)\"/>\n"
         "    <param name=\"do_pose_estimation\" value=\"true\"/>\n  </node>\n"
         "  <node pkg=\"fiducial_slam\" type=\"fiducial_slam\" name=\"fiducial_slam\">\n"
         "    <param name=\"map_file\" value=\"$(dirname)/" +
         base::xml_escape(map.filename().string()) + "\"/>\n  </node>\n</launch>\n";
}

}  // namespace

std::filesystem::path fiducial_slam_launch_path(const std::filesystem::path& map) {
  auto p = map;
  return p.replace_filename(map.stem().string() + "_fiducials.launch");
}

std::string tf_frame_name(const std::string& id) {
  std::string s;
  for (unsigned char c : id) s += std::isalnum(c) ? static_cast<char>(c) : '_';
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s = "m_" + s;
  return s;
}

std::vector<MarkerPose> marker_poses(const project::Project& p, const installation::InstallationList& list) {
  std::vector<MarkerPose> out;
  for (const auto& r : list.rows) {
    MarkerPose m;
    m.code = r.code;
    m.name = r.id;
    // The one pose of installation_list: the face's centre, R = Rz(yaw) Rx(roll) with roll pi (face down),
    // pi/2 (vertical) or 0 (face up).
    m.position = {r.x, r.y, r.z};
    m.facing = r.facing;
    m.R = installation::marker_rotation(r);
    const double roll = r.facing == installation::Facing::down       ? 180.0
                        : r.facing == installation::Facing::vertical ? 90.0
                                                                     : 0.0;
    m.rpy_deg = {roll, 0.0, r.yaw * 180.0 / std::numbers::pi};
    m.q = Eigen::AngleAxisd(r.yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(roll * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX());
    out.push_back(m);
  }
  return out;
}

std::vector<LocalizerFile> localizer_files(const project::Project& p, const installation::InstallationList& list,
                                           ExportFormat f, const LocalizerOptions& o,
                                           const std::filesystem::path& path) {
  const double marker_size = list.marker_size.value_or(0.0);
  check_family(list, f);
  check_unique(list, f, o);
  if (f != ExportFormat::fiducial_slam && !(marker_size > 0.0))
    throw Error("/robot/marker_size: apriltag_ros needs the tags' size: set it in the project or give --marker-size");
  const auto poses = marker_poses(p, list);
  const auto frames = frame_names(poses);
  std::vector<LocalizerFile> out;
  switch (f) {
    case ExportFormat::apriltag_ros:
      out.push_back({path, apriltag_ros1(p, list, poses, frames, marker_size)});
      out.push_back({path.parent_path() / "settings.yaml", apriltag_ros1_settings(list)});
      break;
    case ExportFormat::apriltag_ros2: {
      out.push_back({path, apriltag_ros2(list, poses, frames, marker_size, o)});
      auto launch = path;
      launch.replace_filename(path.stem().string() + "_tf.launch.xml");
      out.push_back({launch, static_transforms_launch(poses, frames, o)});
      break;
    }
    default:
      out.push_back({path, fiducial_slam(poses, o)});
      if (o.launch_beside) out.push_back({fiducial_slam_launch_path(path), fiducial_slam_launch(list, path)});
      break;
  }
  for (size_t k = 1; k < out.size(); ++k)
    if (out[k].path == path)
      throw Error(path.string() + ": the companion file " + out[k].path.string() + " has the same name");
  return out;
}

std::string localizer_map(const project::Project& p, const installation::InstallationList& list, ExportFormat f,
                          const LocalizerOptions& o) {
  return localizer_files(p, list, f, o, "map").front().text;
}

std::vector<std::string> localizer_notes(const installation::InstallationList& list, ExportFormat f,
                                         const LocalizerOptions& o) {
  std::vector<std::string> n;
  if (list.codes.reused && o.reuse_codes)
    n.push_back(std::string("--reuse-codes: ") + reader_name(f) +
                " keeps one marker per code; this map is only for a reader that tells markers apart by position");
  if (f == ExportFormat::fiducial_slam)
    if (const int d = installation::opencv_dictionary(list.family); d >= 0)
      n.push_back("aruco_detect reads " + list.family + " with its parameters dictionary: " + std::to_string(d) +
                  " and fiducial_len: " +
                  (list.marker_size ? num(*list.marker_size) + " (the markers' side, m)"
                                    : std::string("the markers' side in metres (not known: set robot.marker_size or "
                                                  "give --marker-size; its default 0.14 scales every pose)")));
  if (f == ExportFormat::apriltag_ros2)
    n.push_back("the detector publishes camera -> FRAME_detected, the launch file map -> FRAME for every marker");
  return n;
}

}  // namespace waymark::exports
