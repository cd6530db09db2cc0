// A simulation world (SDFormat 1.9, which Gazebo reads): the floor plan's occluding layers stand as static
// walls to their heights, every marker is a thin plate at its pose textured with its printed image (the
// same image as tags-pdf, white border included), on a ground plane under a light. The
// textures are PNG files in a folder beside the world, named in it relative to the world's folder.
#include <cairo.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/base/format.hpp"
#include "core/base/text_escape.hpp"
#include "core/exports/export_plan.hpp"
#include "core/exports/tag_families.hpp"

namespace waymark::exports {
namespace {

constexpr double wall_thickness = 0.05;  // m: an outline is a wall of no thickness; the world gives it some
constexpr double plate_thickness = 0.002;
constexpr int px_per_cell = 16;  // a crisp texture: nearest-neighbour cells, no blur at any distance

// A texture: the tag's whole image (white border, black border, data), px_per_cell pixels a cell.
void write_tag_png(const TagFamily& fam, int code, const std::filesystem::path& path) {
  const int side = fam.total_width * px_per_cell;
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, side, side);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  draw_tag(cr, fam, code, 0.0, 0.0, px_per_cell);
  cairo_destroy(cr);
  base::write_via_temporary(path, [&](const std::filesystem::path& tmp) {
    if (cairo_surface_write_to_png(s, tmp.c_str()) != CAIRO_STATUS_SUCCESS)
      throw Error(path.string() + ": cannot write the texture");
  });
  cairo_surface_destroy(s);
}

std::string pose(double x, double y, double z, double roll, double pitch, double yaw) {
  return base::format("<pose>%.6f %.6f %.6f %.9f %.9f %.9f</pose>", x, y, z, roll, pitch, yaw);
}

// The world's opening: a comment saying what it holds, the light and the ground plane.
std::string world_opening(const project::Project& p, const installation::InstallationList& list) {
  std::ostringstream w;
  std::string title = p.name.empty() ? "project" : p.name;  // in a comment, where "--" may not stand
  for (auto at = title.find("--"); at != std::string::npos; at = title.find("--")) title.replace(at, 2, "- -");
  w << "<?xml version=\"1.0\"?>\n<!-- Waymark: " << base::xml_escape(title)
    << ". Plan frame = world frame, metres; markers at their installation pose, each pose the centre of its "
       "printed face (docs: Which way a marker hangs); codes of "
    << (list.family.empty() ? std::string("no family") : base::xml_escape(list.family)) << ". -->\n"
    << "<sdf version=\"1.9\">\n<world name=\"waymark\">\n"
    << "  <light type=\"directional\" name=\"sun\"><cast_shadows>false</cast_shadows>" << pose(0, 0, 50, 0, 0, 0)
    << "<diffuse>0.9 0.9 0.9 1</diffuse><specular>0.1 0.1 0.1 1</specular><direction>-0.3 0.2 -1</direction></light>\n"
    << "  <model name=\"ground\"><static>true</static><link name=\"link\">"
       "<collision name=\"collision\"><geometry><plane><normal>0 0 1</normal><size>1000 1000</size></plane></geometry>"
       "</collision><visual name=\"visual\"><geometry><plane><normal>0 0 1</normal><size>1000 1000</size></plane>"
       "</geometry><material><diffuse>0.7 0.7 0.7 1</diffuse></material></visual></link></model>\n";
  return w.str();
}

// The occluders: each segment of an occluding layer's outlines a box, to the layer's height (else the
// ceiling's: a full-height wall). Returns how many.
int write_walls(const project::Project& p, double ceiling, std::ostream& w) {
  int walls = 0;
  if (!p.floorplan) return walls;
  std::ostringstream links;
  for (const auto& layer : p.floorplan->layers) {
    if (!layer.occludes) continue;
    const double h = layer.height.value_or(ceiling);
    for (const auto& line : layer.outlines)
      for (size_t i = 1; i < line.size(); ++i) {
        const Eigen::Vector2d a = line[i - 1], b = line[i], m = 0.5 * (a + b);
        const double len = (b - a).norm();
        if (len < 1e-6) continue;
        const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
        const std::string box = base::format("<geometry><box><size>%.6f %.6f %.6f</size></box></geometry>",
                                             len + wall_thickness, wall_thickness, h);
        links << "    <link name=\"wall_" << walls << "\">" << pose(m.x(), m.y(), 0.5 * h, 0, 0, yaw)
              << "<collision name=\"collision\">" << box << "</collision><visual name=\"visual\">" << box
              << "<material><diffuse>0.55 0.5 0.45 1</diffuse></material></visual></link>\n";
        ++walls;
      }
  }
  if (walls > 0) w << "  <model name=\"occluders\"><static>true</static>\n" << links.str() << "  </model>\n";
  return walls;
}

// Every marker a plate `plate` m square, textured with its image (written into `textures`, named in the
// world relative to the world's folder) when `fam` draws it. Returns how many.
size_t write_plates(const project::Project& p, const installation::InstallationList& list,
                    const std::optional<TagFamily>& fam, double plate, const std::filesystem::path& textures,
                    const std::filesystem::path& folder, std::ostream& w) {
  const auto poses = marker_poses(p, list);
  std::vector<std::string> frames;
  for (const auto& m : poses) frames.push_back(tf_frame_name(m.name));
  for (size_t k = 0; k < poses.size(); ++k) {
    const MarkerPose& m = poses[k];
    const std::string name = "marker_" + frames[k] + "_" + std::to_string(k + 1);  // unique: k is the number
    std::string material = "<material><diffuse>0.9 0.9 0.9 1</diffuse>";
    if (fam && m.code >= 0 && m.code < fam->codes) {
      const std::string png = frames[k] + "_" + std::to_string(k + 1) + ".png";
      write_tag_png(*fam, m.code, textures / png);
      material += "<pbr><metal><albedo_map>" + base::xml_escape(folder.filename().string() + "/" + png) +
                  "</albedo_map></metal></pbr>";
    }
    material += "</material>";
    // A plate in the marker frame (its z out of the printed face), its face at the marker's pose: the plate's
    // centre half its thickness behind the face.
    const double roll = m.rpy_deg.x() * std::numbers::pi / 180.0, yaw = m.rpy_deg.z() * std::numbers::pi / 180.0;
    const Eigen::Vector3d c = m.position - 0.5 * plate_thickness * m.R.col(2);
    w << "  <model name=\"" << base::xml_escape(name) << "\"><static>true</static>"
      << pose(c.x(), c.y(), c.z(), roll, 0, yaw) << "<link name=\"link\"><visual name=\"visual\">"
      << base::format("<geometry><box><size>%.6f %.6f %.6f</size></box></geometry>", plate, plate, plate_thickness)
      << material << "</visual></link></model>\n";
  }
  return poses.size();
}

}  // namespace

namespace detail {

std::filesystem::path sdf_texture_folder(const std::filesystem::path& out) {
  return out.parent_path() / (out.stem().string() + "_tags");
}

bool sdf_has_textures(const installation::InstallationList& list) { return tag_family(list.family).has_value(); }

std::string sdf_world(const project::Project& p, const installation::InstallationList& list, double ceiling,
                      const std::filesystem::path& textures, const std::filesystem::path& out,
                      std::vector<std::string>& notes) {
  if (!list.marker_size || !(*list.marker_size > 0.0))
    throw Error(
        "/robot/marker_size: the world's marker plates need their size: set it in the project or give "
        "--marker-size");
  const std::optional<TagFamily> fam = textures.empty() ? std::nullopt : tag_family(list.family);
  const std::filesystem::path folder = sdf_texture_folder(out);
  if (!fam)
    notes.push_back("the marker plates are plain: \"" + list.family +
                    "\" is neither an AprilTag family nor an ArUco dictionary, so there is no image to draw");
  // The plate is the printed image: the black border edge is the marker's size, the white border around.
  const double plate = fam ? *list.marker_size * fam->total_width / fam->width_at_border : *list.marker_size;

  std::ostringstream w;
  w << world_opening(p, list);
  const int walls = write_walls(p, ceiling, w);
  const size_t plates = write_plates(p, list, fam, plate, textures, folder, w);
  w << "</world>\n</sdf>\n";
  notes.push_back(base::format("%zu marker plates, %d wall segments%s", plates, walls,
                               fam ? (", textures in " + folder.filename().string() + "/").c_str() : ""));
  return w.str();
}

}  // namespace detail
}  // namespace waymark::exports
