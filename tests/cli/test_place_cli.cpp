// `waymark place` end to end: re-planning a changed site, and an interrupted run.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "cli/cli_run.hpp"
#include "core/base/format.hpp"
#include "core/estimation/analysis.hpp"
#include "core/project/project_file.hpp"
#include "support/new_aisle.hpp"

using namespace waymark;

TEST(PlaceExtend, KeepsEveryMarkerAndAddsWhereTheChangedSiteFails) {
  // The placed warehouse with a new aisle loop: `place --extend` keeps all 139 markers as they were
  // (position, id, fixed flag) and adds only for the new route.
  auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/warehouse-60x40.json").project;
  p.landmarks[0].fixed = true;  // one installed marker: its flag must survive, the others stay unfixed
  project::Project changed = p;
  changed.trajectories.push_back(test_support::new_aisle());
  const std::string in = ::testing::TempDir() + "extend-in.json", out = ::testing::TempDir() + "extend-out.json";
  project::save_project(changed, in);
  ASSERT_FALSE(estimation::analyze(changed).guarantee_holds());
  const std::string cmd = std::string(WAYMARK_BINARY) + " place " + in + " --extend -o " + out + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto r = project::load_project(out).project;
  ASSERT_GT(r.landmarks.size(), p.landmarks.size());
  EXPECT_LT(r.landmarks.size(), p.landmarks.size() + 20) << "only the new aisle needs markers";
  for (size_t i = 0; i < p.landmarks.size(); ++i) {
    EXPECT_EQ(r.landmarks[i].id, p.landmarks[i].id);
    EXPECT_EQ(r.landmarks[i].position(), p.landmarks[i].position());
    EXPECT_EQ(r.landmarks[i].fixed, p.landmarks[i].fixed) << r.landmarks[i].id;
  }
  EXPECT_TRUE(estimation::analyze(r).guarantee_holds());
}

// Issue 34: a kept marker that breaks a mounting constraint (a forbidden zone drawn over it since) is kept,
// as --extend promises, and named with its place and the zone.
TEST(PlaceExtend, SaysWhichKeptMarkersBreakAConstraint) {
  auto p = project::load_project(test_cli::example("t1-figure-eight-range.json")).project;
  ASSERT_FALSE(p.landmarks.empty());
  const auto at = p.landmarks[0].position();
  p.mounting.forbidden.push_back({at + Eigen::Vector2d(-0.5, -0.5), at + Eigen::Vector2d(0.5, -0.5),
                                  at + Eigen::Vector2d(0.5, 0.5), at + Eigen::Vector2d(-0.5, 0.5)});
  const auto in = test_cli::scratch("forbidden.json");
  project::save_project(p, in);
  const auto r = test_cli::run_waymark("place " + in.string() + " --extend");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(
      r.err.find("warning: " + in.string() + ": /landmarks/0: kept marker " + p.landmarks[0].id + " at (" +
                 base::format("%.2f, %.2f", at.x(), at.y()) + ") is inside forbidden zone 1 (/mounting/forbidden/0)"),
      std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("1 kept marker breaks a mounting constraint"), std::string::npos) << r.out;
}

TEST(PlaceInterrupt, CtrlCStopsCleanlyAndWritesNothing) {
  // The distribution centre takes seconds to place: a SIGINT after 1.5 s ends it with 130 and no output file.
  // (0.5 s was at times before the handler, under ASan's start-up beside a parallel test run: the default
  // action then ended it silently.)
  const std::string out = ::testing::TempDir() + "interrupted.json";
  std::remove(out.c_str());
  const std::string cmd = "timeout --preserve-status -s INT 1.5 " + std::string(WAYMARK_BINARY) + " place " +
                          WAYMARK_SOURCE_DIR + "/projects/distribution-centre-240x160.json -o " + out +
                          " >/dev/null 2>" + out + ".err";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(std::filesystem::exists(out));
  std::ifstream err(out + ".err");
  const std::string text(std::istreambuf_iterator<char>(err), {});
  EXPECT_NE(text.find("interrupted; nothing was written"), std::string::npos) << text;
}

// A placement that fails (here: a landmark cap far too low) writes nothing, even over its own input.
TEST(PlaceCli, AFailedPlacementNeverReplacesTheFile) {
  const auto p = test_cli::scratch("p.json");
  std::filesystem::copy_file(test_cli::example("t4-sweep-range-bearing.json"), p,
                             std::filesystem::copy_options::overwrite_existing);
  const std::string before = test_cli::slurp(p);
  const auto r = test_cli::run_waymark("place " + p.string() + " --max-landmarks 1 -o " + p.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find("not written"), std::string::npos) << r.err;
  EXPECT_EQ(test_cli::slurp(p), before);
}
