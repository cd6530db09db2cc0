// `waymark FILE`: a file and no subcommand opens the editor on it; what is neither a subcommand nor a
// file is a clear error, never a CLI11 usage dump.
#include <gtest/gtest.h>

#include "cli/cli_run.hpp"

#include <string>

using test_cli::CliRun;
using test_cli::run_waymark;

TEST(CliShorthand, MissingFileIsAClearError) {
  const CliRun r = run_waymark("no-such-plan.json");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, "waymark: no-such-plan.json: no such file\n");
}

TEST(CliShorthand, UnknownWordIsAUsageErrorNamingIt) {
  const CliRun r = run_waymark("analyse");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("'analyse' is neither a subcommand nor a project file"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Usage"), std::string::npos) << r.err;
}

TEST(CliShorthand, AFolderIsNotAProject) {
  const CliRun r = run_waymark(std::string(WAYMARK_SOURCE_DIR) + "/projects");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
}

TEST(CliShorthand, AnExistingFileGoesToTheEditor) {
  // Without a display (or in a build without the editor) the editor says so, exit 4: proof that the
  // file was taken as `editor FILE`.
  const CliRun r = run_waymark(std::string(WAYMARK_SOURCE_DIR) + "/projects/t1-figure-eight-range-bearing.json");
  EXPECT_EQ(r.rc, 4);
  EXPECT_EQ(r.err.rfind("waymark editor: ", 0), 0u) << r.err;
}

TEST(CliShorthand, SubcommandsStillWin) {
  EXPECT_EQ(run_waymark("analyze --help").rc, 0);
  EXPECT_EQ(run_waymark("--version").rc, 0);
}
