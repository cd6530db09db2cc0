#pragma once
// Plan against reality: the installers' surveyed positions (a CSV) read back, each marker's displacement
// from the plan, its code checked against the plan's, and the guarantee re-checked with the markers where
// they really are. Rows match planned markers by id, else by code. A marker whose code is not its planned
// one (swapped with another, or a wrong print) counts as not installed: a localizer would place it wrongly.
#include <optional>
#include <string>
#include <vector>

#include "core/estimation/analysis.hpp"
#include "core/project/project.hpp"

namespace waymark::imports {

struct SurveyedMarker {
  std::string id;           // may be empty where the row has a code
  double x = 0.0, y = 0.0;  // m
  std::optional<int> code;  // the code read off the marker, where the survey has a code column
  int line = 0;             // in the survey file, for messages
  std::string source;       // the survey file, for messages
};

// Columns found by name (case-insensitive): the id as "marker_id" or "id"; positions as "x_m"/"y_m", "x"/"y"
// (metres) or "x_mm"/"y_mm"; the code as "code". Other columns are ignored, and '#' note lines skipped, so
// the installation list itself can be filled in, also as Excel writes it (a BOM; ';' with decimal commas).
// Throws waymark::Error "<source>: line N: ..." on a malformed row.
std::vector<SurveyedMarker> parse_survey_csv(const std::string& text, const std::string& source);

enum class CodeCheck {
  not_surveyed,  // the survey has no code for it
  matches,
  swapped,  // it carries the planned code of another marker, which carries its code
  wrong,    // it carries another code (another marker's, or none of the plan's)
};

struct AsBuiltMarker {
  std::string id;
  int number = 0, planned_code = -1;
  Eigen::Vector2d planned = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> surveyed;  // none: not found in the survey (treated as missing)
  double displacement = 0.0;                // m
  bool moved = false;                       // displacement > tolerance
  bool by_code = false;                     // the row named no planned id; its code found the marker
  std::optional<int> surveyed_code;
  CodeCheck code = CodeCheck::not_surveyed;
  std::string code_of;  // swapped or wrong: the planned marker whose code it carries, if any
  bool counts() const { return surveyed && code != CodeCheck::swapped && code != CodeCheck::wrong; }
};

// A surveyed row that is no planned marker.
struct StrayMarker {
  int line = 0;
  std::string id;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  std::optional<int> code;
  std::string carries;  // the planned marker whose code it carries: a second marker with that code
};

// Where the as-built guarantee fails on a route, and the markers whose return to plan mends it.
struct AsBuiltFailure {
  int trajectory = 0;
  int t = 0;  // the first step that fails
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  std::vector<std::string>
      causes;  // ids, nearest first: put back as planned, each one alone delays or ends the failure
};

struct AsBuiltReport {
  double tolerance = 0.0;
  std::size_t surveyed = 0;                                       // rows of the survey
  std::string family;                                             // of the codes checked
  std::vector<AsBuiltMarker> markers;                             // in the project's order
  std::vector<StrayMarker> strays;                                // surveyed rows that are no planned marker
  std::vector<std::pair<int, std::vector<int>>> duplicate_codes;  // code -> survey lines, where the plan has it once
  project::Project as_built;  // the surveyed positions; missing and wrongly coded markers removed
  estimation::ProjectAnalysis planned_analysis, as_built_analysis;
  std::vector<AsBuiltFailure> failures;
  int moved_count() const;
  int missing_count() const;
  int code_problem_count() const;   // swapped or wrong
  int planned_code_strays() const;  // strays that carry a planned code
  bool guarantee_holds() const { return as_built_analysis.guarantee_holds(); }
};

// `tolerance`: how far a marker may sit from its planned position before it counts as moved (m).
// `family`: the codes' family; empty: the plan's (installation::default_marker_family).
AsBuiltReport check_as_built(const project::Project& plan, const std::vector<SurveyedMarker>& survey,
                             double tolerance = 0.10, const std::string& family = "");

nlohmann::json as_built_json(const AsBuiltReport& r);

}  // namespace waymark::imports
