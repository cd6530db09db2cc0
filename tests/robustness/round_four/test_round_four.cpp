// Issue 45, round four of crafted inputs: each class of what was mishandled, through the command line. A
// failed write is a failure and leaves nothing; every path a command writes is checked against its inputs,
// its stdout and each other before anything is written; a refused command leaves nothing; SIGINT and SIGTERM
// stop a long command; text cannot break a file's format; numbers keep to their stated ranges; what used to be
// a silent wrong result is an error or a warning; work has a limit stated before it starts.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cli/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using test_cli::example;
using test_cli::run_waymark;
using test_cli::scratch;
using test_cli::shell;
using test_cli::slurp;

const std::string waymark = WAYMARK_BINARY;

// Every file left in `dir` whose name holds ".tmp-": a temporary a failed write left behind.
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path().string());
  return out;
}

fs::path copy_example(const std::string& name, const std::string& as) {
  const auto to = scratch(as);
  fs::copy_file(example(name), to, fs::copy_options::overwrite_existing);
  return to;
}

nlohmann::json load(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }
void save(const fs::path& p, const nlohmann::json& j) { std::ofstream(p) << j.dump(1); }

// formation-n10's team grown to `n` robots, the added ones copies of the first ten at `at(i)`, without an
// absolute sensor: a search that runs long.
template <class At>
nlohmann::json large_team(int n, At at) {
  auto j = load(example("formation-n10.json"));
  auto& robots = j["formation"]["robots"];
  const auto first = robots;
  for (int i = 10; i < n; ++i) {
    auto r = first[i % 10];
    const auto [x, y] = at(i);
    r["id"] = "r" + std::to_string(i + 1);
    r["x"] = x;
    r["y"] = y;
    r["sigma_alpha"] = nullptr;
    robots.push_back(r);
  }
  return j;
}

// ---- 1. A failed write is a failure ---------------------------------------------------------------------

class FailedWrite : public ::testing::TestWithParam<std::string> {};

TEST_P(FailedWrite, ExitsNonZeroNamingThePathAndLeavesNothing) {
  const std::string format = GetParam();
  const auto project = copy_example("warehouse-60x40.json", "p.json");
  const auto dir = project.parent_path() / ("out-" + format);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto out = dir / ("plan." + format);
  // A file-size limit: the write fails with EFBIG part way (8 KB), as on a full disk.
  const auto [rc, text] =
      shell("prlimit --fsize=4096 " + waymark + " export " + project.string() + " --format " + format +
            " --family apriltag_36h11 --marker-size 0.1 -o " + out.string());
  EXPECT_NE(rc, 0) << text;
  EXPECT_NE(text.find(out.string()), std::string::npos) << text;
  EXPECT_EQ(text.find("wrote"), std::string::npos) << text;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  EXPECT_TRUE(left.empty()) << format << " left " << left.size() << " entries, the first " << left.front();
}

INSTANTIATE_TEST_SUITE_P(Formats, FailedWrite,
                         ::testing::Values("dxf", "sdf", "csv", "json", "svg", "pdf", "gltf", "glb", "apriltag-ros",
                                           "apriltag-ros2", "fiducial-slam"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (auto& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return n;
                         });

TEST(FailedWrite, AFullStdoutIsAFailure) {
  const auto [rc, text] =
      shell("(" + waymark + " analyze " + example("t1-figure-eight-range-bearing.json") + " --json - > /dev/full)");
  EXPECT_NE(rc, 0) << text;
  EXPECT_NE(text.find("stdout"), std::string::npos) << text;
}

// ---- 2. Every path a command writes is guarded --------------------------------------------------------

TEST(GuardedPaths, TheGltfBufferNeverReplacesTheProject) {
  const auto project = copy_example("warehouse-60x40.json", "scene.bin");
  const std::string before = slurp(project);
  const auto r = run_waymark("export " + project.string() + " --format gltf -o " + scratch("scene.gltf").string());
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("scene.bin"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(project), before);
  EXPECT_FALSE(fs::exists(scratch("scene.gltf")));
}

TEST(GuardedPaths, TheGltfBufferIsNotTheGltfItself) {
  const auto out = scratch("x.bin");
  fs::remove(out);
  const auto r = run_waymark("export " + example("warehouse-60x40.json") + " --format gltf -o " + out.string());
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("buffer"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(GuardedPaths, TwoOptionsNamingOneFileAreRefusedBeforeAnythingIsWritten) {
  const auto out = scratch("same.json");
  fs::remove(out);
  const auto r = run_waymark("formation " + example("formation-n3.json") + " -o " + out.string() + " --json " +
                             out.string());
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("-o"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(GuardedPaths, StdoutAppendedToTheProjectIsRefused) {
  const auto project = copy_example("t1-figure-eight-range-bearing.json", "p.json");
  const std::string before = slurp(project);
  const auto [rc, text] =
      shell("(" + waymark + " export " + project.string() + " --format csv -o - >> " + project.string() + ")");
  EXPECT_EQ(rc, 1) << text;
  EXPECT_NE(text.find("stdout"), std::string::npos) << text;
  EXPECT_EQ(slurp(project), before);
}

TEST(GuardedPaths, AnInPlaceWriteThroughALinkKeepsTheLinkAndTheMode) {
  const auto real = copy_example("t1-figure-eight-range-bearing.json", "real.json");
  fs::permissions(real, fs::perms::owner_read | fs::perms::owner_write);
  const auto link = scratch("link.json");
  fs::remove(link);
  fs::create_symlink(real.filename(), link);
  const auto r = run_waymark("place " + link.string() + " -o " + link.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(fs::status(real).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_GT(load(real)["landmarks"].size(), 0u);
  EXPECT_TRUE(temporaries(real.parent_path()).empty());
}

// ---- 3. A refused or failed command leaves nothing --------------------------------------------------------

TEST(RefusedLeavesNothing, AnApriltagRosRefusalWritesNoFile) {
  const auto dir = scratch("ros-refused");
  fs::remove_all(dir);
  fs::create_directories(dir);
  // aruco codes are not AprilTags: apriltag_ros refuses the family.
  const auto r = run_waymark("export " + example("warehouse-60x40.json") +
                             " --format apriltag-ros --family aruco_4x4_250 --marker-size 0.1 -o " +
                             (dir / "tags.yaml").string());
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_TRUE(fs::is_empty(dir)) << "a refused export wrote files";
}

TEST(RefusedLeavesNothing, AWorldToStdoutIsAClearRefusal) {
  const auto r = run_waymark("export " + example("warehouse-60x40.json") + " --format sdf --marker-size 0.1 -o -");
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("give -o a path"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(RefusedLeavesNothing, AFailedWorldLeavesNoTextureFolderAndKeepsTheOldOne) {
  const auto dir = scratch("world");
  fs::remove_all(dir);
  fs::create_directories(dir / "w_tags");
  std::ofstream(dir / "w_tags" / "old.png") << "old";
  const auto [rc, text] = shell("prlimit --fsize=4096 " + waymark + " export " + example("warehouse-60x40.json") +
                                " --format sdf --marker-size 0.1 -o " + (dir / "w.sdf").string());
  EXPECT_NE(rc, 0) << text;
  EXPECT_TRUE(fs::exists(dir / "w_tags" / "old.png"));
  EXPECT_FALSE(fs::exists(dir / "w.sdf"));
  EXPECT_TRUE(temporaries(dir).empty());
}

// ---- 4. Ctrl-C stops everything ----------------------------------------------------------------------------

struct Stopped {
  int rc = -1;
  double after_signal_s = 0.0;
};

// Starts `args`, sends `sig` after `wait_s`, and times how long the command takes to end after it.
Stopped stop(const std::vector<std::string>& args, int sig, double wait_s) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string null = "/dev/null";
    freopen(null.c_str(), "w", stdout);
    freopen(null.c_str(), "w", stderr);
    std::vector<char*> argv{const_cast<char*>(waymark.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(waymark.c_str(), argv.data());
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
  const auto t0 = std::chrono::steady_clock::now();
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  Stopped s;
  s.after_signal_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return s;
}

class Interrupt : public ::testing::TestWithParam<int> {};

TEST_P(Interrupt, ValidateStopsWithinASecondWritingNothing) {
  const auto out = scratch("v.json");
  fs::remove(out);
  const auto s = stop({"validate", example("distribution-centre-240x160.json"), "--episodes", "100000", "--json",
                       out.string()},
                      GetParam(), 2.0);
  EXPECT_EQ(s.rc, 130);
  EXPECT_LT(s.after_signal_s, 1.5);
  EXPECT_FALSE(fs::exists(out));
}

TEST_P(Interrupt, FormationOptimizeStopsWithinASecondWritingNothing) {
  // A team large enough that its search runs for many seconds.
  auto j = large_team(40, [](int i) { return std::pair{0.9 * i, (i % 3) * 1.1}; });
  j["formation"]["optimizer"]["time_limit_s"] = 600;
  const auto project = scratch("team.json");
  save(project, j);
  const auto out = scratch("team-out.json");
  fs::remove(out);
  const auto s = stop({"formation", project.string(), "--optimize", "--json", out.string()}, GetParam(), 2.0);
  EXPECT_EQ(s.rc, 130);
  EXPECT_LT(s.after_signal_s, 1.5);
  EXPECT_FALSE(fs::exists(out));
}

TEST_P(Interrupt, CompareStopsWithinASecondWritingNothing) {
  const auto out = scratch("c.json");
  fs::remove(out);
  const auto s = stop({"compare", example("warehouse-60x40-nav350-racks.json"), "--json", out.string()}, GetParam(), 2.0);
  EXPECT_EQ(s.rc, 130);
  EXPECT_LT(s.after_signal_s, 1.5);
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupt, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& info) { return std::string(info.param == SIGINT ? "SIGINT" : "SIGTERM"); });

// ---- 5. Text that breaks file formats ------------------------------------------------------------------------

fs::path labelled(const std::string& label, const std::string& name) {
  auto j = load(example("warehouse-60x40.json"));
  j["landmarks"][0]["label"] = label;
  j["name"] = name;
  const auto p = scratch("labelled.json");
  save(p, j);
  return p;
}

TEST(TextInFormats, ALabelCannotEndTheDrawing) {
  const auto project = labelled("pillar\n  0\nEOF\n", "hall");
  const auto out = scratch("l.dxf");
  ASSERT_EQ(run_waymark("export " + project.string() + " --format dxf -o " + out.string()).rc, 0);
  const std::string d = slurp(out);
  // The drawing ends once, at its end; dxflib's pairs stay pairs.
  EXPECT_EQ(d.find("\nEOF\n"), d.size() - 5);
  if (test_cli::have("python3") && test_cli::shell(test_cli::python + " -c 'import ezdxf'").first == 0) {
    const auto [rc, text] = shell(test_cli::python + " -c \"import ezdxf,sys; d=ezdxf.readfile(sys.argv[1]); "
                                  "print(sum(1 for e in d.modelspace() if e.dxftype()=='INSERT'))\" " + out.string());
    EXPECT_EQ(rc, 0) << text;
    EXPECT_EQ(text, "140\n");
  }
}

TEST(TextInFormats, ControlCharactersLeaveTheXmlWellFormed) {
  const auto project = labelled("a\x01" "b<c>&d", "hall\x02 one");
  for (const std::string format : {"svg", "sdf"}) {
    const auto out = scratch("x." + format);
    ASSERT_EQ(run_waymark("export " + project.string() + " --format " + format + " --marker-size 0.1 --author 'J\x03' -o " +
                          out.string())
                  .rc,
              0);
    // Python's expat: the reader that refuses what XML 1.0 forbids.
    const auto [rc, text] = shell(test_cli::python + " -c \"import xml.etree.ElementTree as E,sys; E.parse(sys.argv[1])\" " +
                                  out.string());
    EXPECT_EQ(rc, 0) << format << ": " << text;
  }
}

TEST(TextInFormats, ALabelWithALineBreakReadsBackFromTheCsv) {
  const auto project = labelled("line one\nline \"two\", three", "hall");
  const auto out = scratch("l.csv");
  ASSERT_EQ(run_waymark("export " + project.string() + " --format csv -o " + out.string()).rc, 0);
  const auto [rc, text] = shell(test_cli::python + " -c \"import csv,sys; rows=[r for r in csv.reader(open(sys.argv[1])) "
                                "if r and not r[0].startswith('#')]; h=rows[0]; print(repr(rows[1][h.index('label')]))\" " +
                                out.string());
  EXPECT_EQ(rc, 0) << text;
  EXPECT_EQ(text, "'line one\\nline \"two\", three'\n");
}

// ---- 6 and 9. Numbers at the edge, and messages that name the place ------------------------------------------

TEST(NumbersAtTheEdge, AHugeMarkerSizeIsRefusedAtLoadByItsPointer) {
  auto j = load(example("warehouse-60x40.json"));
  j["robot"]["marker_size"] = 1e308;
  const auto p = scratch("big.json");
  save(p, j);
  const auto r = run_waymark("export " + p.string() + " --format dxf -o " + scratch("big.dxf").string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("/robot"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("marker_size"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch("big.dxf")));
}

TEST(NumbersAtTheEdge, TheEkfCheckRefusesSigmaAndDtOutOfRange) {
  for (const auto& [key, value, pointer] : {std::tuple{"sigma_0", 1e200, "/formation/ekf/sigma_0"},
                                            std::tuple{"sigma_0", 1e-300, "/formation/ekf/sigma_0"},
                                            std::tuple{"dt", 1e-300, "/formation/dt"}}) {
    auto j = load(example("formation-n3.json"));
    if (std::string(key) == "dt")
      j["formation"]["dt"] = value;
    else
      j["formation"]["ekf"][key] = value;
    const auto p = scratch("team.json");
    save(p, j);
    const auto r = run_waymark("formation " + p.string() + " --ekf");
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_NE(r.err.find(pointer), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  }
}

TEST(NumbersAtTheEdge, OptionsOutOfRangeNameTheOption) {
  const auto r1 = run_waymark("import-floorplan " + example("t1-figure-eight-range.json") + " " +
                              std::string(WAYMARK_SOURCE_DIR) + "/tests/robustness/corpus/map-half.yaml --rotation 1e308 -o " +
                              scratch("x.json").string());
  EXPECT_EQ(r1.rc, 2);
  EXPECT_NE(r1.err.find("--rotation"), std::string::npos) << r1.err;
  const auto r2 = run_waymark("asbuilt " + example("warehouse-60x40.json") + " " + std::string(WAYMARK_SOURCE_DIR) +
                              "/tests/robustness/corpus/survey-far.csv --tolerance 1e308");
  EXPECT_EQ(r2.rc, 2);
  EXPECT_NE(r2.err.find("--tolerance"), std::string::npos) << r2.err;
}

TEST(NumbersAtTheEdge, AHugeDwellIsRefusedByItsPointer) {
  auto j = load(example("t1-figure-eight-range.json"));
  auto& w = j["trajectories"][0]["waypoints"][1];
  if (w.is_array()) w = {{"x", w[0]}, {"y", w[1]}};
  w["dwell"] = 1e308;
  const auto p = scratch("dwell.json");
  save(p, j);
  const auto r = run_waymark("analyze " + p.string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("/trajectories/0/waypoints/1/dwell"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("inf"), std::string::npos) << r.err;
}

// ---- 7. Silent wrong results --------------------------------------------------------------------------------

TEST(SilentResults, DuplicateSurveyColumnsAreAnErrorNamingBoth) {
  const auto csv = scratch("survey.csv");
  std::ofstream(csv) << "marker_id,x_m,y_m,x_m,y_m\nL1,6.385,8.415,9.185,8.415\n";
  const auto r = run_waymark("asbuilt " + example("warehouse-60x40.json") + " " + csv.string());
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.err.find("columns 2 and 4"), std::string::npos) << r.err;
}

TEST(SilentResults, ReflectorsWithoutSurfacesAreWarnedAbout) {
  auto j = load(example("warehouse-60x40-nav350-racks.json"));
  j.erase("floorplan");
  j.erase("landmarks");
  j["trajectories"] = nlohmann::json::array({j["trajectories"][0]});
  const auto p = scratch("nosurface.json");
  save(p, j);
  const auto r = run_waymark("place " + p.string() + " --max-landmarks 5");
  EXPECT_NE(r.err.find("mounts its landmarks on surfaces"), std::string::npos) << r.err;
}

TEST(SilentResults, TheGreedyDoesNotGiveUpWhereABaselineSucceeds) {
  auto j = load(example("t5-pick-place-range-bearing.json"));
  j["robot"]["min_visible"] = 10;
  const auto p = scratch("mv.json");
  save(p, j);
  const auto r = run_waymark("place " + p.string() + " --linearization-radius 0");
  EXPECT_EQ(r.rc, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("guarantee holds on every trajectory"), std::string::npos) << r.out;
  // What stopped the greedy is said as what it is: the count in view.
  EXPECT_NE(r.out.find("landmarks in view, min_visible 10"), std::string::npos) << r.out;
}

// A 4 x 4 map, an occupied left half, as one PGM with maximum `maxval`.
fs::path small_map(const std::string& name, int maxval, const std::string& negate) {
  const auto pgm = scratch(name + ".pgm"), yaml = scratch(name + ".yaml");
  std::ofstream out(pgm, std::ios::binary);
  out << "P5\n40 40\n" << maxval << "\n";
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      const bool black = x < 20;
      const int v = negate == "0" ? (black ? 0 : maxval) : (black ? maxval : 0);
      out.put(static_cast<char>(v));
    }
  out.close();
  std::ofstream(yaml) << "image: " << pgm.filename().string() << "\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: "
                      << negate << "\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return yaml;
}

std::string imported_plan(const fs::path& yaml) {
  const auto out = scratch("imported.json");
  const auto r = run_waymark("import-floorplan " + example("t1-figure-eight-range.json") + " " + yaml.string() +
                             " -o " + out.string());
  EXPECT_EQ(r.rc, 0) << r.err;
  auto j = load(out);
  return j["floorplan"]["layers"].dump();
}

TEST(SilentResults, APgmIsReadAsMapServerReadsIt) {
  const std::string reference = imported_plan(small_map("ref", 255, "0"));
  EXPECT_EQ(imported_plan(small_map("max100", 100, "0")), reference) << "maximum 100: its white is free";
  EXPECT_EQ(imported_plan(small_map("neg2", 255, "2")), reference) << "negate 2 negates, as map_server's integer";
  EXPECT_EQ(imported_plan(small_map("neg1", 255, "1")), reference);
}

TEST(SilentResults, ListLayersOnAMapSaysItIsNotADxf) {
  const auto r = run_waymark("import-floorplan " + example("t1-figure-eight-range.json") + " " +
                             small_map("list", 255, "0").string() + " --list-layers");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("a ROS map"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("truncated"), std::string::npos) << r.err;
}

// ---- 8. Bounded work -------------------------------------------------------------------------------------------

TEST(BoundedWork, ADiagnosisBeyondItsLimitIsRefusedBeforeItStarts) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = run_waymark("validate " + example("distribution-centre-240x160.json") + " --diagnose 100000");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("--diagnose 100000"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("give at most"), std::string::npos) << r.err;
  // Refused before the validation runs (which takes many seconds on this site).
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
}

TEST(BoundedWork, ATimeLimitOneSearchStepWouldOverrunIsRefusedNamingTheOption) {
  auto j = large_team(150, [](int i) { return std::pair{0.9 * (i % 15), 0.9 * (i / 15)}; });
  auto& robots = j["formation"]["robots"];
  const auto project = scratch("team150.json");
  save(project, j);
  const auto r = run_waymark("formation " + project.string() + " --optimize --time-limit 10");
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.err.find("--time-limit: no time limit can be kept with 150 robots"), std::string::npos) << r.err;
  // 100 robots: a step of about 0.4 s keeps 1 s within a second, but not 0.5 s.
  robots.erase(robots.begin() + 100, robots.end());
  save(project, j);
  const auto r2 = run_waymark("formation " + project.string() + " --optimize --time-limit 0.5");
  EXPECT_EQ(r2.rc, 1) << r2.out;
  EXPECT_NE(r2.err.find("--time-limit: 0.5 s cannot be kept with 100 robots"), std::string::npos) << r2.err;
  EXPECT_NE(r2.err.find("give at least"), std::string::npos) << r2.err;
}

TEST(BoundedWork, TwoHundredThousandStationsImportInLinearTime) {
  nlohmann::json lif = {
      {"metaInformation", {{"projectIdentification", "stations"}, {"creator", "test"}, {"exportTimestamp", "2026-12-24T00:00:00Z"}, {"lifVersion", "2.0.0"}}},
      {"layouts",
       {{{"layoutId", "L"},
         {"layoutName", "L"},
         {"layoutVersion", "1"},
         {"layoutLevelId", "0"},
         {"nodes",
          {{{"nodeId", "a"}, {"nodePosition", {{"x", 0.0}, {"y", 0.0}}}},
           {{"nodeId", "b"}, {"nodePosition", {{"x", 40.0}, {"y", 0.0}}}}}},
         {"edges", {{{"edgeId", "e"}, {"startNodeId", "a"}, {"endNodeId", "b"}}}},
         {"stations", nlohmann::json::array()}}}}};
  auto& stations = lif["layouts"][0]["stations"];
  for (int i = 0; i < 200000; ++i)
    stations.push_back({{"stationId", "s" + std::to_string(i)},
                        {"stationPosition", {{"x", (i % 400) * 0.1}, {"y", 1.0 + (i / 400) * 0.1}}}});
  const auto file = scratch("stations.lif.json");
  std::ofstream(file) << lif.dump();
  // Quadratic work took 73 s here; linear work takes a few. The timeout only stops a regression's run.
  const auto [rc, text] = shell("timeout 60 " + waymark + " import-layout " + example("t1-figure-eight-range.json") + " " +
                                file.string() + " -o " + scratch("stations.json").string());
  EXPECT_EQ(rc, 0) << text;
}

}  // namespace
