#include "core/jobs/missions.hpp"

#include <algorithm>

#include "core/base/error.hpp"
#include "core/estimation/lanes.hpp"
#include "core/model/missions.hpp"

namespace waymark::jobs {

std::vector<std::string> AreaMissions::worst() const {
  std::vector<const montecarlo::TrajectoryResult*> order;
  for (const auto& t : result.trajectories) order.push_back(&t);
  std::stable_sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->p_mc < b->p_mc; });
  std::vector<std::string> out;
  for (size_t i = 0; i < order.size() && i < 3; ++i) out.push_back(order[i]->name);
  return out;
}

std::vector<AreaMissions> draw_missions(const project::Project& p, std::uint64_t seed, int missions) {
  std::vector<AreaMissions> out;
  const auto obstacles = estimation::project_obstacles(p);
  for (size_t i = 0; i < p.areas.size(); ++i) {
    AreaMissions m;
    m.area = p.areas[i].name;
    m.missions = model::random_missions(p.areas[i], static_cast<int>(i), obstacles, p.robot.radius, p.area_speed(i),
                                        missions, seed);
    if (m.missions.empty())
      throw Error("/areas/" + std::to_string(i) + ": area \"" + m.area +
                  "\" has no two connected drivable points apart enough for a mission (10 m, or half the "
                  "drivable part's diagonal)");
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<AreaMissions> validate_areas(const project::Project& p, const montecarlo::Settings& s, int missions,
                                         const montecarlo::BatchFn& on_batch, const base::CancelToken* cancel) {
  auto out = draw_missions(p, s.seed, missions);
  for (size_t i = 0; i < out.size(); ++i) {
    project::Project q = p;
    q.areas.clear();
    q.trajectories = out[i].missions;
    q.d_max = p.area_d_max(i);
    out[i].result = montecarlo::validate(q, s, on_batch, cancel);
  }
  return out;
}

project::Project missions_project(const project::Project& p, const std::vector<AreaMissions>& areas, bool keep_routes) {
  project::Project q = p;
  if (!keep_routes) q.trajectories.clear();
  for (const auto& m : areas) q.trajectories.insert(q.trajectories.end(), m.missions.begin(), m.missions.end());
  for (size_t i = 0; i < p.areas.size(); ++i)
    if (p.areas[i].d_max) q.regions.push_back({p.areas[i].name, p.areas[i].outline, std::nullopt, *p.areas[i].d_max});
  q.areas.clear();
  if (q.montecarlo) q.montecarlo->recorded.reset();  // a run of other routes
  return q;
}

nlohmann::json missions_json(const std::vector<AreaMissions>& areas) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& a : areas) {
    const auto& r = a.result;
    nlohmann::json missions = nlohmann::json::array();
    for (const auto& t : r.trajectories)
      missions.push_back({{"name", t.name},
                          {"T", t.T},
                          {"p_mc", t.p_mc},
                          {"interval", {t.interval.lo, t.interval.hi}},
                          {"p_run", t.p_run},
                          {"verdict", std::string(montecarlo::to_string(t.verdict))}});
    out.push_back({{"name", a.area},
                   {"missions", a.missions.size()},
                   {"episodes", r.episodes_done},
                   {"p_mc", r.p_mc},
                   {"interval", {r.interval.lo, r.interval.hi}},
                   {"p_run", r.p_run},
                   {"p_run_interval", {r.p_run_interval.lo, r.p_run_interval.hi}},
                   {"verdict", std::string(montecarlo::to_string(r.verdict))},
                   {"run_verdict", std::string(montecarlo::to_string(r.run_verdict))},
                   {"worst", a.worst()},
                   {"mission_results", std::move(missions)}});
  }
  return out;
}

montecarlo::Verdict overall_verdict(const montecarlo::Result* routes, const std::vector<AreaMissions>& areas) {
  std::vector<montecarlo::Verdict> all;
  if (routes) all.push_back(routes->decisive());
  for (const auto& a : areas) all.push_back(a.result.decisive());
  if (std::any_of(all.begin(), all.end(), [](auto v) { return v == montecarlo::Verdict::fails; }))
    return montecarlo::Verdict::fails;
  if (!all.empty() && std::all_of(all.begin(), all.end(), [](auto v) { return v == montecarlo::Verdict::meets; }))
    return montecarlo::Verdict::meets;
  return montecarlo::Verdict::undecided;
}

}  // namespace waymark::jobs
