#include "core/imports/asbuilt.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <string_view>

#include "core/base/error.hpp"
#include "core/installation/installation_list.hpp"
#include "core/installation/marker_codes.hpp"

namespace waymark::imports {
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

// A German or French Excel separates with ';' and writes decimal commas: the header line tells.
char survey_delimiter(const std::string& text) {
  size_t header_at = 0;
  while (header_at < text.size() && text[header_at] == '#') {
    const size_t eol = text.find('\n', header_at);
    header_at = eol == std::string::npos ? text.size() : eol + 1;
  }
  const std::string header = text.substr(header_at, text.find('\n', header_at) - header_at);
  return std::count(header.begin(), header.end(), ';') > std::count(header.begin(), header.end(), ',') ? ';' : ',';
}

// The columns the survey is read from, by the header's names; x and y in metres times `scale`.
struct SurveyColumns {
  std::optional<size_t> id, code, x, y;
  double scale = 1.0;
};

SurveyColumns survey_columns(const std::vector<std::string>& header, const std::string& header_line) {
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < header.size(); ++i) {
    const std::string name = lower(header[i]);
    const auto [at, fresh] = col.emplace(name, i);
    // The crew's surveyed columns appended after the planned ones: which is the survey? Never the first silently.
    if (!fresh && !name.empty())
      throw Error(header_line + ": columns " + std::to_string(at->second + 1) + " and " + std::to_string(i + 1) +
                  " are both \"" + header[i] + "\"; keep one (the surveyed values) and rename or remove the other");
  }
  auto find = [&](std::initializer_list<const char*> names) -> std::optional<size_t> {
    for (const char* n : names)
      if (auto it = col.find(n); it != col.end()) return it->second;
    return std::nullopt;
  };
  SurveyColumns c;
  c.id = find({"marker_id", "id", "landmark"});
  c.code = find({"code"});
  c.x = find({"x_m", "x"}), c.y = find({"y_m", "y"});
  if (!c.x || !c.y) {
    c.x = find({"x_mm"}), c.y = find({"y_mm"});
    c.scale = 0.001;
  }
  if ((!c.id && !c.code) || !c.x || !c.y)
    throw Error(header_line +
                ": the header needs an id column (marker_id or id) or a code column, and x, y columns "
                "(x_m/y_m, x/y or x_mm/y_mm)");
  return c;
}

}  // namespace

std::vector<SurveyedMarker> parse_survey_csv(const std::string& text_in, const std::string& source) {
  // Excel's "CSV UTF-8" starts with a byte order mark; it is not part of the first column's name.
  const std::string_view bom = "\xEF\xBB\xBF";
  const std::string text = text_in.compare(0, bom.size(), bom) == 0 ? text_in.substr(bom.size()) : text_in;
  const char delimiter = survey_delimiter(text);
  auto all = installation::parse_csv(text, delimiter);
  // Line numbers as an editor shows them: note lines count, and rows are numbered from 1.
  size_t skipped = 0;
  while (skipped < all.size() && !all[skipped].empty() && !all[skipped][0].empty() && all[skipped][0][0] == '#')
    ++skipped;
  const std::vector<std::vector<std::string>> rows(all.begin() + static_cast<long>(skipped), all.end());
  if (rows.empty()) throw Error(source + ": the survey is empty");
  const SurveyColumns cols = survey_columns(rows[0], source + ": line " + std::to_string(skipped + 1));
  const auto& [id, code, x, y, scale] = cols;
  auto field = [&](const std::string& s) {
    std::string t = s;
    if (delimiter == ';') std::replace(t.begin(), t.end(), ',', '.');
    return t;
  };
  std::vector<SurveyedMarker> out;
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    if (row.size() == 1 && lower(row[0]).empty()) continue;  // blank line
    const int line = static_cast<int>(skipped + r + 1);
    const std::string where = source + ": line " + std::to_string(line);
    const size_t needed = std::max({id.value_or(0), code.value_or(0), *x, *y});
    if (row.size() <= needed) throw Error(where + ": too few fields");
    // One field too many shifts nothing here, but it means the row is not what its header says (issue 19).
    if (row.size() > rows[0].size())
      throw Error(where + ": " + std::to_string(row.size()) + " fields, the header has " +
                  std::to_string(rows[0].size()) + " (a " + (delimiter == ';' ? "';'" : "comma") +
                  " inside an unquoted field?)");
    SurveyedMarker m;
    m.line = line;
    m.source = source;
    if (id) m.id = row[*id];
    if (code && !lower(row[*code]).empty()) {
      const double c = number(row[*code], where);
      if (c < 0 || c != std::floor(c) || c > 1e6) throw Error(where + ": code \"" + row[*code] + "\" is not a code");
      m.code = static_cast<int>(c);
    }
    if (m.id.empty() && !m.code) throw Error(where + ": neither a marker id nor a code");
    m.x = scale * number(field(row[*x]), where);
    m.y = scale * number(field(row[*y]), where);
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
int AsBuiltReport::code_problem_count() const {
  return static_cast<int>(std::count_if(markers.begin(), markers.end(), [](const auto& m) {
    return m.code == CodeCheck::swapped || m.code == CodeCheck::wrong;
  }));
}
int AsBuiltReport::planned_code_strays() const {
  return static_cast<int>(
      std::count_if(strays.begin(), strays.end(), [](const auto& s) { return !s.carries.empty(); }));
}

namespace {

// For each failing route, the markers (moved, missing or wrongly coded) whose planned position alone
// delays or ends the first failure: what to fix first. Candidates nearest to the failure are tried first.
void explain_failures(const project::Project& plan, AsBuiltReport& r) {
  constexpr size_t max_tries = 24;  // each try is one analysis of the route
  for (size_t i = 0; i < r.as_built_analysis.trajectories.size(); ++i) {
    const auto& ta = r.as_built_analysis.trajectories[i];
    const int f = ta.first_failure();
    if (f < 0) continue;
    AsBuiltFailure fail;
    fail.trajectory = static_cast<int>(i);
    fail.t = f;
    fail.at = ta.trajectory.x[f].head<2>();
    std::vector<std::pair<double, const AsBuiltMarker*>> off;
    for (const auto& m : r.markers)
      if (!m.counts() || m.moved) off.emplace_back((m.planned - fail.at).norm(), &m);
    std::sort(off.begin(), off.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    project::Project one = r.as_built;
    one.trajectories = {plan.trajectories[i]};
    for (size_t k = 0; k < off.size() && k < max_tries; ++k) {
      project::Project q = one;
      const auto* m = off[k].second;
      auto it = std::find_if(q.landmarks.begin(), q.landmarks.end(), [&](const auto& l) { return l.id == m->id; });
      if (it == q.landmarks.end()) {
        auto pl =
            std::find_if(plan.landmarks.begin(), plan.landmarks.end(), [&](const auto& l) { return l.id == m->id; });
        q.landmarks.push_back(*pl);
      } else {
        it->x = m->planned.x(), it->y = m->planned.y();
      }
      const auto a = estimation::analyze(q);
      const int g = a.trajectories[0].first_failure();
      if (g < 0 || g > f) fail.causes.push_back(m->id);
    }
    r.failures.push_back(std::move(fail));
  }
}

// The planned markers by id and by code, and the survey row each planned marker is matched to.
struct SurveyMatch {
  std::map<std::string, const installation::InstallationRow*> row_of;
  std::map<int, std::vector<std::string>> planned_with_code;  // a reused code has several markers
  std::map<std::string, const SurveyedMarker*> matched;
  std::map<std::string, bool> via_code;

  explicit SurveyMatch(const installation::InstallationList& list) {
    for (const auto& row : list.rows) row_of[row.id] = &row, planned_with_code[row.code].push_back(row.id);
  }

  // Each row to a planned marker: by id first; a row without a planned id by its code, when that code's
  // marker is not surveyed by id already. The rows matched to none are the report's strays.
  void match(const std::vector<SurveyedMarker>& survey, AsBuiltReport& r) {
    std::vector<const SurveyedMarker*> rest;
    for (const auto& s : survey) {
      if (!s.id.empty() && row_of.count(s.id)) {
        if (matched.count(s.id))
          throw Error((s.source.empty() ? std::string("the survey") : s.source) + ": lines " +
                      std::to_string(matched[s.id]->line) + " and " + std::to_string(s.line) + ": marker " + s.id +
                      " surveyed twice; each marker is surveyed once: delete or correct one of the rows");
        matched[s.id] = &s;
      } else {
        rest.push_back(&s);
      }
    }
    for (const auto* s : rest) {
      std::string carries;
      if (s->code) {
        const auto it = planned_with_code.find(*s->code);
        if (it != planned_with_code.end()) {
          // A reused code names the nearest planned marker with it.
          auto distance = [&](const std::string& id) { return std::hypot(row_of[id]->x - s->x, row_of[id]->y - s->y); };
          carries = *std::min_element(it->second.begin(), it->second.end(),
                                      [&](const auto& a, const auto& b) { return distance(a) < distance(b); });
          if (!matched.count(carries)) {
            matched[carries] = s;
            via_code[carries] = true;
            continue;
          }
        }
      }
      r.strays.push_back({s->line, s->id, {s->x, s->y}, s->code, carries});
    }
  }

  // Duplicate codes: two rows with one code that the plan gives to one marker only.
  void duplicate_codes(const std::vector<SurveyedMarker>& survey, AsBuiltReport& r) const {
    std::map<int, std::vector<int>> lines_with;
    for (const auto& s : survey)
      if (s.code) lines_with[*s.code].push_back(s.line);
    for (const auto& [code, lines] : lines_with) {
      const auto it = planned_with_code.find(code);
      const size_t planned = it == planned_with_code.end() ? 0 : it->second.size();
      if (lines.size() > std::max<size_t>(planned, 1)) r.duplicate_codes.emplace_back(code, lines);
    }
  }

  // Every planned marker as the survey found it, in the plan's order.
  void markers(const project::Project& plan, double tolerance, AsBuiltReport& r) const {
    for (const auto& l : plan.landmarks) {
      const installation::InstallationRow& row = *row_of.at(l.id);
      AsBuiltMarker m;
      m.id = l.id;
      m.number = row.number;
      m.planned_code = row.code;
      m.planned = l.position();
      if (auto it = matched.find(l.id); it != matched.end()) {
        const SurveyedMarker& s = *it->second;
        m.surveyed = Eigen::Vector2d(s.x, s.y);
        m.displacement = (*m.surveyed - m.planned).norm();
        m.moved = m.displacement > tolerance;
        m.by_code = via_code.count(l.id) > 0;
        m.surveyed_code = s.code;
        if (s.code) m.code = *s.code == row.code ? CodeCheck::matches : CodeCheck::wrong;
      }
      r.markers.push_back(std::move(m));
    }
  }
};

// Swapped: A carries B's planned code and B carries A's.
void mark_swapped_codes(std::vector<AsBuiltMarker>& markers) {
  std::map<int, const AsBuiltMarker*> by_planned_code;
  for (const auto& m : markers) by_planned_code[m.planned_code] = &m;
  for (auto& m : markers)
    if (m.code == CodeCheck::wrong)
      if (const auto it = by_planned_code.find(*m.surveyed_code); it != by_planned_code.end()) {
        m.code_of = it->second->id;
        if (it->second->surveyed_code == m.planned_code) m.code = CodeCheck::swapped;
      }
}

// The project as built: the plan with the markers that count, where they were surveyed.
project::Project as_built_project(const project::Project& plan, const std::vector<AsBuiltMarker>& markers) {
  project::Project b = plan;
  b.landmarks.clear();
  for (size_t i = 0; i < plan.landmarks.size(); ++i) {
    const auto& m = markers[i];
    if (!m.counts()) continue;
    project::Landmark l = plan.landmarks[i];
    l.x = m.surveyed->x(), l.y = m.surveyed->y();
    l.fixed = true;  // it is installed now
    b.landmarks.push_back(std::move(l));
  }
  return b;
}

}  // namespace

AsBuiltReport check_as_built(const project::Project& plan, const std::vector<SurveyedMarker>& survey, double tolerance,
                             const std::string& family) {
  if (!(tolerance >= 0)) throw Error("as-built: the tolerance must be >= 0");
  AsBuiltReport r;
  r.tolerance = tolerance;
  r.surveyed = survey.size();
  installation::InstallationOptions io;
  io.family = family.empty() ? installation::default_marker_family(plan) : family;
  const installation::InstallationList list = installation::installation_list(plan, io);
  r.family = list.family;
  SurveyMatch matching(list);
  matching.match(survey, r);
  matching.duplicate_codes(survey, r);
  matching.markers(plan, tolerance, r);
  mark_swapped_codes(r.markers);
  r.as_built = as_built_project(plan, r.markers);
  r.planned_analysis = estimation::analyze(plan);
  r.as_built_analysis = estimation::analyze(r.as_built);
  explain_failures(plan, r);
  return r;
}

nlohmann::json as_built_json(const AsBuiltReport& r) {
  using nlohmann::json;
  auto code_check = [](CodeCheck c) {
    switch (c) {
      case CodeCheck::not_surveyed: return "not surveyed";
      case CodeCheck::matches: return "matches";
      case CodeCheck::swapped: return "swapped";
      case CodeCheck::wrong: return "wrong";
    }
    return "";
  };
  json markers = json::array();
  for (const auto& m : r.markers) {
    json j{{"id", m.id},
           {"number", m.number},
           {"planned", {m.planned.x(), m.planned.y()}},
           {"moved", m.moved},
           {"planned_code", m.planned_code},
           {"code", code_check(m.code)}};
    if (m.surveyed) {
      j["surveyed"] = {m.surveyed->x(), m.surveyed->y()};
      j["displacement"] = m.displacement;
      j["matched_by"] = m.by_code ? "code" : "id";
      j["surveyed_code"] = m.surveyed_code ? json(*m.surveyed_code) : json(nullptr);
      if (!m.code_of.empty()) j["carries_code_of"] = m.code_of;
    } else {
      j["surveyed"] = nullptr;
      j["missing"] = true;
    }
    markers.push_back(std::move(j));
  }
  json strays = json::array(), unknown = json::array();
  for (const auto& s : r.strays) {
    strays.push_back({{"line", s.line},
                      {"id", s.id},
                      {"at", {s.at.x(), s.at.y()}},
                      {"code", s.code ? json(*s.code) : json(nullptr)},
                      {"carries_code_of", s.carries.empty() ? json(nullptr) : json(s.carries)}});
    if (!s.id.empty()) unknown.push_back(s.id);
  }
  json duplicates = json::array();
  for (const auto& [code, lines] : r.duplicate_codes) duplicates.push_back({{"code", code}, {"lines", lines}});
  json failures = json::array();
  for (const auto& f : r.failures)
    failures.push_back({{"trajectory", f.trajectory}, {"t", f.t}, {"at", {f.at.x(), f.at.y()}}, {"causes", f.causes}});
  auto trajectories = [](const estimation::ProjectAnalysis& a) {
    json t = json::array();
    for (const auto& ta : a.trajectories)
      t.push_back({{"T", ta.trajectory.T()}, {"t_max", ta.apriori.t_max}, {"holds", ta.guarantee_holds()}});
    return t;
  };
  return {{"format", "waymark-asbuilt"},
          {"version", 1},
          {"tolerance", r.tolerance},
          {"family", r.family},
          {"moved", r.moved_count()},
          {"missing", r.missing_count()},
          {"code_problems", r.code_problem_count()},
          {"unknown", unknown},
          {"strays", std::move(strays)},
          {"duplicate_codes", std::move(duplicates)},
          {"markers", std::move(markers)},
          {"failures", std::move(failures)},
          {"planned",
           {{"holds", r.planned_analysis.guarantee_holds()}, {"trajectories", trajectories(r.planned_analysis)}}},
          {"as_built",
           {{"holds", r.as_built_analysis.guarantee_holds()}, {"trajectories", trajectories(r.as_built_analysis)}}}};
}

}  // namespace waymark::imports
