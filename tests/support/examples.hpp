#pragma once
// The example projects the tests read (projects/), and a scratch folder per test program.
#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/project/project_file.hpp"

namespace waymark::test_support {

inline const std::filesystem::path source_dir = WAYMARK_SOURCE_DIR;
inline const std::string examples_dir = std::string(WAYMARK_SOURCE_DIR) + "/projects/";

// projects/NAME.json
inline project::Project load_example(const std::string& name) {
  return project::load_project(examples_dir + name + ".json").project;
}

// 003 Fig. 1's team of n robots (projects/formation-nN.json).
inline formation::Team fig1_team(int n) { return load_example("formation-n" + std::to_string(n)).formation->team; }

// A file in this process's own temporary folder for `suite`.
inline std::filesystem::path scratch_file(const std::string& suite, const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("waymark_" + suite + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d / name;
}

}  // namespace waymark::test_support
