// Every input the fuzzers ever found (tests/fuzz/regressions/, named after the target: project_loader_*,
// survey_csv_*, floorplan_*, lif_*, ros_map_*, label_formats_*) replayed through the same front end in every test run, so a fixed crash
// stays fixed under GCC and the CI sanitizers too, not only in a clang fuzzing session.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "tests/fuzz/front_ends.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzRegressions, EveryFoundInputIsHandled) {
  const fs::path dir = fs::path(WAYMARK_SOURCE_DIR) / "tests/fuzz/regressions";
  int replayed = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const auto data = bytes(e.path());
    SCOPED_TRACE(name);
    if (name.starts_with("project_loader_"))
      waymark::fuzz::project_loader(data.data(), data.size());
    else if (name.starts_with("survey_csv_"))
      waymark::fuzz::survey_csv(data.data(), data.size());
    else if (name.starts_with("floorplan_"))
      waymark::fuzz::floorplan(data.data(), data.size());
    else if (name.starts_with("lif_"))
      waymark::fuzz::lif_layout(data.data(), data.size());
    else if (name.starts_with("ros_map_"))
      waymark::fuzz::ros_map(data.data(), data.size());
    else if (name.starts_with("label_formats_"))
      waymark::fuzz::label_formats(data.data(), data.size());
    else
      ADD_FAILURE() << "no fuzz target is named by the prefix of " << name;
    ++replayed;
  }
  EXPECT_GE(replayed, 2);
}

}  // namespace
