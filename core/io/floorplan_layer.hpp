#pragma once
// The floor plan as a layer of the project: the file it came from (relative to the project file), how it
// is placed in the world, how opaque it is drawn, and the outlines it gave, cached in world metres so the
// scene (core/scene/input.hpp reads "outlines") needs no re-import. The project's "floorplan" section is
// this feature's own: it is parsed and written here only.
#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/primitives.hpp"

namespace waymark::io {

enum class FloorplanKind { model, raster };

// Plan coordinates (model units or image pixels) -> world metres: p_world = origin + R(rotation) * S * p.
// S = diag(scale, scale) for models; diag(scale, -scale) for images, whose y axis points down.
struct PlanTransform {
  double scale = 1.0;                                // metres per plan unit (or per pixel)
  double rotation_deg = 0.0;                         // counter-clockwise
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // where the plan's (0, 0) lands, world m
  bool flip_y = false;                               // images
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
  Eigen::Vector2d inverse(const Eigen::Vector2d& w) const;
  // The placement after the placed plan is turned by `angle` (rad, counter-clockwise) and scaled by
  // `factor` about the world point `pivot`, then moved by `delta` (m): the plan drawn on the canvas.
  PlanTransform moved(const Eigen::Vector2d& delta, double angle, double factor, const Eigen::Vector2d& pivot) const;
};

// A raster plan placed by two clicked pixels and their real distance (as RTLS planning tools do).
struct RasterPlacement {
  int width = 0, height = 0;                                                   // px
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero(), p2 = Eigen::Vector2d::Zero();  // clicked pixels
  double distance_m = 0.0;                                                     // between them, real
};

struct FloorplanLayer {
  std::string path;  // as written in the project: relative to the project file where possible
  FloorplanKind kind = FloorplanKind::model;
  std::string units = "m";          // mm, cm, m, inch (models); "px" for images
  std::string up = "y";             // the model's vertical axis: y (assimp's convention) or z
  std::vector<std::string> layers;  // DXF: the layers read (upper case); empty: all
  PlanTransform transform;
  double opacity = 0.5;
  std::optional<double> ceiling_height;  // m above the model's floor, from its extent
  std::optional<double> cut_height;      // m above the floor where 3-D walls were cut
  std::optional<RasterPlacement> raster;
  std::vector<std::vector<Eigen::Vector2d>> outlines;  // world m
  std::vector<std::string> notes;                      // what the import could not read, for the user
  // ROS maps, when asked: the occupied cells as rectangles in world m (not stored in the layer).
  std::vector<std::vector<Eigen::Vector2d>> occupied;
};

// Throws waymark::Error "<source>: /floorplan/...: <problem>".
FloorplanLayer parse_floorplan(const nlohmann::json& section, const std::string& source,
                               std::vector<std::string>* warnings = nullptr);
// Writes the layer; keys the layer does not own (e.g. "installation", the marker code table) are kept
// from `previous`.
nlohmann::json floorplan_json(const FloorplanLayer& layer, const nlohmann::json& previous = nlohmann::json::object());

// The layer's file as it is stored relative to `project_file`'s folder (absolute when on another root).
std::string relative_to_project(const std::filesystem::path& file, const std::filesystem::path& project_file);
std::filesystem::path resolve_from_project(const std::string& stored, const std::filesystem::path& project_file);

// A raster plan's pixels laid where its transform puts them, for every sink that draws the scene. Decoded
// once per file (path, size and modification time) and shared. Null for model plans, or when the file is
// gone or unreadable (the scene then shows the plan's frame only). With `wait` false it never blocks:
// the first call starts decoding in the background and returns null until the pixels are ready (the UI).
std::optional<scene::Picture> floorplan_picture(const nlohmann::json& section,
                                                const std::filesystem::path& project_file, bool wait = true);

// An image file's pixels for a preview (the import dialog), from the same cache; never blocks: null until
// decoded in the background, and for a file that cannot be read.
std::shared_ptr<const scene::Pixels> raster_preview(const std::filesystem::path& file);

}  // namespace waymark::io
