#include "core/formation/formation_json.hpp"

#include <cmath>
#include <map>

#include "core/base/error.hpp"
#include "core/base/json_reader.hpp"

namespace waymark::formation {

using base::JsonReader;
using nlohmann::json;

namespace {

Robot read_robot(JsonReader r, size_t index) {
  r.expect_object();
  Robot out;
  out.id = r.string("id", std::to_string(index + 1));
  if (out.id.empty()) r.at("id").fail("a robot id must not be empty");
  out.position = {r.at("x").finite_number(), r.at("y").finite_number()};
  // Ranges far beyond any robot, so that no product of them overflows (issue 45: sigma_0 1e200 gave -nan).
  out.sigma_V = r.at("sigma_V").within(1e-9, 100.0, "m/s");
  out.sigma_phi = r.at("sigma_phi").within(1e-9, M_PI, "rad");
  out.sigma_rho = r.at("sigma_rho").within(1e-9, 1000.0, "m");
  out.sigma_theta = r.at("sigma_theta").within(1e-9, M_PI, "rad");
  if (r.has("sigma_alpha")) {
    JsonReader a = r.at("sigma_alpha");
    if (!a.value().is_null()) out.sigma_alpha = a.within(1e-9, 1000.0, "m");
  }
  return out;
}

JsonReader element(const JsonReader& r, size_t i) { return r.at(i); }

int robot_index(JsonReader r, const std::map<std::string, int>& ids, int n) {
  if (r.value().is_string()) {
    const auto it = ids.find(r.string());
    if (it == ids.end()) r.fail("no robot has the id \"" + r.string() + "\"");
    return it->second;
  }
  const int k = r.integer();
  if (k < 0 || k >= n) r.fail("robot index " + std::to_string(k) + " is out of range 0.." + std::to_string(n - 1));
  return k;
}

Rpmg read_rpmg(JsonReader r, const std::vector<Robot>& robots) {
  r.expect_object();
  Rpmg g;
  const int n = static_cast<int>(robots.size());
  if (r.has("preset")) {
    JsonReader p = r.at("preset");
    const std::string name = p.string();  // its own error already names the place
    try {
      g.preset = preset_from_string(name);
    } catch (const Error& e) {
      p.fail(e.what());
    }
  }
  if (r.has("k")) {
    JsonReader k = r.at("k");
    g.k = k.integer();
    if (g.k < 1 || g.k > n - 1) k.fail("k must be in 1.." + std::to_string(n - 1) + ", got " + std::to_string(g.k));
  }
  if (r.has("sensing_range")) {
    JsonReader s = r.at("sensing_range");
    if (!s.value().is_null()) g.sensing_range = s.positive();
  }
  if (r.has("edges")) {
    JsonReader es = r.at("edges");
    std::map<std::string, int> ids;
    for (int i = 0; i < n; ++i) ids[robots[i].id] = i;
    for (size_t e = 0, m = es.size(); e < m; ++e) {
      JsonReader pair = es.at(e);
      if (pair.size() != 2) pair.fail("an edge is [i, j] (\"i measures j\")");
      const Edge edge{robot_index(element(pair, 0), ids, n), robot_index(element(pair, 1), ids, n)};
      if (edge.i == edge.j) pair.fail("robot " + robots[edge.i].id + " cannot measure itself");
      for (const Edge& seen : g.edges)
        if (seen == edge) pair.fail("edge " + robots[edge.i].id + " -> " + robots[edge.j].id + " is listed twice");
      g.edges.push_back(edge);
    }
    if (g.preset == GraphPreset::free && g.edges.empty()) es.fail("the RPMG has no edges: no robot measures another");
  } else if (g.preset == GraphPreset::free) {
    r.fail("a free RPMG needs \"edges\"");
  }
  return g;
}

}  // namespace

FormationSection parse_formation_section(const json& section, const std::string& source,
                                         std::vector<std::string>* warnings) {
  FormationSection out;
  JsonReader r(section, source, "/formation", warnings);
  r.expect_object();
  Team& t = out.team;
  t.motion.V_o = r.at("V_o").within(1e-6, 100.0, "m/s");
  t.motion.phi_o = r.within("phi_o", 0.0, -2.0 * M_PI, 2.0 * M_PI, "rad");
  t.motion.dt = r.at("dt").within(1e-4, 10.0, "s");
  {
    auto d = r.at("d_min");
    t.d_min = d.positive();
    if (t.d_min > 1000.0) d.fail("d_min must be at most 1000 m (the closest two robots may come)");
  }
  {
    JsonReader rs = r.at("robots");
    const size_t n = rs.size();
    if (n < 2) rs.fail("a formation needs at least 2 robots, got " + std::to_string(n));
    if (n > static_cast<size_t>(max_robots))
      rs.fail(std::to_string(n) + " robots are more than this build handles (" + std::to_string(max_robots) + ")");
    std::map<std::string, size_t> ids;
    for (size_t i = 0; i < n; ++i) {
      t.robots.push_back(read_robot(rs.at(i), i));
      if (!ids.emplace(t.robots.back().id, i).second)
        rs.at(i).fail("duplicate robot id \"" + t.robots.back().id + "\"");
    }
  }
  if (r.has("rpmg")) t.rpmg = read_rpmg(r.at("rpmg"), t.robots);
  if (r.has("optimizer")) {
    JsonReader o = r.at("optimizer");
    o.expect_object();
    if (o.has("seed")) {
      JsonReader s = o.at("seed");
      if (!s.value().is_number_unsigned()) s.fail("expected an integer >= 0");
      out.optimizer.seed = s.value().get<std::uint64_t>();
    }
    if (o.has("starts")) {
      JsonReader s = o.at("starts");
      out.optimizer.starts = s.integer();
      if (out.optimizer.starts < 0) s.fail("expected an integer >= 0 (0: automatic)");
    }
    out.optimizer.time_limit_s = o.within("time_limit_s", 0.0, 0.0, 86400.0, "s");
  }
  if (r.has("ekf")) {
    JsonReader e = r.at("ekf");
    e.expect_object();
    if (e.has("steps")) {
      JsonReader s = e.at("steps");
      out.ekf.steps = s.integer();
      if (out.ekf.steps < 2 || out.ekf.steps > 1000000) s.fail("expected 2..1000000 steps");
    }
    if (e.has("seed")) {
      JsonReader s = e.at("seed");
      if (!s.value().is_number_unsigned()) s.fail("expected an integer >= 0");
      out.ekf.seed = s.value().get<std::uint64_t>();
    }
    out.ekf.sigma_0 = e.within("sigma_0", out.ekf.sigma_0, 1e-9, 1000.0, "m");
  }
  out.extra = r.unread();
  return out;
}

void validate_section(const FormationSection& section, const std::string& source) {
  try {
    validate(section.team);  // what a single value cannot show (names the robot)
  } catch (const Error& e) {
    throw Error(source + ": /formation: " + e.what());
  }
}

namespace {
// The robots as both the project section and the waymark_formation document write them.
json robots_json(const Team& t) {
  json robots = json::array();
  for (const Robot& r : t.robots) {
    json jr{{"id", r.id},
            {"x", r.position.x()},
            {"y", r.position.y()},
            {"sigma_V", r.sigma_V},
            {"sigma_phi", r.sigma_phi},
            {"sigma_rho", r.sigma_rho},
            {"sigma_theta", r.sigma_theta}};
    jr["sigma_alpha"] = r.sigma_alpha ? json(*r.sigma_alpha) : json(nullptr);
    robots.push_back(jr);
  }
  return robots;
}
}  // namespace

json formation_section_json(const FormationSection& s) {
  const Team& t = s.team;
  json j = s.extra;
  j["V_o"] = t.motion.V_o;
  j["phi_o"] = t.motion.phi_o;
  j["dt"] = t.motion.dt;
  j["d_min"] = t.d_min;
  j["robots"] = robots_json(t);
  json g;
  g["preset"] = preset_name(t.rpmg.preset);
  if (t.rpmg.preset == GraphPreset::nearest_k) g["k"] = t.rpmg.k;
  if (t.rpmg.preset == GraphPreset::free) {
    json edges = json::array();
    for (const Edge& e : t.rpmg.edges) edges.push_back({t.robots[e.i].id, t.robots[e.j].id});
    g["edges"] = edges;
  }
  if (t.rpmg.sensing_range) g["sensing_range"] = *t.rpmg.sensing_range;
  j["rpmg"] = g;
  j["optimizer"] = {
      {"seed", s.optimizer.seed}, {"starts", s.optimizer.starts}, {"time_limit_s", s.optimizer.time_limit_s}};
  j["ekf"] = {{"steps", s.ekf.steps}, {"seed", s.ekf.seed}, {"sigma_0", s.ekf.sigma_0}};
  return j;
}

json formation_result_json(const Team& t, const SteadyState& ss) {
  json j;
  j["waymark_formation"] = 1;
  j["V_o"] = t.motion.V_o;
  j["phi_o"] = t.motion.phi_o;
  j["dt"] = t.motion.dt;
  j["d_min"] = t.d_min;
  j["trace"] = ss.trace;
  j["robots"] = robots_json(t);
  json edges = json::array();
  for (const Edge& e : ss.edges) edges.push_back({e.i, e.j});
  j["edges"] = edges;
  json P = json::array();
  for (int r = 0; r < ss.P_inf.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < ss.P_inf.cols(); ++c) row.push_back(ss.P_inf(r, c));
    P.push_back(row);
  }
  j["P_inf"] = P;
  return j;
}

}  // namespace waymark::formation
