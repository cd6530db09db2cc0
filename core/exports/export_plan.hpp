#pragma once
// Plans out: one entry point for every installation export, so the CLI and the editor make the same call.
//   csv, json  the installation list (installation_list.hpp)
//   svg, pdf   the printable plan (plan_sheet.hpp drawn by cairo_sink.hpp)
//   tags-pdf   the markers themselves, printed at their size from libapriltag or OpenCV (export_tags.cpp)
//   dxf        the scene's world geometry on CAD layers MARKERS, ROUTES, ZONES, FOV, FLOORPLAN (dxflib)
//   gltf, glb  the ceiling with the markers for BIM viewers (assimp's exporter)
//   sdf        a Gazebo world: the occluders as walls, the markers as textured plates (export_sdf.cpp)
//   nav350     a SICK NAV350 reflector layout
//   apriltag-ros, apriltag-ros2, fiducial-slam  marker maps for the localizers (export_localizer.cpp)
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/base/output_set.hpp"
#include "core/estimation/analysis.hpp"
#include "core/installation/installation_list.hpp"
#include "core/project/project.hpp"
#include "core/sheet/plan_sheet.hpp"

namespace waymark::exports {

enum class ExportFormat {
  csv,
  json,
  svg,
  pdf,
  tags_pdf,
  sdf,
  dxf,
  gltf,
  glb,
  nav350,
  apriltag_ros,
  apriltag_ros2,
  fiducial_slam
};

struct FormatInfo {
  ExportFormat format;
  const char* name;       // as --format takes it
  const char* extension;  // of the file it writes
};
// Every format, in the order the command line and the editor list them.
inline constexpr FormatInfo export_formats[] = {{ExportFormat::csv, "csv", ".csv"},
                                                {ExportFormat::json, "json", ".json"},
                                                {ExportFormat::svg, "svg", ".svg"},
                                                {ExportFormat::pdf, "pdf", ".pdf"},
                                                {ExportFormat::tags_pdf, "tags-pdf", ".pdf"},
                                                {ExportFormat::dxf, "dxf", ".dxf"},
                                                {ExportFormat::gltf, "gltf", ".gltf"},
                                                {ExportFormat::glb, "glb", ".glb"},
                                                {ExportFormat::sdf, "sdf", ".sdf"},
                                                {ExportFormat::nav350, "nav350", ".txt"},
                                                {ExportFormat::apriltag_ros, "apriltag-ros", ".yaml"},
                                                {ExportFormat::apriltag_ros2, "apriltag-ros2", ".yaml"},
                                                {ExportFormat::fiducial_slam, "fiducial-slam", ".txt"}};

// Throws waymark::Error listing the formats.
ExportFormat parse_export_format(const std::string& s);
// The CSV list's notes beside it: plan.csv -> plan_notes.txt.
std::filesystem::path csv_notes_path(const std::filesystem::path& csv);
// Formats that write files beside the one named (a buffer, textures, settings, a launch file): never to stdout.
inline bool writes_companions(ExportFormat f) {
  return f == ExportFormat::gltf || f == ExportFormat::sdf || f == ExportFormat::apriltag_ros ||
         f == ExportFormat::apriltag_ros2;
}

struct Nav350Options {
  int type = 1;           // reflector type as the NAV350 layout expects it: 1 flat, 2 cylindrical
  int subtype = 1;        // e.g. the foil (flat) or the mounting (cylindrical)
  double size_mm = 80.0;  // width of a flat reflector or diameter of a cylinder
  int layer = 0;
};

struct DxfOptions {
  bool millimetres = false;  // drawing units mm ($INSUNITS 4), as CAD users plot at 1:100; else m (6)
  bool fov = false;
};

struct LocalizerOptions {
  double position_sd = 0.005;     // m, fiducial_slam's variance is its square (placement's tolerance)
  bool reuse_codes = false;       // write shared codes anyway: only for a reader that tells markers apart by position
  std::string node_name;          // ROS 2: the node the parameters are for, e.g. /apriltag/apriltag; empty: every node
  std::string map_frame = "map";  // ROS 2: the parent of the markers' static transforms
  bool launch_beside = true;      // fiducial_slam: STEM_fiducials.launch beside the map; false (stdout): none
};

struct ExportOptions {
  sheet::SheetOptions sheet;             // paper, scale, fov, and the installation options (family, reference points)
  std::optional<double> ceiling_height;  // glTF: else the floor plan's, else the highest marker, else 4 m
  Nav350Options nav350;
  LocalizerOptions localizer;
  DxfOptions dxf;  // its fov follows sheet.fov
  installation::CsvOptions csv;
};

struct ExportReport {
  std::filesystem::path path;
  std::vector<std::filesystem::path> companions;  // written beside path (ROS settings, a launch file)
  installation::CodeTable codes;                  // the marker codes used; codes.changed: worth storing in the project
  std::vector<std::string> notes;                 // things the user should know (clipped drawing, ...)
};

// Writes `path` atomically (temporary name, then rename); throws waymark::Error naming the file.
// `analysis` may be null: it is computed where a format shows it (svg, pdf).
ExportReport export_plan(const project::Project& p, ExportFormat f, const std::filesystem::path& path,
                         const ExportOptions& o = {}, const estimation::ProjectAnalysis* analysis = nullptr);

namespace detail {
// The writers behind export_plan; each writes `tmp`.
void write_plan_pdf(const sheet::Sheet& sheet, const std::filesystem::path& tmp);
void write_tags_pdf(const project::Project& p, const installation::InstallationList& list, sheet::Paper paper,
                    const std::filesystem::path& tmp, std::vector<std::string>& notes);
// The drawing's text; dxflib writes `scratch` first. Throws, naming `out`, when dxflib's write was cut short.
std::string plan_dxf(const project::Project& p, const installation::InstallationList& list, const DxfOptions& o,
                     const std::filesystem::path& scratch, const std::filesystem::path& out);
// The .gltf's buffer, beside `out` under its name (scene.gltf, scene: scene.bin).
std::filesystem::path gltf_buffer_path(const std::filesystem::path& out);
// Stages the scene (and a .gltf's buffer, declared as gltf_buffer_path(out)) in `outputs`.
void write_plan_gltf(const project::Project& p, const installation::InstallationList& list, double ceiling,
                     bool binary, base::OutputSet& outputs, const std::filesystem::path& out);
// The folder of the world's marker textures: OUT_STEM_tags beside `out`.
std::filesystem::path sdf_texture_folder(const std::filesystem::path& out);
// A Gazebo world's text; the markers' textures go into `textures` (staged for sdf_texture_folder(out)), or
// nowhere when `textures` is empty (the plates are plain).
std::string sdf_world(const project::Project& p, const installation::InstallationList& list, double ceiling,
                      const std::filesystem::path& textures, const std::filesystem::path& out,
                      std::vector<std::string>& notes);
// Whether sdf_world draws the plates' images: the family is one Waymark can draw.
bool sdf_has_textures(const installation::InstallationList& list);
std::string nav350_layout(const installation::InstallationList& list, const Nav350Options& o);
std::vector<std::string> nav350_notes(const project::Project& p, const installation::InstallationList& list);
}  // namespace detail

// A marker's pose in the plan's frame, as the localizers take it.
struct MarkerPose {
  int code = -1;
  std::string name;  // the landmark id: the frame name
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  installation::Facing facing = installation::Facing::up;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();    // installation::marker_rotation: the marker frame's axes
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();  // roll, pitch, yaw (R = Rz Ry Rx)
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};
std::vector<MarkerPose> marker_poses(const project::Project& p, const installation::InstallationList& list);
// A localizer's files: the map at `path`, then its companions (ROS 1: settings.yaml beside it, which
// names the family; ROS 2: STEM_tf.launch.xml, the static transforms map -> marker; fiducial_slam:
// fiducial_slam_launch_path). Throws
// waymark::Error for a family the localizer cannot read, codes shared by two markers (unless
// o.reuse_codes), a tag size that is not known or a bad node name.
struct LocalizerFile {
  std::filesystem::path path;
  std::string text;
};
std::vector<LocalizerFile> localizer_files(const project::Project& p, const installation::InstallationList& list,
                                           ExportFormat f, const LocalizerOptions& o,
                                           const std::filesystem::path& path);
// The map's text alone (the first of localizer_files).
std::string localizer_map(const project::Project& p, const installation::InstallationList& list, ExportFormat f,
                          const LocalizerOptions& o);
// What the user of a localizer export should know: the dictionary aruco_detect needs, the frames.
std::vector<std::string> localizer_notes(const installation::InstallationList& list, ExportFormat f,
                                         const LocalizerOptions& o);
// fiducial_slam's companion: the ROS 1 launch file of aruco_detect (dictionary, fiducial_len) and
// fiducial_slam (map_file) beside map.txt: map.txt -> map_fiducials.launch.
std::filesystem::path fiducial_slam_launch_path(const std::filesystem::path& map);
// A landmark id as a TF frame name: letters, digits and '_', never starting with a digit.
std::string tf_frame_name(const std::string& id);

}  // namespace waymark::exports
