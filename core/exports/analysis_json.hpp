#pragma once
// The `analyze --json` document ("waymark_analysis": 1); outside checks read this exact shape.
#include <nlohmann/json.hpp>

#include "core/estimation/analysis.hpp"

namespace waymark::exports {

nlohmann::json analysis_json(const project::Project& p, const estimation::ProjectAnalysis& a);

}  // namespace waymark::exports
