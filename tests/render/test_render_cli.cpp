// The `render` and `export` subcommands as a pipeline calls them (no display).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/examples.hpp"

namespace {

struct Run {
  int rc;
  std::string out;
};

// Runs a shell command; stdout (and stderr when asked) captured.
Run run(const std::string& cmd) {
  std::string out;
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return {-1, ""};
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), f)) out.append(buf.data(), n);
  const int status = pclose(f);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::filesystem::path temp_dir() {
  auto d = std::filesystem::temp_directory_path() / ("waymark-render-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

// Width and height from a PNG's IHDR chunk.
std::pair<int, int> png_size(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  unsigned char h[24] = {};
  f.read(reinterpret_cast<char*>(h), 24);
  if (!f || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return {0, 0};
  auto be = [&](int o) { return (h[o] << 24) | (h[o + 1] << 16) | (h[o + 2] << 8) | h[o + 3]; };
  return {be(16), be(20)};
}

const std::string bin = WAYMARK_BINARY;

}  // namespace

TEST(RenderCli, WritesThePngAndPrintsPathAndSize) {
  const auto out = temp_dir() / "t5.png";
  // No display even where the test runs on a desktop.
  const auto r = run("env -u DISPLAY -u WAYLAND_DISPLAY " + bin + " render " + waymark::test_support::examples_dir +
                     "t5-pick-place-range-bearing.json -o " + out.string() + " --size 640x360 --headless");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(r.out, out.string() + " 640x360\n");
  EXPECT_EQ(png_size(out), std::make_pair(640, 360));
}

TEST(RenderCli, ScaleSizesTheImageToTheView) {
  const auto out = temp_dir() / "scaled.png";
  const auto r = run(bin + " render " + waymark::test_support::examples_dir + "t2-square-range.json -o " +
                     out.string() + " --headless --scale 20 --view 0,0,10,5 --layers trajectories,grid --samples 1");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(png_size(out), std::make_pair(200, 100));
}

TEST(RenderCli, BadArgumentsAreUsageOrInputErrors) {
  const auto out = temp_dir() / "bad.png";
  EXPECT_EQ(run(bin + " render " + waymark::test_support::examples_dir + "t1-figure-eight-range.json -o " +
                out.string() + " --headless --layers nonsense 2>/dev/null")
                .rc,
            1);
  EXPECT_EQ(run(bin + " render " + waymark::test_support::examples_dir + "t1-figure-eight-range.json -o " +
                out.string() + " --headless --view 1,2,3 2>/dev/null")
                .rc,
            1);
  EXPECT_EQ(run(bin + " render " + waymark::test_support::examples_dir + "t1-figure-eight-range.json 2>/dev/null").rc,
            2);  // no -o
}

TEST(RenderCli, EglFailureSaysWhatWasTriedAndExitsWithTheRenderCode) {
  const auto out = temp_dir() / "none.png";
  // No EGL vendor library at all: GLVND finds nothing to load.
  const auto r =
      run("env -u DISPLAY -u WAYLAND_DISPLAY __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json " + bin + " render " +
          waymark::test_support::examples_dir + "t1-figure-eight-range.json -o " + out.string() + " --headless 2>&1");
  EXPECT_EQ(r.rc, 4) << r.out;
  EXPECT_NE(r.out.find("Tried:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("surfaceless"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Install"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(ExportCli, ConfigWithComputedResults) {
  const auto out = temp_dir() / "config.json";
  const auto r = run(bin + " export " + waymark::test_support::examples_dir + "t4-sweep-range-bearing.json --config " +
                     out.string() + " 2>&1");
  ASSERT_EQ(r.rc, 0) << r.out;
  std::ifstream f(out);
  const auto j = nlohmann::json::parse(f);
  EXPECT_EQ(j["waymark_config"], 1);
  EXPECT_TRUE(j["landmarks"].is_array());
  ASSERT_EQ(j["trajectories"].size(), 1u);
  EXPECT_TRUE(j["trajectories"][0]["t_max"].is_number_integer());
  EXPECT_TRUE(j["trajectories"][0]["a"]["max_m"].is_number());
  EXPECT_TRUE(j.contains("montecarlo"));
}
