#pragma once
// The `validate --json` document ("waymark_validation": 1).
#include <nlohmann/json.hpp>

#include "core/montecarlo/montecarlo.hpp"

namespace waymark::montecarlo {

nlohmann::json to_json(const Stretch& s);
// With the per-step miss shares when `per_step` is set (the editor's plot along the path).
nlohmann::json result_json(const Result& r, const Settings& s, bool per_step = true);

}  // namespace waymark::montecarlo
