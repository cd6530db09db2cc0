#pragma once
// Floor plans in: CAD and BIM models through assimp (DXF, IFC, OBJ, glTF/GLB, STL, PLY and the rest it reads),
// raster plans (PNG, JPG) through stb_image, and the maps robots build (ROS map_server YAML + PGM/PNG). A 3-D model is
// cut at a height to a top view, so walls become their outlines; line drawings (DXF) are projected as they are.
//
// What a DXF gives: LINE, POLYLINE, 3DFACE and INSERT (blocks) through assimp 5.2, and LWPOLYLINE (the
// polyline of every AutoCAD since R14, which assimp 5.2 skips) read by Waymark itself, straight segments
// only. ARC, CIRCLE, ELLIPSE, SPLINE, TEXT/MTEXT, HATCH, dimensions and LWPOLYLINE bulges (arc segments)
// are NOT read; the import says so in its notes when the file contains them.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/cancel.hpp"
#include "core/base/progress.hpp"
#include "core/imports/floorplan_files.hpp"
#include "core/model/geometry.hpp"
#include "core/project/project.hpp"

namespace waymark::imports {

// Metres per unit of "mm", "cm", "m", "inch" (also "in", "ft"); throws waymark::Error listing them.
double metres_per_unit(const std::string& units);

struct FloorplanImportOptions {
  // Of a model's coordinates: mm, cm, m, inch, ft, or "auto": a DXF's $INSUNITS (metres, with a note,
  // where the header has none), metres for every other model.
  std::string units = "auto";
  // DXF: the layers to read (case-insensitive); empty: all of them, except that a drawing Waymark wrote
  // gives only its FLOORPLAN layer (its routes, zones and markers are no walls).
  std::vector<std::string> layers;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // world position of the plan's (0, 0) (raster: of p1)
  double rotation_deg = 0.0;
  double opacity = 0.5;
  std::string up = "auto";           // auto: z for DXF (a drawing's plane), y otherwise (assimp's convention)
  std::optional<double> cut_height;  // m above the model's floor; default min(1.2 m, 0.5 * model height)
  // ROS maps: also return the occupied cells as rectangles (ImportedFloorplan::occupied), for mounting.
  bool occupied_areas = false;
  // ROS maps: also return the free cells' connected parts as polygons (ImportedFloorplan::free), for areas.
  bool free_regions = false;
  // Raster plans: two pixels and their real distance in metres. Required for PNG/JPG.
  std::optional<Eigen::Vector4d> pixels;  // x1, y1, x2, y2
  std::optional<double> distance_m;
  // Line of sight (docs/model.md): the layers' heights by name (case-insensitive): "full", metres, or
  // "none" (the layer does not occlude). Layers not named: a layer named like a wall occludes at full
  // height, a model's cut walls too, the others do not.
  std::map<std::string, std::string> layer_heights;
  std::string occluder_height = "full";     // a ROS map's occupied cells: "full", metres or "none"
  std::uintmax_t max_bytes = 256ull << 20;  // files over this are refused before anything is read
  long long max_pixels = 200'000'000;       // decoded image size limit
};

// A DXF's layers with the number of entities on each (of the ENTITIES section), for choosing which to read.
// Throws waymark::Error naming the file when it cannot be read.
std::map<std::string, int> dxf_layer_counts(const std::filesystem::path& file);
// The layers the DXF's LAYER table hides, by name as written: "frozen" (flag 70 bit 1) or "off" (a negative
// colour 62). The import skips them unless --layers names them, as CAD does not draw them.
std::map<std::string, std::string> dxf_hidden_layers(const std::filesystem::path& file);

// A ROS map's outlines and occupied rectangles at most (floorplan_rosmap.cpp): a project holds no more.
inline constexpr size_t ros_max_boundary_segments = 400'000;
inline constexpr size_t ros_max_occupied_areas = 100'000;

// A ROS map's connected part of free cells (4-connected), in world m: its outer boundary and the boundaries
// of the obstacles inside it, along the cells' edges, straightened within 1.5 cells.
struct FreeRegion {
  model::Polygon outline;
  std::vector<model::Polygon> holes;
  long cells = 0;
};
// A ROS map's free parts of at least 1 m^2, largest first.
inline constexpr double ros_min_free_area = 1.0;  // m^2

// What an import gives: the plan, and for a ROS map when asked, its occupied cells as rectangles in world m
// (for forbidden mounting zones; not part of the plan) and its free parts (for free-navigation areas).
struct ImportedFloorplan {
  project::Floorplan plan;
  std::vector<project::Outline> occupied;
  std::vector<FreeRegion> free;
  std::vector<std::string> sight;  // per layer, what the import decided about its line of sight, and why
};

// Sets every layer's line of sight from `options` and the defaults above; one line per layer saying what
// it decided and why. Throws waymark::Error for a height that is no height or a layer the plan lacks.
std::vector<std::string> decide_sight(project::Floorplan& plan, const FloorplanImportOptions& options);

// Reads `file` and returns the plan (path stored as given; the caller makes it relative to the project).
// Throws waymark::Error naming the file for a missing, unreadable, too large or empty plan, and
// base::Cancelled when `cancel` is set (checked between meshes and by assimp's progress callback).
// What a floor-plan file is, by its extension (case-insensitive): an image, a ROS map's YAML, else a model
// (DXF, OBJ, ...) for assimp.
enum class FloorplanFileKind { raster, ros_map, model };
FloorplanFileKind floorplan_file_kind(const std::filesystem::path& file);

ImportedFloorplan import_floorplan(const std::filesystem::path& file, const FloorplanImportOptions& options,
                                   const base::CancelToken* cancel = nullptr, const base::ProgressFn& progress = {});

// Makes `plan` the project's floor plan, its path relative to `project_file`. Nothing else changes.
void attach_floorplan(project::Project& p, project::Floorplan plan, const std::filesystem::path& project_file);

// Moves, turns or scales the project's floor plan after its import: the layer gets `t` (its flip kept) and
// its outlines follow. Throws waymark::Error when there is no floor plan or `t` is not a placement.
void place_floorplan(project::Project& p, const project::PlanTransform& t);
// The same from `plan` as it was (a drag maps the outlines found at its press, so that rounding never adds
// up over its frames).
void place_floorplan(project::Project& p, project::Floorplan plan, const project::PlanTransform& t);

namespace detail {
// Models (assimp) and images (stb_image): fill the geometry part of the plan.
void import_model(const std::filesystem::path& file, const FloorplanImportOptions& o, project::Floorplan& l,
                  const base::CancelToken* cancel, const base::ProgressFn& progress);
void import_raster(const std::filesystem::path& file, const FloorplanImportOptions& o, project::Floorplan& l);
// ROS maps (nav2 / map_server YAML and its PGM or PNG): occupied cells as outlines (floorplan_rosmap.cpp).
void import_ros_map(const std::filesystem::path& yaml, const FloorplanImportOptions& o, ImportedFloorplan& l);
// An image as 8-bit grey, row 0 at the top (stb_image: PNG, JPG, BMP, TGA, PGM).
struct GreyImage {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
};
GreyImage load_grey(const std::filesystem::path& file, long long max_pixels);
// The free cells' 4-connected parts of at least min_cells cells, largest first (floorplan_free.cpp); `free`
// row-major from the bottom row, `world` maps a cell corner (column, row) to the project frame.
std::vector<FreeRegion> trace_free_regions(const std::vector<char>& free, int W, int H, long min_cells,
                                           const std::function<Eigen::Vector2d(double, double)>& world);
// Joins segments that share end points (within `tolerance`) into polylines.
std::vector<std::vector<Eigen::Vector2d>> chain_segments(
    const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& segments, double tolerance);
}  // namespace detail

}  // namespace waymark::imports
