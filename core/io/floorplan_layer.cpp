#include "core/io/floorplan_layer.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/base/error.hpp"
#include "core/base/json_reader.hpp"

namespace waymark::io {
namespace {

using nlohmann::json;

Eigen::Vector2d read_point(const base::JsonReader& r) {
  if (r.size() != 2) r.fail("expected [x, y]");
  return {r.at(0).coordinate(), r.at(1).coordinate()};
}

json point_json(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }

// Outlines are cached geometry: a bad point is a hard error, so a hand-edited file is caught early.
std::vector<std::vector<Eigen::Vector2d>> read_outlines(const base::JsonReader& r) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  for (size_t i = 0; i < r.size(); ++i) {
    auto line = r.at(i);
    std::vector<Eigen::Vector2d> pts;
    for (size_t k = 0; k < line.size(); ++k) pts.push_back(read_point(line.at(k)));
    out.push_back(std::move(pts));
  }
  return out;
}

}  // namespace

Eigen::Vector2d PlanTransform::apply(const Eigen::Vector2d& p) const {
  const double a = rotation_deg * std::numbers::pi / 180.0;
  const Eigen::Vector2d s(scale * p.x(), (flip_y ? -scale : scale) * p.y());
  return origin + Eigen::Vector2d(std::cos(a) * s.x() - std::sin(a) * s.y(), std::sin(a) * s.x() + std::cos(a) * s.y());
}

Eigen::Vector2d PlanTransform::inverse(const Eigen::Vector2d& w) const {
  const double a = rotation_deg * std::numbers::pi / 180.0;
  const Eigen::Vector2d d = w - origin;
  const Eigen::Vector2d s(std::cos(a) * d.x() + std::sin(a) * d.y(), -std::sin(a) * d.x() + std::cos(a) * d.y());
  return {s.x() / scale, s.y() / (flip_y ? -scale : scale)};
}

PlanTransform PlanTransform::moved(const Eigen::Vector2d& delta, double angle, double factor,
                                   const Eigen::Vector2d& pivot) const {
  // w' = pivot + factor R(angle) (w - pivot) + delta for every placed point w = apply(p).
  const Eigen::Rotation2Dd turn(angle);
  PlanTransform t = *this;
  t.origin = pivot + factor * (turn * (origin - pivot)) + delta;
  t.rotation_deg = rotation_deg + angle * 180.0 / std::numbers::pi;
  t.scale = scale * factor;
  return t;
}

FloorplanLayer parse_floorplan(const json& section, const std::string& source, std::vector<std::string>* warnings) {
  base::JsonReader r(section, source, "/floorplan", warnings);
  r.expect_object();
  FloorplanLayer l;
  l.path = r.string("path", "");
  const std::string kind = r.string("kind", "model");
  if (kind == "model")
    l.kind = FloorplanKind::model;
  else if (kind == "raster")
    l.kind = FloorplanKind::raster;
  else
    r.at("kind").fail("expected \"model\" or \"raster\", got \"" + kind + "\"");
  l.units = r.string("units", l.kind == FloorplanKind::raster ? "px" : "m");
  l.up = r.string("up", "y");
  if (l.up != "y" && l.up != "z") r.at("up").fail("expected \"y\" or \"z\"");
  if (r.has("transform")) {
    auto t = r.at("transform");
    t.expect_object();
    l.transform.scale = t.positive("scale", 1.0);
    if (l.transform.scale > 1e6) t.at("scale").fail("expected a scale of at most 1e6 (metres per unit)");
    l.transform.rotation_deg = t.number("rotation_deg", 0.0);
    if (t.has("origin")) l.transform.origin = read_point(t.at("origin"));
    l.transform.flip_y = t.boolean("flip_y", l.kind == FloorplanKind::raster);
  }
  l.opacity = r.nonnegative("opacity", 0.5);
  if (l.opacity > 1.0) r.at("opacity").fail("expected an opacity in [0, 1]");
  if (r.has("ceiling_height")) l.ceiling_height = r.at("ceiling_height").coordinate();
  if (r.has("cut_height")) l.cut_height = r.at("cut_height").nonnegative();
  if (r.has("raster")) {
    auto q = r.at("raster");
    RasterPlacement rp;
    rp.width = q.at("width").integer();
    rp.height = q.at("height").integer();
    rp.p1 = read_point(q.at("p1"));
    rp.p2 = read_point(q.at("p2"));
    rp.distance_m = q.at("distance_m").positive();
    l.raster = rp;
  }
  if (r.has("outlines")) l.outlines = read_outlines(r.at("outlines"));
  if (r.has("layers")) {
    auto n = r.at("layers");
    for (size_t i = 0; i < n.size(); ++i) l.layers.push_back(n.at(i).string());
  }
  if (r.has("notes")) {
    auto n = r.at("notes");
    for (size_t i = 0; i < n.size(); ++i) l.notes.push_back(n.at(i).string());
  }
  r.accept("installation");  // the marker code table (export_codes.hpp) lives beside the layer
  return l;
}

json floorplan_json(const FloorplanLayer& l, const json& previous) {
  json j = previous.is_object() ? previous : json::object();
  j["path"] = l.path;
  j["kind"] = l.kind == FloorplanKind::raster ? "raster" : "model";
  j["units"] = l.units;
  if (l.kind == FloorplanKind::model) j["up"] = l.up;
  j["transform"] = {{"scale", l.transform.scale},
                    {"rotation_deg", l.transform.rotation_deg},
                    {"origin", point_json(l.transform.origin)},
                    {"flip_y", l.transform.flip_y}};
  j["opacity"] = l.opacity;
  for (const char* k : {"ceiling_height", "cut_height", "raster", "notes", "layers"}) j.erase(k);
  if (!l.layers.empty()) j["layers"] = l.layers;
  if (l.ceiling_height) j["ceiling_height"] = *l.ceiling_height;
  if (l.cut_height) j["cut_height"] = *l.cut_height;
  if (l.raster)
    j["raster"] = {{"width", l.raster->width},
                   {"height", l.raster->height},
                   {"p1", point_json(l.raster->p1)},
                   {"p2", point_json(l.raster->p2)},
                   {"distance_m", l.raster->distance_m}};
  json lines = json::array();
  for (const auto& line : l.outlines) {
    json pts = json::array();
    // Millimetre precision is all a hall drawing carries; rounding keeps the project file small.
    for (const auto& p : line) pts.push_back({std::round(p.x() * 1e4) / 1e4, std::round(p.y() * 1e4) / 1e4});
    lines.push_back(std::move(pts));
  }
  j["outlines"] = std::move(lines);
  if (!l.notes.empty()) j["notes"] = l.notes;
  return j;
}

std::string relative_to_project(const std::filesystem::path& file, const std::filesystem::path& project_file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path abs_file = fs::weakly_canonical(fs::absolute(file), ec);
  const fs::path dir = fs::weakly_canonical(fs::absolute(project_file).parent_path(), ec);
  const fs::path rel = abs_file.lexically_relative(dir);
  if (rel.empty()) return abs_file.generic_string();
  return rel.generic_string();
}

std::filesystem::path resolve_from_project(const std::string& stored, const std::filesystem::path& project_file) {
  const std::filesystem::path p(stored);
  if (p.is_absolute()) return p;
  return std::filesystem::absolute(project_file).parent_path() / p;
}

}  // namespace waymark::io
