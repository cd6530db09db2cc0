#pragma once
// Running the `waymark` binary from a test: its exit status, stdout and stderr, and a scratch folder.
// Every file is named after the running test, because ctest runs the tests as parallel processes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

namespace test_cli {

struct CliRun {
  int rc = -1;  // the exit status; -1 when the process did not exit (a signal)
  std::string out, err;
};

// A folder of its own for the running test.
inline std::filesystem::path scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    (std::string("waymark_cli_") + info->test_suite_name() + "_" + info->name());
  std::filesystem::create_directories(dir);
  return dir / name;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// `waymark ARGS` with no display, so that nothing opens a window.
inline CliRun run_waymark(const std::string& args) {
  const auto out = scratch("stdout"), err = scratch("stderr");
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(WAYMARK_BINARY) + " " + args + " >" +
                          out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

inline bool have(const std::string& tool) {
  return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0;
}

// A shell command's exit status and its stdout and stderr together.
inline std::pair<int, std::string> shell(const std::string& cmd) {
  const auto out = scratch("shell.out");
  const int st = std::system((cmd + " >" + out.string() + " 2>&1").c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(out)};
}

inline const std::string python = "/usr/bin/python3";

inline std::string example(const std::string& name) { return std::string(WAYMARK_SOURCE_DIR) + "/projects/" + name; }

}  // namespace test_cli
