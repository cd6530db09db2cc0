#pragma once
// Shared pieces of the subcommands: loading with warnings on stderr, writing outputs, summaries.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/base/text_escape.hpp"
#include "core/estimation/analysis.hpp"
#include "core/project/project_file.hpp"

namespace waymark::app {

// Loads a project and prints its warnings to stderr; throws waymark::Error. The path becomes the
// subject of later errors (see with_subject).
project::LoadResult load_project_reporting(const std::string& path);
// The project a command works on. A core error found after loading names its place as a JSON pointer
// ("/trajectories/2: ..."); shown to the user, it gets the file in front, as the loader's errors have.
void set_subject(const std::string& path);
std::string with_subject(const std::string& message);
// The files a command will write, each with the option that names it ("-o", "--json"), checked before
// anything is written: no two are one file, and none is the command's stdout. Empty and '-' are skipped.
// (Each write still refuses an input, when it happens.)
void claim_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);
// '-' writes to stdout; anything else atomically to that file.
void write_json_output(const std::string& path, const nlohmann::json& j);
using base::quoted_name;
void print_analysis_summary(std::ostream& os, const project::Project& p, const estimation::ProjectAnalysis& a);

}  // namespace waymark::app
