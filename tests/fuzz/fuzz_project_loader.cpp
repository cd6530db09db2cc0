// libFuzzer target: the project loader. Any input either loads or is refused with waymark::Error;
// whatever loads must serialize and load again to the same text, and its trajectories must generate
// (or be refused) without crashing.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "core/model/trajectory.hpp"
#include "core/project/project_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace waymark;
  const std::string text(reinterpret_cast<const char*>(data), size);
  project::LoadResult r;
  try {
    r = project::parse_project(text, "fuzz.json");
  } catch (const Error&) {
    return 0;
  }
  const std::string once = project::serialize_project(r.project);
  const std::string twice = project::serialize_project(project::parse_project(once, "again.json").project);
  if (once != twice) std::abort();
  for (const auto& spec : r.project.trajectories) {
    double length = 0.0;
    for (size_t i = 1; i < spec.waypoints.size(); ++i) length += (spec.waypoints[i].p - spec.waypoints[i - 1].p).norm();
    if (length > 2000.0) continue;  // keep each run short; the step cap itself is tested elsewhere
    try {
      const auto tr = model::generate_trajectory(spec, r.project.robot);
      for (const auto& x : tr.x)
        if (!x.allFinite()) std::abort();
    } catch (const Error&) {
    }
  }
  return 0;
}
