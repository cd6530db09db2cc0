#pragma once
// The truth for free-navigation areas (docs/model.md, Free navigation, Missions): per area, random missions
// driven by the real loop, with p_MC, p_run and the verdict pooled over their episodes and steps.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/montecarlo/montecarlo.hpp"

namespace waymark::jobs {

inline constexpr int default_missions = 50;

struct AreaMissions {
  std::string area;
  std::vector<model::TrajectorySpec> missions;
  montecarlo::Result result;  // over the missions alone
  // The missions with the lowest p_MC, worst first (at most three).
  std::vector<std::string> worst() const;
};

// The missions of every area, drawn with `seed` (results left empty). Throws waymark::Error naming the area
// when it has no two connected drivable points apart enough (model::random_missions).
std::vector<AreaMissions> draw_missions(const project::Project& p, std::uint64_t seed, int missions);

// The missions of every area, drawn with the settings' seed, each area validated on its own: the project's
// landmarks, robot and floor plan, the area's d_max, the robot starting at rest with its sigma0.
std::vector<AreaMissions> validate_areas(const project::Project& p, const montecarlo::Settings& s, int missions,
                                         const montecarlo::BatchFn& on_batch = {},
                                         const base::CancelToken* cancel = nullptr);

// The missions as a project to replay them: the project less its areas, with the missions as its routes (after
// its drawn ones with `keep_routes`) and each area with its own d_max as a region.
project::Project missions_project(const project::Project& p, const std::vector<AreaMissions>& areas,
                                  bool keep_routes = false);

// The areas' part of `validate --json`: per area its missions' p_MC, interval, p_run, verdicts and worst
// missions, and each mission's own result.
nlohmann::json missions_json(const std::vector<AreaMissions>& areas);

// The verdict of routes and areas together: fails if one fails, meets if all meet, else undecided.
montecarlo::Verdict overall_verdict(const montecarlo::Result* routes, const std::vector<AreaMissions>& areas);

}  // namespace waymark::jobs
