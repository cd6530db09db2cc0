#include "core/jobs/compare.hpp"

#include <cstdio>

#include "core/montecarlo/montecarlo.hpp"

namespace waymark::jobs {

CompareTable compare_methods(const std::vector<project::Project>& projects, const CompareOptions& options) {
  CompareTable t;
  t.methods = {placement::Method::greedy, placement::Method::on_trajectory, placement::Method::on_grid,
               placement::Method::random};
  t.episodes = options.run_montecarlo ? options.validation.episodes : 0;
  t.until_decided = options.run_montecarlo && options.validation.until_decided;
  for (const auto& p : projects) t.projects.push_back(p.name);
  for (placement::Method m : t.methods) {
    std::vector<CompareCell> row;
    for (const auto& p : projects) {
      placement::Options o;
      o.method = m;
      o.threads = options.threads;
      o.seed = options.seed;
      o.cancel = options.cancel;
      const placement::Result r = placement::place_landmarks(p, o);
      CompareCell c;
      c.valid = r.valid;
      c.landmarks = r.placed_count + r.fixed_count;
      c.seconds = r.seconds;
      if (r.valid && options.run_montecarlo) {
        project::Project planned = p;
        planned.landmarks = r.landmarks;
        montecarlo::Settings s = options.validation;
        s.seed = options.seed;
        s.threads = options.threads;
        const auto mc = montecarlo::validate(planned, s, {}, options.cancel);
        c.p_mc = mc.p_mc;
        c.p_mc_low = mc.interval.lo;
        c.p_mc_high = mc.interval.hi;
        c.p_run = mc.p_run;
        c.p_run_low = mc.p_run_interval.lo;
        c.p_run_high = mc.p_run_interval.hi;
        c.verdict = mc.verdict;
        c.run_verdict = mc.run_verdict;
        c.episodes = mc.episodes_done;
      }
      row.push_back(c);
    }
    t.cells.push_back(std::move(row));
  }
  return t;
}

std::string compare_text(const CompareTable& t) {
  std::string out;
  char buf[128];
  auto cell_text = [&](const std::string& s) {
    std::snprintf(buf, sizeof buf, " %14s", s.c_str());
    out += buf;
  };
  std::snprintf(buf, sizeof buf, "%-16s", "landmarks");
  out += buf;
  for (size_t j = 0; j < t.projects.size(); ++j) cell_text("P" + std::to_string(j + 1));
  out += "\n";
  for (size_t i = 0; i < t.methods.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%-16s", std::string(placement::to_string(t.methods[i])).c_str());
    out += buf;
    for (const auto& c : t.cells[i]) cell_text(c.valid ? std::to_string(c.landmarks) : "-");
    out += "\n";
  }
  // One block per measure: the point value and its verdict against p_min in each cell, the 95% interval
  // over episodes on the row below.
  auto block = [&](const char* title, auto value, auto low, auto high, auto verdict_of) {
    out += title;
    for (size_t i = 0; i < t.methods.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%-16s", std::string(placement::to_string(t.methods[i])).c_str());
      out += buf;
      for (const auto& c : t.cells[i]) {
        char v[48];
        std::snprintf(v, sizeof v, "%.4f %s", value(c), project::verdict_mark(verdict_of(c)));
        cell_text(c.p_mc ? v : "-");
      }
      out += "\n";
      std::snprintf(buf, sizeof buf, "%-16s", "");
      out += buf;
      for (const auto& c : t.cells[i]) {
        char v[48];
        std::snprintf(v, sizeof v, "%.4f-%.4f", low(c), high(c));
        cell_text(c.p_mc ? v : "");
      }
      out += "\n";
    }
  };
  if (t.episodes > 0) {
    std::snprintf(buf, sizeof buf,
                  "p_MC, 95%% over episodes (%s%lld episodes; ok meets p_min, FAIL fails, ? undecided)\n",
                  t.until_decided ? "auto, at most " : "", static_cast<long long>(t.episodes));
    block(
        buf, [](const CompareCell& c) { return *c.p_mc; }, [](const CompareCell& c) { return c.p_mc_low; },
        [](const CompareCell& c) { return c.p_mc_high; }, [](const CompareCell& c) { return c.verdict; });
    block(
        "p_run: runs never outside d_max, 95% Wilson over episodes\n", [](const CompareCell& c) { return c.p_run; },
        [](const CompareCell& c) { return c.p_run_low; }, [](const CompareCell& c) { return c.p_run_high; },
        [](const CompareCell& c) { return c.run_verdict; });
  }
  for (size_t j = 0; j < t.projects.size(); ++j) out += "P" + std::to_string(j + 1) + ": " + t.projects[j] + "\n";
  return out;
}

nlohmann::json compare_json(const CompareTable& t) {
  nlohmann::json j;
  j["waymark_compare"] = 1;
  j["episodes"] = t.episodes;  // the cap when until_decided
  j["until_decided"] = t.until_decided;
  j["projects"] = t.projects;
  j["methods"] = nlohmann::json::array();
  for (size_t i = 0; i < t.methods.size(); ++i) {
    nlohmann::json cells = nlohmann::json::array();
    for (const auto& c : t.cells[i]) {
      nlohmann::json cj = {{"valid", c.valid},
                           {"landmarks", c.valid ? nlohmann::json(c.landmarks) : nlohmann::json(nullptr)},
                           {"seconds", c.seconds}};
      cj["p_mc"] = c.p_mc ? nlohmann::json(*c.p_mc) : nlohmann::json(nullptr);
      if (c.p_mc) {
        cj["p_mc_interval"] = {c.p_mc_low, c.p_mc_high};
        cj["p_run"] = c.p_run;
        cj["p_run_interval"] = {c.p_run_low, c.p_run_high};
        cj["verdict"] = std::string(montecarlo::to_string(c.verdict));
        cj["run_verdict"] = std::string(montecarlo::to_string(c.run_verdict));
        cj["episodes"] = c.episodes;
      }
      cells.push_back(cj);
    }
    j["methods"].push_back({{"method", std::string(placement::to_string(t.methods[i]))}, {"cells", cells}});
  }
  return j;
}

}  // namespace waymark::jobs
