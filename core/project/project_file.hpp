#pragma once
// The project file: versioned JSON ("format": "waymark-project", "version": 1).
#include <filesystem>
#include <string>
#include <vector>

#include "core/project/project.hpp"

namespace waymark::project {

inline constexpr int project_format_version = 1;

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
// Atomic: writes a temporary file beside `path`, flushes it to disk, renames it over `path`.
void save_project(const Project& p, const std::filesystem::path& path);
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

}  // namespace waymark::project
