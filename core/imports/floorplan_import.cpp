#include "core/imports/floorplan_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include "core/base/error.hpp"
#include "core/base/input_files.hpp"
#include "core/base/progress.hpp"

namespace waymark::imports {

double metres_per_unit(const std::string& units) {
  static const std::map<std::string, double> table{{"mm", 0.001},    {"cm", 0.01},   {"m", 1.0},
                                                   {"inch", 0.0254}, {"in", 0.0254}, {"ft", 0.3048}};
  auto it = table.find(units);
  if (it == table.end()) throw Error("unknown units \"" + units + "\": use mm, cm, m, inch (or in, ft)");
  return it->second;
}

FloorplanFileKind floorplan_file_kind(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::set<std::string> images{".png", ".jpg", ".jpeg", ".bmp", ".tga"};
  if (images.count(ext)) return FloorplanFileKind::raster;
  if (ext == ".yaml" || ext == ".yml") return FloorplanFileKind::ros_map;
  return FloorplanFileKind::model;
}

ImportedFloorplan import_floorplan(const std::filesystem::path& file, const FloorplanImportOptions& o,
                                   const base::CancelToken* cancel, const base::ProgressFn& progress) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // Checked before anything is read, so a wrong path or a huge file costs nothing and says why.
  if (!fs::exists(file, ec)) throw Error(file.string() + ": floor plan not found");
  if (!fs::is_regular_file(file, ec)) throw Error(file.string() + ": floor plan is not a regular file");
  base::note_input(file);
  const auto bytes = fs::file_size(file, ec);
  if (ec) throw Error(file.string() + ": cannot read the floor plan: " + ec.message());
  if (bytes > o.max_bytes)
    throw Error(file.string() + ": floor plan too large (" + std::to_string(bytes >> 20) + " MiB; the limit is " +
                std::to_string(o.max_bytes >> 20) + " MiB)");
  if (!(o.opacity >= 0.0 && o.opacity <= 1.0)) throw Error("floor plan: opacity must be in [0, 1]");
  if (!std::isfinite(o.rotation_deg) || !o.origin.allFinite())
    throw Error("floor plan: origin and rotation must be finite");
  if (progress) progress({"reading", 0.0, file.filename().string()});

  ImportedFloorplan out;
  project::Floorplan& l = out.plan;
  l.path = file.generic_string();
  l.opacity = o.opacity;
  const FloorplanFileKind kind = floorplan_file_kind(file);
  if (kind == FloorplanFileKind::raster) {
    l.kind = project::FloorplanKind::raster;
    detail::import_raster(file, o, l);
  } else if (kind == FloorplanFileKind::ros_map) {
    l.kind = project::FloorplanKind::model;  // its outlines are the plan; the map image is not drawn under them
    detail::import_ros_map(file, o, out);
  } else {
    l.kind = project::FloorplanKind::model;
    detail::import_model(file, o, l, cancel, progress);
  }
  out.sight = decide_sight(l, o);
  if (progress) progress({"done", 1.0, std::to_string(l.outline_count()) + " outlines"});
  return out;
}

namespace {

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// "full", "none" or a height in metres; throws naming `what`.
std::optional<std::optional<double>> parse_height(const std::string& text, const std::string& what) {
  if (text == "full") return std::optional<double>();
  if (text == "none") return std::nullopt;
  char* end = nullptr;
  const double h = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != 0 || !(h > 0.0) || !(h <= 1e3))
    throw Error(what + ": the height must be \"full\", \"none\" or metres in (0, 1000], got \"" + text + "\"");
  return std::optional<double>(h);
}

bool rack_like(const std::string& name) {
  const std::string n = upper(name);
  for (const char* w : {"RACK", "REGAL", "SHELF", "SHELV", "COLUMN", "PILLAR", "STUETZ"})
    if (n.find(w) != std::string::npos) return true;
  return false;
}

std::string height_text(const std::optional<double>& h) {
  if (!h) return "full height";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g m high", *h);
  return buf;
}

}  // namespace

std::vector<std::string> decide_sight(project::Floorplan& plan, const FloorplanImportOptions& o) {
  std::map<std::string, std::optional<std::optional<double>>> asked;
  for (const auto& [name, text] : o.layer_heights) {
    bool found = false;
    for (const auto& l : plan.layers) found = found || upper(l.name) == upper(name);
    if (!found) {
      std::string all;
      for (const auto& l : plan.layers) all += (all.empty() ? "" : ", ") + l.name;
      throw Error("--layer-height " + name + ": the plan has no such layer; its layers: " + all);
    }
    asked[upper(name)] = parse_height(text, "--layer-height " + name);
  }
  std::vector<std::string> lines;
  for (auto& l : plan.layers) {
    std::optional<std::optional<double>> h;  // empty: does not occlude
    std::string why;
    if (auto it = asked.find(upper(l.name)); it != asked.end()) {
      h = it->second;
      why = "--layer-height";
    } else if (l.name == "occupied") {
      h = parse_height(o.occluder_height, "--occluder-height");
      why = o.occluder_height == "full" ? "a map's occupied cells, by default" : "--occluder-height";
    } else if (l.name == "model") {
      h = std::optional<double>();
      why = "a model's walls, cut";
    } else if (project::wall_like(l.name)) {
      h = std::optional<double>();
      why = "named like a wall";
    } else {
      why = l.name == "frame"   ? "an image's frame"
            : rack_like(l.name) ? "named like a rack, but its height is unknown: give --layer-height " + l.name + "=H"
                                : "give --layer-height " + l.name + "=H|full if it blocks the view";
    }
    l.sight_given = true;
    l.occludes = h.has_value();
    l.height = h ? *h : std::nullopt;
    lines.push_back("layer " + l.name + ": " + std::to_string(l.outlines.size()) + " outlines, " +
                    (l.occludes ? "occludes at " + height_text(l.height) : std::string("does not occlude")) + " (" +
                    why + ")");
  }
  return lines;
}

void attach_floorplan(project::Project& p, project::Floorplan plan, const std::filesystem::path& project_file) {
  plan.path = relative_to_project(plan.path, project_file);
  p.floorplan = std::move(plan);
}

void place_floorplan(project::Project& p, const project::PlanTransform& t) {
  if (!p.floorplan) throw Error("the project has no floor plan to move");
  place_floorplan(p, *p.floorplan, t);
}

void place_floorplan(project::Project& p, project::Floorplan layer, const project::PlanTransform& t) {
  if (!(t.scale > 0.0 && t.scale <= 1e6) || !std::isfinite(t.rotation_deg) || !t.origin.allFinite())
    throw Error("floor plan: the scale must be positive and the position and rotation numbers");
  // The outlines are stored in the world: back to the plan's own units, then out through the new transform.
  for (auto& l : layer.layers)
    for (auto& line : l.outlines)
      for (auto& q : line) q = t.apply(layer.transform.inverse(q));
  // The two clicked pixels keep their meaning: their distance grows with the scale.
  if (layer.raster) layer.raster->distance_m *= t.scale / layer.transform.scale;
  project::PlanTransform next = t;
  next.flip_y = layer.transform.flip_y;
  layer.transform = next;
  p.floorplan = std::move(layer);
}

namespace detail {

std::vector<std::vector<Eigen::Vector2d>> chain_segments(
    const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& segments, double tolerance) {
  // End points are matched on a grid of `tolerance`; a walk follows unused segments from each end.
  using Key = std::pair<long long, long long>;
  auto key = [tolerance](const Eigen::Vector2d& p) {
    return Key{std::llround(p.x() / tolerance), std::llround(p.y() / tolerance)};
  };
  std::multimap<Key, size_t> at;  // end point -> segment index
  for (size_t i = 0; i < segments.size(); ++i) {
    at.emplace(key(segments[i].first), i);
    at.emplace(key(segments[i].second), i);
  }
  std::vector<bool> used(segments.size(), false);
  auto next = [&](const Eigen::Vector2d& end) -> std::optional<std::pair<size_t, Eigen::Vector2d>> {
    auto [lo, hi] = at.equal_range(key(end));
    for (auto it = lo; it != hi; ++it) {
      const size_t s = it->second;
      if (used[s]) continue;
      used[s] = true;
      const bool forward = key(segments[s].first) == key(end);
      return std::make_pair(s, forward ? segments[s].second : segments[s].first);
    }
    return std::nullopt;
  };
  std::vector<std::vector<Eigen::Vector2d>> lines;
  for (size_t i = 0; i < segments.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    std::vector<Eigen::Vector2d> fwd{segments[i].first, segments[i].second};
    while (auto n = next(fwd.back())) fwd.push_back(n->second);
    std::vector<Eigen::Vector2d> back;
    while (auto n = next(back.empty() ? fwd.front() : back.back())) back.push_back(n->second);
    std::vector<Eigen::Vector2d> line(back.rbegin(), back.rend());
    line.insert(line.end(), fwd.begin(), fwd.end());
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace detail
}  // namespace waymark::imports
