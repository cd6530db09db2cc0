#pragma once
// The project's floor plan, typed: the file it came from (relative to the project file), how it is placed
// in the world, how opaque it is drawn, and its layers with their outlines, cached in world metres so that
// no sink needs to import the file again. Parsed once when the project is read (project_file.cpp), with
// the JSON pointer of a bad value in its error; keys it does not know are kept and written back.
//   "floorplan": { "path": "hall.dxf", "kind": "model" | "raster", "units": "mm", "up": "z",
//                  "transform": { "scale", "rotation_deg", "origin": [x, y], "flip_y" }, "opacity": 0.5,
//                  "ceiling_height": m, "cut_height": m, "raster": { "width", "height", "p1", "p2",
//                  "distance_m" }, "notes": [...],
//                  "layers": [ { "name": "WALLS", "outlines": [[[x, y], ...], ...] }, ... ] }
// Format version 1 kept the outlines in one list ("outlines") and the names of the DXF layers read
// ("layers": ["WALLS"]); such a section reads as one layer.
#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/base/json_reader.hpp"
#include "core/model/occluders.hpp"

namespace waymark::project {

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
  friend bool operator==(const PlanTransform&, const PlanTransform&) = default;
};

// A raster plan placed by two clicked pixels and their real distance (as RTLS planning tools do).
struct RasterPlacement {
  int width = 0, height = 0;                                                   // px
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero(), p2 = Eigen::Vector2d::Zero();  // clicked pixels
  double distance_m = 0.0;                                                     // between them, real
  friend bool operator==(const RasterPlacement&, const RasterPlacement&) = default;
};

using Outline = std::vector<Eigen::Vector2d>;  // world m; closed when its ends meet

// One layer of the plan: a DXF layer, the occupied cells of a ROS map, the walls of a model, the frame
// of an image.
struct PlanLayer {
  std::string name;
  std::vector<Outline> outlines;
  // Line of sight (docs/model.md): whether the layer's outlines block sight lines, and how high they stand
  // (empty: full height, blocking every sight line). A closed outline is a footprint (a rack, a column),
  // an open one a wall of no thickness.
  bool occludes = false;
  std::optional<double> height{};
  bool sight_given = false;  // the file said whether it occludes (else: a project from before line of sight)
  nlohmann::json extra = nlohmann::json::object();  // keys this build does not know, verbatim
  friend bool operator==(const PlanLayer&, const PlanLayer&) = default;
};

struct Floorplan {
  std::string path;  // as written in the project: relative to the project file where possible
  FloorplanKind kind = FloorplanKind::model;
  std::string units = "m";  // mm, cm, m, inch (models); "px" for images
  std::string up = "y";     // the model's vertical axis: y (assimp's convention) or z
  PlanTransform transform;
  double opacity = 0.5;
  std::optional<double> ceiling_height;  // m above the model's floor, from its extent
  std::optional<double> cut_height;      // m above the floor where 3-D walls were cut
  std::optional<RasterPlacement> raster;
  std::vector<PlanLayer> layers;
  std::vector<std::string> notes;                   // what the import could not read, for the user
  nlohmann::json extra = nlohmann::json::object();  // keys this build does not know, verbatim

  std::size_t outline_count() const;
  std::size_t point_count() const;
  // Every layer's outlines, in layer order (what the sinks draw).
  std::vector<Outline> all_outlines() const;
  // The layers' names, in order ("WALLS, RACKS").
  std::vector<std::string> layer_names() const;
  // The outlines of the layers that occlude, with their heights, in world m (exactly what the analysis uses).
  std::vector<model::Occluder> occluders() const;
  friend bool operator==(const Floorplan&, const Floorplan&) = default;
};

// The marker codes the installer prints (core/installation/marker_codes.hpp assigns them), kept so that markers that
// stay keep their code: "installation": { "family": "aruco_4x4_50", "codes": { "<landmark id>": code } }.
struct MarkerCodes {
  std::string family;
  std::map<std::string, int> codes;  // landmark id -> code
  friend bool operator==(const MarkerCodes&, const MarkerCodes&) = default;
};

// Whether a layer's name says it holds walls (WALL, WAND, MUR, PARED, in any case): they block at full height
// by default, and their closed outlines are rooms, not solid footprints.
bool wall_like(const std::string& layer_name);

// `r` reads the section (r's pointer is "/floorplan"); throws waymark::Error "<source>: /floorplan/...".
// A version-1 section's "installation" (the code table lived there) goes to `codes`.
Floorplan read_floorplan(base::JsonReader& r, std::optional<MarkerCodes>* codes = nullptr);
nlohmann::json floorplan_json(const Floorplan& f);

MarkerCodes read_marker_codes(base::JsonReader& r);
nlohmann::json marker_codes_json(const MarkerCodes& c);

}  // namespace waymark::project
