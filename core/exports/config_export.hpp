#pragma once
// The `export --config` document ("waymark_config": 1): the full configuration with its computed
// results, for pipelines. Landmarks, regions and the robot as configured; per trajectory T, t_max and
// an a_t summary; p_MC when the project's montecarlo section holds a result.
#include <nlohmann/json.hpp>

#include "core/estimation/analysis.hpp"

namespace waymark::exports {

inline constexpr int config_export_version = 1;

// `montecarlo`: the run to report (project::Project::recorded_montecarlo, or one the caller holds).
nlohmann::json config_export_json(const project::Project& p, const estimation::ProjectAnalysis& a,
                                  const std::optional<project::MonteCarloSummary>& montecarlo);

}  // namespace waymark::exports
