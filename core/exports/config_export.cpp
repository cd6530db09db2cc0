#include "core/exports/config_export.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/scene/input.hpp"

namespace waymark::exports {
namespace {

using nlohmann::json;

json polygon_json(const model::Polygon& poly) {
  json pts = json::array();
  for (const auto& q : poly) pts.push_back({q.x(), q.y()});
  return pts;
}

json trajectory_json(const estimation::TrajectoryAnalysis& ta, double dt) {
  const auto& a = ta.apriori.a;
  const auto& d = ta.lin.d_max;
  const int T = ta.trajectory.T();
  json j;
  j["name"] = ta.trajectory.name;
  j["T"] = T;
  j["duration_s"] = T * dt;
  j["length_m"] = ta.trajectory.length;
  j["t_max"] = ta.apriori.t_max;
  j["guarantee_holds"] = ta.guarantee_holds();
  if (!a.empty()) {
    const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
    const double mean = std::accumulate(a.begin(), a.end(), 0.0) / static_cast<double>(a.size());
    int failing = 0;
    for (size_t t = 0; t < a.size() && t < d.size(); ++t) failing += a[t] > d[t];
    const auto& xw = ta.trajectory.x[ta.worst_t];
    j["a"] = {{"min_m", *lo},
              {"max_m", *hi},
              {"mean_m", mean},
              {"final_m", a.back()},
              {"worst_ratio", ta.worst_ratio},
              {"worst_t", ta.worst_t},
              {"worst_at", {xw[0], xw[1]}},
              {"failing_steps", failing}};
  }
  if (const int f = ta.first_failure(); f >= 0 && f <= T) {
    const auto& xf = ta.trajectory.x[f];
    j["first_failure"] = {{"t", f}, {"at", {xf[0], xf[1]}}, {"a_m", a[f]}, {"d_max_m", d[f]}};
  } else {
    j["first_failure"] = nullptr;
  }
  return j;
}

}  // namespace

json config_export_json(const project::Project& p, const estimation::ProjectAnalysis& a,
                        const std::optional<project::MonteCarloSummary>& mc) {
  const auto& r = p.robot;
  json j;
  j["waymark_config"] = config_export_version;
  j["project"] = {{"name", p.name},
                  {"description", p.description},
                  {"bounds", {p.bounds[0], p.bounds[1], p.bounds[2], p.bounds[3]}}};
  j["guarantee"] = {{"p_min", p.p_min}, {"c", estimation::confidence_scale(p.p_min)}, {"d_max_m", p.d_max}};
  j["robot"] = {{"profile", r.name},
                {"sensor", std::string(model::to_string(p.sensor))},
                {"dt_s", r.dt},
                {"sigma_v", r.sigma_v},
                {"sigma_omega", r.sigma_omega},
                {"sigma_r", r.sigma_r},
                {"sigma_b", r.sigma_b},
                {"fov_m", r.fov},
                {"cruise_speed", r.cruise_speed}};
  j["landmarks"] = json::array();
  for (const auto& l : p.landmarks) {
    json lj = {{"id", l.id}, {"x", l.x}, {"y", l.y}, {"fixed", l.fixed}};
    if (l.height) lj["height"] = *l.height;
    if (!l.label.empty()) lj["label"] = l.label;
    j["landmarks"].push_back(std::move(lj));
  }
  j["regions"] = json::array();
  for (const auto& reg : p.regions)
    j["regions"].push_back({{"name", reg.name}, {"d_max_m", reg.d_max}, {"polygon", polygon_json(reg.polygon)}});
  j["trajectories"] = json::array();
  for (const auto& ta : a.trajectories) j["trajectories"].push_back(trajectory_json(ta, r.dt));
  j["guarantee_holds"] = a.guarantee_holds();
  if (mc) {
    json m = {{"p_mc", mc->p_mc}};
    if (mc->interval) m["interval"] = {(*mc->interval)[0], (*mc->interval)[1]};
    if (mc->episodes > 0) m["episodes"] = mc->episodes;
    if (mc->p_run) m["p_run"] = *mc->p_run;
    if (mc->p_run_interval) m["p_run_interval"] = {(*mc->p_run_interval)[0], (*mc->p_run_interval)[1]};
    if (mc->verdict) m["verdict"] = std::string(project::to_string(*mc->verdict));
    j["montecarlo"] = std::move(m);
  } else {
    j["montecarlo"] = nullptr;  // not run
  }
  return j;
}

}  // namespace waymark::exports
