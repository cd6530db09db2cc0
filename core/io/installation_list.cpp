#include "core/io/installation_list.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "core/base/json_reader.hpp"
#include "core/model/geometry.hpp"
#include "core/project/numbering.hpp"

namespace waymark::io {
namespace {

std::string mm(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

std::string zone_of(const project::Project& p, const Eigen::Vector2d& q) {
  std::string z;
  for (const auto& r : p.regions)
    if (r.polygon.size() >= 3 && model::contains(r.polygon, q))
      z += (z.empty() ? "" : "+") + (r.name.empty() ? std::string("region") : r.name);
  return z;
}

}  // namespace

std::optional<double> ceiling_of(const project::Project& p) {
  if (p.ceiling_height) return *p.ceiling_height;  // the project's setting first
  if (p.floorplan.is_object() && p.floorplan.contains("ceiling_height") && p.floorplan["ceiling_height"].is_number())
    if (const double h = p.floorplan["ceiling_height"].get<double>(); h > 0.0 && h <= base::max_coordinate) return h;
  return std::nullopt;
}

InstallationList installation_list(const project::Project& p, const InstallationOptions& o) {
  InstallationList list;
  if (!o.family.empty()) list.codes = assign_marker_codes(p, o.family);
  list.family = list.codes.family;
  list.ref_a = o.ref_a.value_or(ReferencePoint{"A", {p.bounds[0], p.bounds[1]}});
  list.ref_b = o.ref_b.value_or(ReferencePoint{"B", {p.bounds[2], p.bounds[1]}});
  const auto ceiling = ceiling_of(p);
  // Markers the project has not numbered yet get the numbers they would get there, so a list is never
  // without numbers; the rows follow the numbers, which follow the installer's walk.
  std::vector<project::Landmark> numbered = p.landmarks;
  project::number_landmarks(numbered, p.trajectories);
  std::vector<int> order(numbered.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return numbered[a].number < numbered[b].number; });
  for (int i : order) {
    const auto& l = numbered[i];
    InstallationRow r;
    r.number = l.number;
    r.id = l.id;
    if (!o.family.empty()) r.code = list.codes.codes.at(l.id);
    r.x = l.x, r.y = l.y;
    r.height = l.height ? l.height : ceiling;
    r.label = l.label;
    r.zone = zone_of(p, l.position());
    r.dist_a = (l.position() - list.ref_a.p).norm();
    r.dist_b = (l.position() - list.ref_b.p).norm();
    list.rows.push_back(std::move(r));
  }
  return list;
}

std::string installation_csv(const InstallationList& list) {
  std::string s = "number,marker_id,family,code,x_m,y_m,height_m,label,zone,dist_" + list.ref_a.name + "_m,dist_" +
                  list.ref_b.name + "_m\n";
  for (const auto& r : list.rows) {
    s += std::to_string(r.number) + "," + quoted(r.id) + "," + list.family + "," + std::to_string(r.code) + "," +
         mm(r.x) + "," + mm(r.y) + "," + (r.height ? mm(*r.height) : "") + "," + quoted(r.label) + "," +
         quoted(r.zone) + "," + mm(r.dist_a) + "," + mm(r.dist_b) + "\n";
  }
  return s;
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

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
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
    } else if (c == ',') {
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

}  // namespace waymark::io
