#pragma once
// Export, the use case every front end calls: `waymark export` and the editor's Export dialog fill an
// ExportRequest with what the user chose, and this turns it into the exporter's options once (the family
// the localizer reads, the date on the title block, a raster plan's pixels, the Monte Carlo run to report).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/estimation/analysis.hpp"
#include "core/exports/export_plan.hpp"
#include "core/project/project.hpp"
#include "core/project/verdict.hpp"

namespace waymark::jobs {

struct ExportRequest {
  std::string format;  // a name of exports::export_formats, or "config" (waymark_config 1)
  std::filesystem::path out;
  std::filesystem::path project_file;         // where the project lives: a raster plan's file is found from it
  std::string family;                         // marker codes; empty: the plan's one (default_marker_family)
  std::optional<double> marker_size;          // m; empty: the robot profile's
  std::string paper = "A4";                   // svg, pdf
  int scale = 0;                              // svg, pdf: 1:N; 0 fits
  bool fov = false;                           // svg, pdf, dxf
  bool millimetres = false;                   // dxf
  bool excel = false, decimal_comma = false;  // csv
  bool companions = true;                     // false (stdout): a format that can go without them writes none
  bool cylindrical = false;                   // nav350: reflector type
  std::optional<double> reflector_size_mm;    // nav350
  int layer = 0, subtype = 1;                 // nav350
  std::string revision, author;               // the title block; empty: the project's
  bool reuse_codes = false;                   // localizers: write shared codes anyway
  std::string node_name, map_frame = "map";   // apriltag-ros2
  std::string today;                          // the date when the project names none (YYYY-MM-DD)
  // What the caller already holds for this revision; empty: the recorded run, and the analysis computed here.
  std::optional<project::MonteCarloSummary> montecarlo;
  std::shared_ptr<const estimation::ProjectAnalysis> analysis;
};

// The exporter's options for the request; throws waymark::Error for an unknown format or paper.
exports::ExportOptions export_options(const project::Project& p, const ExportRequest& r);

// Writes the file atomically and says what the user should know. Throws waymark::Error naming the file.
exports::ExportReport run_export(const project::Project& p, const ExportRequest& r);

}  // namespace waymark::jobs
