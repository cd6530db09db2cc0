#include "core/io/asbuilt.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <string_view>

#include "core/base/error.hpp"
#include "core/io/installation_list.hpp"

namespace waymark::io {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t") + 1);
  return s;
}

double number(const std::string& s, const std::string& where) {
  // Decimal only: strtod would also read "0x1A" as 26 and "inf" (issue 19).
  const auto first = s.find_first_not_of(" \t"), last = s.find_last_not_of(" \t");
  const std::string t = first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
  const bool decimal = !t.empty() && t.find_first_not_of("+-0123456789.eE") == std::string::npos &&
                       t.find_first_of("0123456789") != std::string::npos;
  try {
    size_t used = 0;
    const double v = decimal ? std::stod(t, &used) : 0.0;
    if (!decimal || used != t.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    if (!(std::abs(v) <= 1e9)) throw std::invalid_argument(s);  // 1,000 km even in millimetres
    return v;
  } catch (const std::logic_error&) {
    throw Error(where + ": \"" + s + "\" is not a decimal number");
  }
}

}  // namespace

std::vector<SurveyedMarker> parse_survey_csv(const std::string& text_in, const std::string& source) {
  // Excel's "CSV UTF-8" starts with a byte order mark; it is not part of the first column's name.
  const std::string_view bom = "\xEF\xBB\xBF";
  const std::string text = text_in.compare(0, bom.size(), bom) == 0 ? text_in.substr(bom.size()) : text_in;
  const auto rows = parse_csv(text);
  if (rows.empty()) throw Error(source + ": the survey is empty");
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < rows[0].size(); ++i) col.emplace(lower(rows[0][i]), i);
  auto find = [&](std::initializer_list<const char*> names) -> std::optional<size_t> {
    for (const char* n : names)
      if (auto it = col.find(n); it != col.end()) return it->second;
    return std::nullopt;
  };
  const auto id = find({"marker_id", "id", "landmark"});
  auto x = find({"x_m", "x"}), y = find({"y_m", "y"});
  double scale = 1.0;
  if (!x || !y) {
    x = find({"x_mm"}), y = find({"y_mm"});
    scale = 0.001;
  }
  if (!id || !x || !y)
    throw Error(source +
                ": line 1: the header needs an id column (marker_id or id) and x, y columns "
                "(x_m/y_m, x/y or x_mm/y_mm)");
  std::vector<SurveyedMarker> out;
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    if (row.size() == 1 && lower(row[0]).empty()) continue;  // blank line
    const std::string where = source + ": line " + std::to_string(r + 1);
    if (row.size() <= std::max({*id, *x, *y})) throw Error(where + ": too few fields");
    // One field too many shifts nothing here, but it means the row is not what its header says (issue 19).
    if (row.size() > rows[0].size())
      throw Error(where + ": " + std::to_string(row.size()) + " fields, the header has " +
                  std::to_string(rows[0].size()) + " (a comma inside an unquoted field?)");
    SurveyedMarker m;
    m.id = row[*id];
    if (m.id.empty()) throw Error(where + ": empty marker id");
    m.x = scale * number(row[*x], where);
    m.y = scale * number(row[*y], where);
    out.push_back(std::move(m));
  }
  return out;
}

int AsBuiltReport::moved_count() const {
  return static_cast<int>(std::count_if(markers.begin(), markers.end(), [](const auto& m) { return m.moved; }));
}
int AsBuiltReport::missing_count() const {
  return static_cast<int>(std::count_if(markers.begin(), markers.end(), [](const auto& m) { return !m.surveyed; }));
}

AsBuiltReport check_as_built(const project::Project& plan, const std::vector<SurveyedMarker>& survey,
                             double tolerance) {
  if (!(tolerance >= 0)) throw Error("as-built: the tolerance must be >= 0");
  AsBuiltReport r;
  r.tolerance = tolerance;
  std::map<std::string, Eigen::Vector2d> surveyed;
  for (const auto& s : survey) {
    if (surveyed.count(s.id)) throw Error("as-built: marker " + s.id + " surveyed twice");
    surveyed[s.id] = {s.x, s.y};
  }
  r.as_built = plan;
  r.as_built.landmarks.clear();
  for (const auto& l : plan.landmarks) {
    AsBuiltMarker m;
    m.id = l.id;
    m.planned = l.position();
    if (auto it = surveyed.find(l.id); it != surveyed.end()) {
      m.surveyed = it->second;
      m.displacement = (it->second - m.planned).norm();
      m.moved = m.displacement > tolerance;
      project::Landmark b = l;
      b.x = it->second.x(), b.y = it->second.y();
      b.fixed = true;  // it is installed now
      r.as_built.landmarks.push_back(std::move(b));
      surveyed.erase(it);
    }
    r.markers.push_back(std::move(m));
  }
  for (const auto& [id, p] : surveyed) r.unknown.push_back(id);
  r.planned_analysis = estimation::analyze(plan);
  r.as_built_analysis = estimation::analyze(r.as_built);
  return r;
}

nlohmann::json as_built_json(const AsBuiltReport& r) {
  using nlohmann::json;
  json markers = json::array();
  for (const auto& m : r.markers) {
    json j{{"id", m.id}, {"planned", {m.planned.x(), m.planned.y()}}, {"moved", m.moved}};
    if (m.surveyed) {
      j["surveyed"] = {m.surveyed->x(), m.surveyed->y()};
      j["displacement"] = m.displacement;
    } else {
      j["surveyed"] = nullptr;
      j["missing"] = true;
    }
    markers.push_back(std::move(j));
  }
  auto trajectories = [](const estimation::ProjectAnalysis& a) {
    json t = json::array();
    for (const auto& ta : a.trajectories)
      t.push_back({{"T", ta.trajectory.T()}, {"t_max", ta.apriori.t_max}, {"holds", ta.guarantee_holds()}});
    return t;
  };
  return {{"format", "waymark-asbuilt"},
          {"version", 1},
          {"tolerance", r.tolerance},
          {"moved", r.moved_count()},
          {"missing", r.missing_count()},
          {"unknown", r.unknown},
          {"markers", std::move(markers)},
          {"planned",
           {{"holds", r.planned_analysis.guarantee_holds()}, {"trajectories", trajectories(r.planned_analysis)}}},
          {"as_built",
           {{"holds", r.as_built_analysis.guarantee_holds()}, {"trajectories", trajectories(r.as_built_analysis)}}}};
}

}  // namespace waymark::io
