#pragma once
// The message a project document is refused with, as the loader words it; "(no error)" when it loads.
#include <nlohmann/json.hpp>
#include <string>

#include "core/base/error.hpp"
#include "core/project/project_file.hpp"

namespace waymark::test_support {

inline std::string load_error(const nlohmann::json& j, const std::string& source = "t.json") {
  try {
    project::from_json(j, source);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace waymark::test_support
