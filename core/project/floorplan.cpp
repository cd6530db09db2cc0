#include "core/project/floorplan.hpp"

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <numbers>

namespace waymark::project {
namespace {

using base::JsonReader;
using nlohmann::json;

Eigen::Vector2d read_plan_point(const JsonReader& r) {
  if (r.size() != 2) r.fail("expected [x, y]");
  return {r.at(0).coordinate(), r.at(1).coordinate()};
}

json plan_point_json(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }

// Outlines are cached geometry: a bad point is a hard error, so a hand-edited file is caught early.
std::vector<Outline> read_outlines(const JsonReader& r) {
  std::vector<Outline> out;
  for (size_t i = 0; i < r.size(); ++i) {
    auto line = r.at(i);
    Outline pts;
    for (size_t k = 0; k < line.size(); ++k) pts.push_back(read_plan_point(line.at(k)));
    out.push_back(std::move(pts));
  }
  return out;
}

json outlines_json(const std::vector<Outline>& outlines) {
  json lines = json::array();
  for (const auto& line : outlines) {
    json pts = json::array();
    // Millimetre precision is all a hall drawing carries; rounding keeps the project file small.
    for (const auto& p : line) pts.push_back({std::round(p.x() * 1e4) / 1e4, std::round(p.y() * 1e4) / 1e4});
    lines.push_back(std::move(pts));
  }
  return lines;
}

std::vector<std::string> read_strings(const JsonReader& r) {
  std::vector<std::string> out;
  for (size_t i = 0; i < r.size(); ++i) out.push_back(r.at(i).string());
  return out;
}

// "layers": version 2 holds the layers themselves; version 1 the names of the DXF layers read, beside one
// "outlines" list.
void read_layers(JsonReader& r, Floorplan& f) {
  std::vector<std::string> v1_names;
  if (r.has("layers")) {
    auto n = r.at("layers");
    for (size_t i = 0; i < n.size(); ++i) {
      auto item = n.at(i);
      if (item.value().is_string()) {
        v1_names.push_back(item.string());
        continue;
      }
      item.expect_object();
      PlanLayer l;
      l.name = item.string("name", "");
      if (item.has("outlines")) l.outlines = read_outlines(item.at("outlines"));
      if (item.has("occludes")) {
        l.occludes = item.boolean("occludes", false);
        l.sight_given = true;
      }
      if (item.has("height")) {
        auto h = item.at("height");
        if (h.value().is_string()) {
          if (h.string() != "full") h.fail("expected a height in metres or \"full\"");
        } else {
          l.height = h.positive();
          if (*l.height > 1e3) h.fail("expected a height of at most 1,000 m (or \"full\")");
        }
      }
      l.extra = item.unread();
      f.layers.push_back(std::move(l));
    }
  }
  if (r.has("outlines")) {
    PlanLayer l;
    l.name = v1_names.size() == 1 ? v1_names.front() : "plan";
    l.outlines = read_outlines(r.at("outlines"));
    f.layers.push_back(std::move(l));
  }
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

std::size_t Floorplan::outline_count() const {
  std::size_t n = 0;
  for (const auto& l : layers) n += l.outlines.size();
  return n;
}

std::size_t Floorplan::point_count() const {
  std::size_t n = 0;
  for (const auto& l : layers)
    for (const auto& o : l.outlines) n += o.size();
  return n;
}

std::vector<Outline> Floorplan::all_outlines() const {
  std::vector<Outline> out;
  out.reserve(outline_count());
  for (const auto& l : layers) out.insert(out.end(), l.outlines.begin(), l.outlines.end());
  return out;
}

bool wall_like(const std::string& name) {
  std::string n = name;
  for (auto& c : n) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const char* w : {"WALL", "WAND", "WAENDE", "MUR", "PARED", "PARETE"})
    if (n.find(w) != std::string::npos) return true;
  return false;
}

std::vector<model::Occluder> Floorplan::occluders() const {
  std::vector<model::Occluder> out;
  for (size_t li = 0; li < layers.size(); ++li) {
    const auto& l = layers[li];
    if (!l.occludes) continue;
    for (const auto& o : l.outlines) {
      if (o.size() < 2) continue;
      // An outline whose ends meet is a footprint; its repeated last point is dropped.
      const bool closed = o.size() > 3 && (o.front() - o.back()).norm() < 1e-6;
      model::Occluder occ;
      occ.points.assign(o.begin(), closed ? o.end() - 1 : o.end());
      occ.closed = closed;
      occ.solid = closed && !wall_like(l.name);  // walls drawn around a room have no inside
      occ.height = l.height.value_or(model::full_height);
      occ.layer = static_cast<int>(li);
      out.push_back(std::move(occ));
    }
  }
  return out;
}

std::vector<std::string> Floorplan::layer_names() const {
  std::vector<std::string> out;
  for (const auto& l : layers) out.push_back(l.name);
  return out;
}

Floorplan read_floorplan(JsonReader& r, std::optional<MarkerCodes>* codes) {
  r.expect_object();
  Floorplan f;
  f.path = r.string("path", "");
  const std::string kind = r.string("kind", "model");
  if (kind == "model")
    f.kind = FloorplanKind::model;
  else if (kind == "raster")
    f.kind = FloorplanKind::raster;
  else
    r.at("kind").fail("expected \"model\" or \"raster\", got \"" + kind + "\"");
  f.units = r.string("units", f.kind == FloorplanKind::raster ? "px" : "m");
  f.up = r.string("up", "y");
  if (f.up != "y" && f.up != "z") r.at("up").fail("expected \"y\" or \"z\"");
  if (r.has("transform")) {
    auto t = r.at("transform");
    t.expect_object();
    f.transform.scale = t.positive("scale", 1.0);
    if (f.transform.scale > 1e6) t.at("scale").fail("expected a scale of at most 1e6 (metres per unit)");
    f.transform.rotation_deg = t.number("rotation_deg", 0.0);
    if (t.has("origin")) f.transform.origin = read_plan_point(t.at("origin"));
    f.transform.flip_y = t.boolean("flip_y", f.kind == FloorplanKind::raster);
  } else {
    f.transform.flip_y = f.kind == FloorplanKind::raster;
  }
  f.opacity = r.nonnegative("opacity", 0.5);
  if (f.opacity > 1.0) r.at("opacity").fail("expected an opacity in [0, 1]");
  if (r.has("ceiling_height")) f.ceiling_height = r.at("ceiling_height").coordinate();
  if (r.has("cut_height")) f.cut_height = r.at("cut_height").nonnegative();
  if (r.has("raster")) {
    auto q = r.at("raster");
    RasterPlacement rp;
    rp.width = q.at("width").integer();
    rp.height = q.at("height").integer();
    rp.p1 = read_plan_point(q.at("p1"));
    rp.p2 = read_plan_point(q.at("p2"));
    rp.distance_m = q.at("distance_m").positive();
    f.raster = rp;
  }
  read_layers(r, f);
  if (r.has("notes")) f.notes = read_strings(r.at("notes"));
  if (r.has("installation")) {
    auto c = r.at("installation");
    MarkerCodes table = read_marker_codes(c);
    if (codes && !*codes) *codes = std::move(table);
  }
  f.extra = r.unread();
  return f;
}

json floorplan_json(const Floorplan& f) {
  json j = f.extra;
  j["path"] = f.path;
  j["kind"] = f.kind == FloorplanKind::raster ? "raster" : "model";
  j["units"] = f.units;
  if (f.kind == FloorplanKind::model) j["up"] = f.up;
  j["transform"] = {{"scale", f.transform.scale},
                    {"rotation_deg", f.transform.rotation_deg},
                    {"origin", plan_point_json(f.transform.origin)},
                    {"flip_y", f.transform.flip_y}};
  j["opacity"] = f.opacity;
  if (f.ceiling_height) j["ceiling_height"] = *f.ceiling_height;
  if (f.cut_height) j["cut_height"] = *f.cut_height;
  if (f.raster)
    j["raster"] = {{"width", f.raster->width},
                   {"height", f.raster->height},
                   {"p1", plan_point_json(f.raster->p1)},
                   {"p2", plan_point_json(f.raster->p2)},
                   {"distance_m", f.raster->distance_m}};
  json layers = json::array();
  for (const auto& l : f.layers) {
    json jl = l.extra;
    jl["name"] = l.name;
    jl["outlines"] = outlines_json(l.outlines);
    jl["occludes"] = l.occludes;
    if (l.occludes) jl["height"] = l.height ? nlohmann::json(*l.height) : nlohmann::json("full");
    layers.push_back(std::move(jl));
  }
  j["layers"] = std::move(layers);
  if (!f.notes.empty()) j["notes"] = f.notes;
  return j;
}

MarkerCodes read_marker_codes(JsonReader& r) {
  r.expect_object();
  MarkerCodes c;
  c.family = r.string("family", "");
  if (r.has("codes")) {
    auto codes = r.at("codes");
    codes.expect_object();
    for (const auto& item : codes.value().items()) {
      const int code = codes.at(item.key()).integer();
      if (code < 0) codes.at(item.key()).fail("a marker code is 0 or more");
      c.codes[item.key()] = code;
    }
  }
  return c;
}

json marker_codes_json(const MarkerCodes& c) {
  json codes = json::object();
  for (const auto& [id, code] : c.codes) codes[id] = code;
  return {{"family", c.family}, {"codes", codes}};
}

}  // namespace waymark::project
