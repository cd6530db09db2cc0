#pragma once
// Shared pieces of the subcommands: loading with warnings on stderr, writing outputs, summaries.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "core/estimation/analysis.hpp"
#include "core/project/project_file.hpp"

namespace waymark::app {

// Loads a project and prints its warnings to stderr; throws waymark::Error.
project::LoadResult load_project_reporting(const std::string& path);
// '-' writes to stdout; anything else atomically to that file.
void write_json_output(const std::string& path, const nlohmann::json& j);
void print_analysis_summary(std::ostream& os, const project::Project& p, const estimation::ProjectAnalysis& a);

}  // namespace waymark::app
