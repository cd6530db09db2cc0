// ROS maps as floor plans: the nav2 / map_server YAML (image, resolution, origin [x, y, yaw], negate,
// occupied_thresh, free_thresh, mode trinary|scale|raw) and its PGM or PNG. Each pixel is a cell of
// `resolution` metres; the origin is the pose of the lower-left cell's corner. Occupied cells become the
// plan's outlines (the boundaries between occupied and other cells), placed in the project frame by the
// map's origin and then the import's own origin and rotation.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "core/base/error.hpp"
#include "core/base/format.hpp"
#include "core/base/input_files.hpp"
#include "core/base/json_reader.hpp"
#include "core/imports/floorplan_import.hpp"

namespace waymark::imports::detail {
namespace {

using Vec2 = Eigen::Vector2d;

struct MapYaml {
  std::string image;
  double resolution = 0.0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  bool negate = false;
  double occupied_thresh = 0.65, free_thresh = 0.196;
  std::string mode = "trinary";
};

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t\r"));
  s.erase(s.find_last_not_of(" \t\r") + 1);
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) s = s.substr(1, s.size() - 2);
  return s;
}

double number(const std::string& v, const std::string& where) {
  size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size() || !std::isfinite(x)) throw Error(where + ": expected a number, got \"" + v + "\"");
  return x;
}

// The flat YAML map_server writes: one "key: value" a line, origin as a [x, y, yaw] list.
MapYaml read_yaml(const std::filesystem::path& file) {
  base::note_input(file);
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open the map's YAML");
  MapYaml m;
  bool has_image = false, has_resolution = false, has_origin = false;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    const auto colon = line.find(':');
    if (trim(line).empty()) continue;
    const std::string where = file.string() + ": line " + std::to_string(n);
    if (colon == std::string::npos) throw Error(where + ": expected \"key: value\"");
    const std::string key = trim(line.substr(0, colon)), value = trim(line.substr(colon + 1));
    if (key == "image") {
      m.image = value, has_image = !value.empty();
    } else if (key == "resolution") {
      m.resolution = number(value, where + " (resolution)"), has_resolution = true;
    } else if (key == "origin") {
      if (value.size() < 2 || value.front() != '[' || value.back() != ']')
        throw Error(where + " (origin): expected [x, y, yaw]");
      std::stringstream ss(value.substr(1, value.size() - 2));
      std::vector<double> v;
      for (std::string item; std::getline(ss, item, ',');) v.push_back(number(trim(item), where + " (origin)"));
      if (v.size() != 3) throw Error(where + " (origin): expected [x, y, yaw], three numbers");
      m.origin = {v[0], v[1], v[2]}, has_origin = true;
    } else if (key == "negate") {
      // map_server reads an integer and negates for any but 0; YAML's booleans read as 1 and 0.
      if (value == "true" || value == "True" || value == "TRUE")
        m.negate = true;
      else if (value == "false" || value == "False" || value == "FALSE")
        m.negate = false;
      else
        m.negate = number(value, where + " (negate)") != 0.0;
    } else if (key == "occupied_thresh") {
      m.occupied_thresh = number(value, where + " (occupied_thresh)");
    } else if (key == "free_thresh") {
      m.free_thresh = number(value, where + " (free_thresh)");
    } else if (key == "mode") {
      m.mode = value;
    }
  }
  const std::string f = file.string();
  if (!has_image) throw Error(f + ": the map's YAML names no image");
  // 0.1 mm at the finest: finer cells are no map a robot drives by, and at 1,000 km from the origin
  // they would fall below what a coordinate resolves, collapsing the outlines.
  if (!has_resolution || !(m.resolution >= 1e-4) || m.resolution > 100.0)
    throw Error(f + ": the map needs a resolution in metres per cell, from 0.0001 to 100");
  if (!has_origin) throw Error(f + ": the map needs an origin [x, y, yaw]");
  if (m.origin.head<2>().cwiseAbs().maxCoeff() > base::max_coordinate)
    throw Error(f + ": the map's origin lies farther than 1,000 km");
  if (!(m.occupied_thresh > 0.0 && m.occupied_thresh <= 1.0 && m.free_thresh >= 0.0 &&
        m.free_thresh < m.occupied_thresh))
    throw Error(f + ": expected 0 <= free_thresh < occupied_thresh <= 1");
  if (m.mode != "trinary" && m.mode != "scale" && m.mode != "raw")
    throw Error(f + ": mode must be trinary, scale or raw, got \"" + m.mode + "\"");
  return m;
}

// map_server's rule: trinary and scale read the pixel as occupancy p = (255 - v) / 255 (v / 255 when
// negated); raw reads v as a percentage.
bool occupied(unsigned char v, const MapYaml& m) {
  if (m.mode == "raw") return v <= 100 && v / 100.0 > m.occupied_thresh;
  const double p = m.negate ? v / 255.0 : (255.0 - v) / 255.0;
  return p > m.occupied_thresh;
}

// The same rule's free cells: occupancy below free_thresh (unknown cells are neither).
bool free_cell(unsigned char v, const MapYaml& m) {
  if (m.mode == "raw") return v / 100.0 < m.free_thresh;
  const double p = m.negate ? v / 255.0 : (255.0 - v) / 255.0;
  return p < m.free_thresh;
}

// The map's cells, placed in the project frame: what the outlines, the occupied rectangles and the free
// parts are read from.
struct RosCells {
  const std::filesystem::path& yaml;
  const MapYaml& m;
  const GreyImage& g;
  const FloorplanImportOptions& o;
  const int W = g.width, H = g.height;
  const Eigen::Rotation2Dd R_map{m.origin.z()}, R_user{o.rotation_deg * std::numbers::pi / 180.0};

  // occ(i, r): cell column i, row r counted from the bottom (the map's y up).
  bool occ(int i, int r) const {
    return i >= 0 && r >= 0 && i < W && r < H && occupied(g.pixels[static_cast<size_t>(H - 1 - r) * W + i], m);
  }

  // Cell corner (cx, cy) in cells from the lower-left -> map frame -> the project frame.
  Vec2 world(double cx, double cy) const {
    const Vec2 map_xy = m.origin.head<2>() + R_map * Vec2(cx * m.resolution, cy * m.resolution);
    return o.origin + R_user * map_xy;
  }

  // The work that follows from the cells is linear in them and capped: past the caps a project could
  // not hold the outlines (32 MiB), so the import stops there and says why.
  void too_many(const char* what, size_t cap) const {
    throw Error(
        base::format("%s: the map's occupied cells give more than %zu %s (a %d x %d map of scattered "
                     "cells: speckle, or a resolution finer than the plan needs); no project holds "
                     "that many. Clean the map (remove isolated occupied cells) or coarsen it, and "
                     "import again",
                     yaml.string().c_str(), cap, what, W, H));
  }

  // Boundaries between an occupied cell and a cell that is not, merged along rows and columns.
  std::vector<std::pair<Vec2, Vec2>> boundaries() const {
    std::vector<std::pair<Vec2, Vec2>> segs;
    auto add_segment = [&](const Vec2& a, const Vec2& b) {
      if (segs.size() >= ros_max_boundary_segments) too_many("boundary edges", ros_max_boundary_segments);
      segs.emplace_back(a, b);
    };
    for (int r = 0; r <= H; ++r)
      for (int i = 0; i < W;) {
        const bool below = occ(i, r - 1), above = occ(i, r);
        if (below == above) {
          ++i;
          continue;
        }
        int k = i + 1;
        while (k < W && occ(k, r - 1) == below && occ(k, r) == above) ++k;
        add_segment(world(i, r), world(k, r));
        i = k;
      }
    for (int i = 0; i <= W; ++i)
      for (int r = 0; r < H;) {
        const bool left = occ(i - 1, r), right = occ(i, r);
        if (left == right) {
          ++r;
          continue;
        }
        int k = r + 1;
        while (k < H && occ(i - 1, k) == left && occ(i, k) == right) ++k;
        add_segment(world(i, r), world(i, k));
        r = k;
      }
    return segs;
  }

  // The occupied cells as rectangles: runs of a row, grown upwards while the next row has the same run.
  void occupied_rectangles(std::vector<project::Outline>& occupied) const {
    std::map<std::pair<int, int>, int> open;  // run [i0, i1) -> first row
    auto close = [&](const std::pair<int, int>& run, int r0, int r1) {
      if (occupied.size() >= ros_max_occupied_areas) too_many("occupied rectangles", ros_max_occupied_areas);
      occupied.push_back({world(run.first, r0), world(run.second, r0), world(run.second, r1), world(run.first, r1)});
    };
    for (int r = 0; r <= H; ++r) {
      std::map<std::pair<int, int>, int> next;
      for (int i = 0; r < H && i < W;) {
        if (!occ(i, r)) {
          ++i;
          continue;
        }
        int k = i;
        while (k < W && occ(k, r)) ++k;
        const auto it = open.find({i, k});
        next[{i, k}] = it != open.end() ? it->second : r;
        if (it != open.end()) open.erase(it);
        i = k;
      }
      for (const auto& [run, r0] : open) close(run, r0, r);
      open = std::move(next);
    }
  }

  long long occupied_count() const {
    long long n = 0;
    for (int r = 0; r < H; ++r)
      for (int i = 0; i < W; ++i) n += occ(i, r);
    return n;
  }

  std::vector<FreeRegion> free_regions() const {
    std::vector<char> free(static_cast<size_t>(W) * H);
    for (int r = 0; r < H; ++r)
      for (int i = 0; i < W; ++i) free[static_cast<size_t>(r) * W + i] = free_cell(g.pixels[static_cast<size_t>(H - 1 - r) * W + i], m);
    const long min_cells = static_cast<long>(std::ceil(ros_min_free_area / (m.resolution * m.resolution)));
    return trace_free_regions(free, W, H, min_cells, [this](double cx, double cy) { return world(cx, cy); });
  }
};

}  // namespace

void import_ros_map(const std::filesystem::path& yaml, const FloorplanImportOptions& o, ImportedFloorplan& out) {
  project::Floorplan& l = out.plan;
  const MapYaml m = read_yaml(yaml);
  std::filesystem::path image = m.image;
  if (image.is_relative()) image = yaml.parent_path() / image;  // map_server: relative to the YAML's folder
  const GreyImage g = load_grey(image, o.max_pixels);
  const RosCells cells{yaml, m, g, o};
  const int W = cells.W, H = cells.H;
  const std::vector<std::pair<Vec2, Vec2>> segs = cells.boundaries();
  if (o.occupied_areas) cells.occupied_rectangles(out.occupied);
  const long long n_occupied = cells.occupied_count();
  if (o.free_regions) out.free = cells.free_regions();
  l.units = "m";
  l.up = "z";
  l.transform.origin = o.origin;
  l.transform.rotation_deg = o.rotation_deg;
  l.layers.push_back({.name = "occupied", .outlines = chain_segments(segs, 1e-4 * m.resolution)});
  char buf[200];
  std::snprintf(buf, sizeof buf, "ROS map: %d x %d cells of %.3g m, %lld occupied (%s, occupied above %.3g)", W, H,
                m.resolution, n_occupied, m.mode.c_str(), m.occupied_thresh);
  l.notes.push_back(buf);
  if (n_occupied == 0) l.notes.push_back("ROS map: no cell is occupied; check negate and occupied_thresh");
}

}  // namespace waymark::imports::detail
