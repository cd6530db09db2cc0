#include "core/scene/input.hpp"

#include <cmath>

namespace waymark::scene {
namespace {

using nlohmann::json;

const json* member(const json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

std::optional<double> number(const json* j) {
  if (j && j->is_number()) {
    const double v = j->get<double>();
    if (std::isfinite(v)) return v;
  }
  return std::nullopt;
}

std::optional<Point> point(const json& j) {
  if (j.is_array() && j.size() == 2 && j[0].is_number() && j[1].is_number())
    return Point(j[0].get<double>(), j[1].get<double>());
  if (auto x = number(member(j, "x")), y = number(member(j, "y")); x && y) return Point(*x, *y);
  return std::nullopt;
}

}  // namespace

std::optional<MonteCarloSummary> montecarlo_summary(const json& section) {
  const json* src = &section;
  auto p = number(member(*src, "p_mc"));
  for (const char* sub : {"result", "results"}) {
    if (p) break;
    if (const json* s = member(section, sub)) {
      src = s;
      p = number(member(*s, "p_mc"));
    }
  }
  if (!p) return std::nullopt;
  MonteCarloSummary m;
  m.p_mc = *p;
  for (const char* key : {"interval", "ci"}) {
    const json* iv = member(*src, key);
    if (iv && iv->is_array() && iv->size() == 2 && (*iv)[0].is_number() && (*iv)[1].is_number())
      m.interval = Eigen::Vector2d((*iv)[0].get<double>(), (*iv)[1].get<double>());
  }
  if (auto e = number(member(*src, "episodes"))) m.episodes = static_cast<long long>(*e);
  m.p_run = number(member(*src, "p_run"));
  if (const json* iv = member(*src, "p_run_interval");
      iv && iv->is_array() && iv->size() == 2 && (*iv)[0].is_number() && (*iv)[1].is_number())
    m.p_run_interval = Eigen::Vector2d((*iv)[0].get<double>(), (*iv)[1].get<double>());
  if (const json* v = member(*src, "verdict"); v && v->is_string()) m.verdict = v->get<std::string>();
  if (const json* g = member(*src, "guarantee"); g && *g == "run") {
    m.run_guarantee = true;
    const json* v = member(*src, "run_verdict");
    m.verdict = v && v->is_string() ? v->get<std::string>() : std::string();
  }
  return m;
}

std::string montecarlo_verdict_line(const MonteCarloSummary& m) {
  std::string s = m.run_guarantee ? "Monte Carlo, whole runs," : "Monte Carlo";
  if (m.verdict == "meets")
    s += " meets p_min";
  else if (m.verdict == "fails")
    s += " FAILS p_min";
  else if (m.verdict == "undecided")
    s += " undecided (more episodes needed)";
  if (m.episodes > 0) s += ", " + std::to_string(m.episodes) + " episodes";
  return s;
}

std::string montecarlo_numbers_line(const MonteCarloSummary& m) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "p_MC %.4f", m.p_mc);
  std::string s = buf;
  if (m.interval) std::snprintf(buf, sizeof buf, " [%.4f, %.4f]", m.interval->x(), m.interval->y()), s += buf;
  if (m.p_run) {
    std::snprintf(buf, sizeof buf, ", p_run %.3f", *m.p_run);
    s += buf;
    if (m.p_run_interval)
      std::snprintf(buf, sizeof buf, " [%.3f, %.3f]", m.p_run_interval->x(), m.p_run_interval->y()), s += buf;
  }
  return s;
}

std::optional<MonteCarloSummary> montecarlo_summary(const project::Project& p) {
  return p.montecarlo ? montecarlo_summary(p.montecarlo->extra) : std::nullopt;
}

std::vector<std::vector<Point>> floorplan_outlines(const json& section) {
  std::vector<std::vector<Point>> out;
  const json* lines = member(section, "outlines");
  if (!lines) lines = member(section, "lines");
  if (!lines || !lines->is_array()) return out;
  for (const auto& line : *lines) {
    if (!line.is_array()) continue;
    std::vector<Point> pts;
    for (const auto& q : line)
      if (auto pt = point(q)) pts.push_back(*pt);
    if (pts.size() >= 2) out.push_back(std::move(pts));
  }
  return out;
}

SceneInput input_from_project(const project::Project& p, const estimation::ProjectAnalysis* analysis) {
  SceneInput in;
  in.project = &p;
  in.analysis = analysis;
  in.montecarlo = montecarlo_summary(p);
  in.floorplan = floorplan_outlines(p.floorplan);
  return in;
}

}  // namespace waymark::scene
