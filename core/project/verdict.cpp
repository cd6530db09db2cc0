#include "core/project/verdict.hpp"

#include <cmath>
#include <cstdio>

#include "core/base/error.hpp"

namespace waymark::project {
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

std::optional<Eigen::Vector2d> pair(const json* iv) {
  if (iv && iv->is_array() && iv->size() == 2 && (*iv)[0].is_number() && (*iv)[1].is_number())
    return Eigen::Vector2d((*iv)[0].get<double>(), (*iv)[1].get<double>());
  return std::nullopt;
}

std::optional<Verdict> parse(std::string_view s) {
  if (s == "meets") return Verdict::meets;
  if (s == "fails") return Verdict::fails;
  if (s == "undecided") return Verdict::undecided;
  return std::nullopt;
}

std::optional<Verdict> verdict_of(const json* v) {
  if (!v || !v->is_string()) return std::nullopt;
  return parse(v->get<std::string>());
}

}  // namespace

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::meets: return "meets";
    case Verdict::fails: return "fails";
    case Verdict::undecided: return "undecided";
  }
  return "undecided";
}

Verdict verdict_from_string(std::string_view text) {
  if (const auto v = parse(text)) return *v;
  throw Error("unknown verdict \"" + std::string(text) + "\": expected meets, fails or undecided");
}

std::optional<MonteCarloSummary> read_montecarlo_summary(const json& j) {
  const json* src = &j;
  auto p = number(member(*src, "p_mc"));
  for (const char* sub : {"result", "results"}) {
    if (p) break;
    if (const json* s = member(j, sub)) {
      src = s;
      p = number(member(*s, "p_mc"));
    }
  }
  if (!p) return std::nullopt;
  MonteCarloSummary m;
  m.p_mc = *p;
  for (const char* key : {"interval", "ci"})
    if (auto iv = pair(member(*src, key))) m.interval = iv;
  if (auto e = number(member(*src, "episodes"))) m.episodes = static_cast<long long>(*e);
  m.p_run = number(member(*src, "p_run"));
  m.p_run_interval = pair(member(*src, "p_run_interval"));
  m.verdict = verdict_of(member(*src, "verdict"));
  if (const json* g = member(*src, "guarantee"); g && *g == "run") {
    m.run_guarantee = true;
    m.verdict = verdict_of(member(*src, "run_verdict"));
  }
  return m;
}

const char* verdict_word(Verdict v) {
  switch (v) {
    case Verdict::meets: return "meets";
    case Verdict::fails: return "FAILS";
    case Verdict::undecided: return "undecided";
  }
  return "undecided";
}

const char* verdict_mark(Verdict v) {
  switch (v) {
    case Verdict::meets: return "ok";
    case Verdict::fails: return "FAIL";
    case Verdict::undecided: return "?";
  }
  return "?";
}

const char* verdict_phrase(Verdict v) {
  switch (v) {
    case Verdict::meets: return "meets p_min";
    case Verdict::fails: return "FAILS p_min";
    case Verdict::undecided: return "undecided (more episodes needed)";
  }
  return "undecided (more episodes needed)";
}

const char* apriori_word(bool holds) { return holds ? "holds" : "FAILS"; }

const char* meets_reason(bool run_guarantee) {
  return run_guarantee ? "meets p_min for whole runs: p_run's 95% interval lies at or above p_min on every trajectory"
                       : "meets p_min: the 95% interval over episodes lies at or above p_min on every trajectory";
}

std::string montecarlo_verdict_line(const MonteCarloSummary& m) {
  std::string s = m.run_guarantee ? "Monte Carlo, whole runs," : "Monte Carlo";
  if (m.verdict) s += std::string(" ") + verdict_phrase(*m.verdict);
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

}  // namespace waymark::project
