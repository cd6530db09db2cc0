#pragma once
// Plan against reality: the installers' surveyed positions (a CSV) read back, each marker's displacement
// from the plan, and the guarantee re-checked with the markers where they really are.
#include <optional>
#include <string>
#include <vector>

#include "core/estimation/analysis.hpp"
#include "core/project/project.hpp"

namespace waymark::io {

struct SurveyedMarker {
  std::string id;
  double x = 0.0, y = 0.0;  // m
};

// Columns found by name (case-insensitive): the id as "marker_id" or "id"; positions as "x_m"/"y_m", "x"/"y"
// (metres) or "x_mm"/"y_mm". Other columns are ignored, so the installation list itself can be filled in.
// Throws waymark::Error "<source>: line N: ..." on a malformed row.
std::vector<SurveyedMarker> parse_survey_csv(const std::string& text, const std::string& source);

struct AsBuiltMarker {
  std::string id;
  Eigen::Vector2d planned = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> surveyed;  // none: not found in the survey (treated as missing)
  double displacement = 0.0;                // m
  bool moved = false;                       // displacement > tolerance
};

struct AsBuiltReport {
  double tolerance = 0.0;
  std::vector<AsBuiltMarker> markers;  // in the project's order
  std::vector<std::string> unknown;    // surveyed ids the plan does not have (ignored)
  project::Project as_built;           // the project with the surveyed positions; missing markers removed
  estimation::ProjectAnalysis planned_analysis, as_built_analysis;
  int moved_count() const;
  int missing_count() const;
  bool guarantee_holds() const { return as_built_analysis.guarantee_holds(); }
};

// `tolerance`: how far a marker may sit from its planned position before it counts as moved (m).
AsBuiltReport check_as_built(const project::Project& plan, const std::vector<SurveyedMarker>& survey,
                             double tolerance = 0.10);

nlohmann::json as_built_json(const AsBuiltReport& r);

}  // namespace waymark::io
