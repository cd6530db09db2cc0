#pragma once
// The project file: versioned JSON ("format": "waymark-project", "version": 2).
#include <filesystem>
#include <string>
#include <vector>

#include "core/project/project.hpp"

namespace waymark::project {

// 2: the floor plan's outlines by layer, the marker codes at the top level (version 1 files still read).
inline constexpr int project_format_version = 2;

struct LoadResult {
  Project project;
  std::vector<std::string> warnings;  // unknown keys and the like, each naming file and place
};

// Validates everything; throws waymark::Error "<source>: <json pointer>: <problem>".
LoadResult from_json(const nlohmann::json& j, const std::string& source);
LoadResult parse_project(const std::string& text, const std::string& source);
LoadResult load_project(const std::filesystem::path& path);

nlohmann::json to_json(const Project& p);
std::string serialize_project(const Project& p);
// Throws waymark::Error, naming `path`, the limit and what to change, when load_project would refuse
// `text` (the size limit, a bound, a NaN written as null): what is written always loads again.
void check_loads_again(const std::string& text, const std::filesystem::path& path);
// Checked by check_loads_again, then atomic (base::write_file_atomic): a refused or failed save leaves the
// old file as it was.
void save_project(const Project& p, const std::filesystem::path& path);

}  // namespace waymark::project
