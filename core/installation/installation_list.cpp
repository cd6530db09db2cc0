#include "core/installation/installation_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <Eigen/Geometry>

#include "core/base/json_reader.hpp"
#include "core/base/text_escape.hpp"
#include "core/model/angles.hpp"
#include "core/model/geometry.hpp"
#include "core/project/numbering.hpp"

namespace waymark::installation {
namespace {

std::string mm(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

std::string zone_of(const project::Project& p, const Eigen::Vector2d& q) {
  std::string z;
  for (const auto& r : p.regions)
    if (r.polygon.size() >= 3 && model::contains(r.polygon, q))
      z += (z.empty() ? "" : "+") + (r.name.empty() ? std::string("region") : r.name);
  return z;
}

// The nearest point of the drawn routes and the areas' outlines to q; none in a project with neither (or
// one that lies on q itself).
std::optional<Eigen::Vector2d> nearest_driven_point(const project::Project& p, const Eigen::Vector2d& q) {
  std::optional<Eigen::Vector2d> best;
  double best_d = 1e300;
  auto polyline = [&](const std::vector<Eigen::Vector2d>& pts, bool closed) {
    const size_t n = pts.size();
    for (size_t i = 0; i + 1 < n + (closed && n > 2 ? 1 : 0); ++i) {
      const Eigen::Vector2d a = pts[i], b = pts[(i + 1) % n], ab = b - a;
      const double t = ab.squaredNorm() > 0.0 ? std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      const Eigen::Vector2d c = a + t * ab;
      if (const double d = (c - q).squaredNorm(); d < best_d && d > 1e-12) best_d = d, best = c;
    }
  };
  std::vector<Eigen::Vector2d> pts;
  for (const auto& t : p.trajectories) {
    pts.clear();
    for (const auto& w : t.waypoints) pts.push_back(w.p);
    polyline(pts, t.closed);
  }
  for (const auto& a : p.areas) polyline({a.outline.begin(), a.outline.end()}, true);
  return best;
}

}  // namespace

std::optional<double> ceiling_of(const project::Project& p) {
  if (p.ceiling_height) return *p.ceiling_height;  // the project's setting first
  if (p.floorplan && p.floorplan->ceiling_height)
    if (const double h = *p.floorplan->ceiling_height; h > 0.0 && h <= base::max_coordinate) return h;
  return std::nullopt;
}

std::optional<double> mounting_height(const project::Project& p) {
  if (p.robot.landmark_height) return p.robot.landmark_height;  // the profile's, e.g. reflector posts
  if (const auto c = ceiling_of(p)) return c;
  // Without a height the model measures in the sensor's plane (dz = 0): a sensor above the floor says where.
  if (p.robot.sensor_height > 0.0) return p.robot.sensor_height;
  return std::nullopt;
}

const char* to_string(Facing f) { return f == Facing::down ? "down" : f == Facing::up ? "up" : "vertical"; }

Eigen::Matrix3d marker_rotation(const InstallationRow& r) {
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(r.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  switch (r.facing) {
    case Facing::down: return Rz * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    case Facing::vertical: return Rz * Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    case Facing::up: break;
  }
  return Rz;
}

double top_edge(const InstallationRow& r) {
  return model::wrap_angle(r.yaw + (r.facing == Facing::up ? 0.5 : -0.5) * M_PI);
}

double degrees(double rad) { return model::rad_to_deg(model::wrap_angle(rad)); }

InstallationList installation_list(const project::Project& p, const InstallationOptions& o) {
  InstallationList list;
  const std::string family = o.family ? *o.family : default_marker_family(p);
  if (!family.empty()) list.codes = assign_marker_codes(p, family);
  list.family = list.codes.family;
  list.ref_a = o.ref_a.value_or(ReferencePoint{"A", {p.bounds[0], p.bounds[1]}});
  list.ref_b = o.ref_b.value_or(ReferencePoint{"B", {p.bounds[2], p.bounds[1]}});
  list.marker_size = o.marker_size;
  if (!list.marker_size && p.robot.marker_size > 0.0) list.marker_size = p.robot.marker_size;
  const auto mounting = mounting_height(p);
  // Markers the project has not numbered yet get the numbers they would get there, so a list is never
  // without numbers; the rows follow the numbers, which follow the installer's walk.
  std::vector<project::Landmark> numbered = p.landmarks;
  project::number_landmarks(numbered, p.trajectories);
  std::vector<int> order(numbered.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return numbered[a].number < numbered[b].number; });
  const bool camera = p.sensor == model::SensorType::camera_marker;
  for (int i : order) {
    const auto& l = numbered[i];
    InstallationRow r;
    r.number = l.number;
    r.id = l.id;
    if (!family.empty()) r.code = list.codes.codes.at(l.id);
    r.x = l.x, r.y = l.y;
    r.height = l.height ? l.height : mounting;
    r.z = r.height.value_or(p.robot.sensor_height);
    if (camera) {
      r.facing = r.z > p.robot.sensor_height ? Facing::down : Facing::up;
      r.yaw = model::wrap_angle(l.yaw.value_or(0.0));
    } else {
      r.facing = Facing::vertical;
      // Its face toward the nearest point the robot drives: the normal R e_z points to yaw - 90 deg.
      const auto toward = nearest_driven_point(p, l.position());
      const double normal = toward ? std::atan2(toward->y() - l.y, toward->x() - l.x) : -0.5 * M_PI;
      r.yaw = model::wrap_angle(l.yaw.value_or(normal + 0.5 * M_PI));
    }
    r.label = l.label;
    r.zone = zone_of(p, l.position());
    r.dist_a = (l.position() - list.ref_a.p).norm();
    r.dist_b = (l.position() - list.ref_b.p).norm();
    list.rows.push_back(std::move(r));
  }
  return list;
}

std::string installation_csv(const InstallationList& list, const CsvOptions& o) {
  const char d = o.decimal_comma ? ';' : ',';
  const std::string eol = o.excel ? "\r\n" : "\n";
  auto num = [&](double v) {
    std::string s = mm(v);
    if (o.decimal_comma) std::replace(s.begin(), s.end(), '.', ',');
    return s;
  };
  auto angle = [&](double deg) {
    std::string s(16, '\0');
    s.resize(static_cast<size_t>(std::snprintf(s.data(), s.size(), "%.1f", deg)));
    if (s == "-0.0") s = "0.0";
    if (o.decimal_comma) std::replace(s.begin(), s.end(), '.', ',');
    return s;
  };
  // For Excel a text cell that begins like a formula (=, +, -, @, a tab or a carriage return) is written
  // after an apostrophe, which Excel reads as "this is text" and does not show.
  auto text = [&](const std::string& v) {
    const bool formula = o.excel && !v.empty() && std::string("=+-@\t\r").find(v[0]) != std::string::npos;
    return base::csv_field(formula ? "'" + v : v, d);
  };
  // The header is the first line, as Python's csv, pandas and spreadsheets take it; what the columns mean
  // is in installation_csv_notes.
  std::string s = o.excel ? "\xEF\xBB\xBF" : "";
  const char* head[] = {"number", "marker_id", "family",       "code", "x_m",   "y_m", "height_m",
                        "size_m", "yaw_deg",   "top_edge_deg", "face", "label", "zone"};
  for (const char* h : head) s += std::string(h) + d;
  s += "dist_" + list.ref_a.name + "_m" + d + "dist_" + list.ref_b.name + "_m" + eol;
  const std::string size = list.marker_size ? num(*list.marker_size) : "";
  for (const auto& r : list.rows) {
    const std::string fields[] = {std::to_string(r.number),
                                  text(r.id),
                                  list.family,
                                  r.code >= 0 ? std::to_string(r.code) : "",
                                  num(r.x),
                                  num(r.y),
                                  r.height ? num(*r.height) : "",
                                  size,
                                  angle(degrees(r.yaw)),
                                  angle(degrees(top_edge(r))),
                                  to_string(r.facing),
                                  text(r.label),
                                  text(r.zone),
                                  num(r.dist_a),
                                  num(r.dist_b)};
    for (size_t i = 0; i < std::size(fields); ++i)
      s += fields[i] + (i + 1 < std::size(fields) ? std::string(1, d) : eol);
  }
  return s;
}

std::vector<std::string> installation_csv_notes(const InstallationList& list) {
  auto point = [&](const ReferencePoint& q) { return q.name + " at x " + mm(q.p.x()) + " y " + mm(q.p.y()); };
  return {"units: metres. x_m and y_m in the plan's frame (x to the right and y up on the plan). height_m above the "
          "floor. size_m: a marker's side",
          "reference points: " + point(list.ref_a) + " / " + point(list.ref_b) + ". dist_" + list.ref_a.name +
              "_m and dist_" + list.ref_b.name + "_m are straight distances from them on the floor",
          "yaw_deg: the marker's turn about the vertical (counter-clockwise seen from above) from the plan's +x to "
          "the right-hand edge of its printed image: the localizer maps' yaw. top_edge_deg: where the top edge of "
          "the printed image faces on the plan (face down on a ceiling: yaw - 90; face up: yaw + 90); a vertical "
          "plate (face vertical: on a wall or post, its top edge up) faces yaw - 90, toward the nearest route",
          "the pose every document writes (localizer maps, world, 3D model, drawing) has its reference point at the "
          "centre of the printed face, at x_m, y_m and height_m; where height_m is empty the plan states no height "
          "and every document puts the face in the sensor's plane",
          "codes: " + (list.family.empty() ? std::string("none (the markers carry no code)") : code_rule(list.codes))};
}

nlohmann::json installation_json(const project::Project& p, const InstallationList& list) {
  using nlohmann::json;
  json markers = json::array();
  for (const auto& r : list.rows) {
    json m{{"number", r.number}, {"marker_id", r.id},
           {"code", r.code},     {"x", r.x},
           {"y", r.y},           {"label", r.label},
           {"zone", r.zone},     {"distances", {{list.ref_a.name, r.dist_a}, {list.ref_b.name, r.dist_b}}}};
    m["height"] = r.height ? json(*r.height) : json(nullptr);
    m["size"] = list.marker_size ? json(*list.marker_size) : json(nullptr);
    m["yaw_deg"] = degrees(r.yaw);
    m["top_edge_deg"] = degrees(top_edge(r));
    m["face"] = to_string(r.facing);
    m["z"] = r.z;
    markers.push_back(std::move(m));
  }
  auto ref = [](const ReferencePoint& q) { return json{{"name", q.name}, {"x", q.p.x()}, {"y", q.p.y()}}; };
  return {{"format", "waymark-installation"},
          {"version", 1},
          {"project", p.name},
          {"family", list.family},
          {"code_rule", code_rule(list.codes)},
          {"units", "m"},
          {"reference_points", json::array({ref(list.ref_a), ref(list.ref_b)})},
          {"markers", std::move(markers)}};
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text, char delimiter) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted_field = false, in_quotes = false, any = false;
  auto end_field = [&]() {
    row.push_back(std::move(field));
    field.clear();
    quoted_field = false;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    any = true;
    if (in_quotes) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        field += '"', ++i;
      else if (c == '"')
        in_quotes = false;
      else
        field += c;
    } else if (c == '"' && field.empty() && !quoted_field) {
      in_quotes = quoted_field = true;
    } else if (c == delimiter) {
      end_field();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      end_field();
      rows.push_back(std::move(row));
      row.clear();
      any = false;
    } else {
      field += c;
    }
  }
  if (any) {
    end_field();
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace waymark::installation
