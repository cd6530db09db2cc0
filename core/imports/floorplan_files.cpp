#include "core/imports/floorplan_files.hpp"

namespace waymark::imports {

std::string relative_to_project(const std::filesystem::path& file, const std::filesystem::path& project_file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path abs_file = fs::weakly_canonical(fs::absolute(file), ec);
  const fs::path dir = fs::weakly_canonical(fs::absolute(project_file).parent_path(), ec);
  const fs::path rel = abs_file.lexically_relative(dir);
  if (rel.empty()) return abs_file.generic_string();
  return rel.generic_string();
}

std::filesystem::path resolve_from_project(const std::string& stored, const std::filesystem::path& project_file) {
  const std::filesystem::path p(stored);
  if (p.is_absolute()) return p;
  return std::filesystem::absolute(project_file).parent_path() / p;
}

}  // namespace waymark::imports
