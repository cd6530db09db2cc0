// Issue 19: a corpus of hostile but realistic inputs (tests/robustness/corpus, and a few generated here
// because they are large) replayed through every subcommand. Each run must end by exit, never by a
// signal, with a documented exit status, within a memory bound, with a message that names the file when
// it fails, with no NaN in what it prints or writes, and without touching a file it was told to
// replace when it fails. Issue 34 (round three) adds: no output ever replaces an input (each command
// is also run with its output naming the project), every project a command writes loads again, and the
// classes it found (yaws of 1e300, unknown profiles, extreme p_min, 10,000 markers at one spot; surveys,
// maps and layouts whose result no project could hold, truncated images, NaN in a DXF).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path corpus = fs::path(WAYMARK_SOURCE_DIR) / "tests/robustness/corpus";
constexpr long max_rss_kib = 1024 * 1024;  // 1 GiB: the control case needs about 120 MiB

struct CliRun {
  bool signalled = false;
  int rc = -1;
  long max_rss_kib = 0;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// `waymark ARGS` without a display, its memory measured by wait4 and its address space capped at 8 GiB
// so that a regression fails this test instead of the machine.
CliRun run_waymark(const std::vector<std::string>& args, const fs::path& dir) {
  const fs::path out = dir / "stdout", err = dir / "stderr";
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, 1);
    dup2(e, 2);
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    const rlimit as{8ull << 30, 8ull << 30}, cpu{120, 120};
    setrlimit(RLIMIT_AS, &as);
    setrlimit(RLIMIT_CPU, &cpu);
    std::vector<char*> argv{const_cast<char*>(WAYMARK_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(WAYMARK_BINARY, argv.data());
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  CliRun r;
  r.signalled = WIFSIGNALED(status);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.max_rss_kib = ru.ru_maxrss;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// A number that is not one, as printf and nlohmann write it.
bool has_nan(const std::string& text) {
  static const std::regex re(R"((^|[^A-Za-z_])-?(nan|inf|infinity)([^A-Za-z_]|$))", std::regex::icase);
  return std::regex_search(text, re);
}

struct Case {
  std::string name;  // the project file (corpus/NAME, or generated), without .json
  bool refused;      // every command must fail on it with exit 1, naming the file
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// The inputs refused at load (bad values, types, syntax, limits); the others load and are judged.
const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"control", false},
      {"d-max-impossible", false},
      {"mounting-excludes-everything", false},
      {"no-trajectories", false},
      {"unknown-key", false},
      {"lookahead-40", false},
      {"yaw-1e300", false},  // wrapped at load: every writer prints a finite angle
      {"profile-unknown", true},
      {"p-min-extreme", true},
      {"bounds-1e250", true},
      {"duplicate-landmark-id", true},
      {"dwell-1e9", true},
      {"empty", true},
      {"floorplan-outline-1e250", true},
      {"formation-one-robot", true},
      {"invalid-utf8", true},
      {"landmark-1e250", true},
      {"landmarks-not-array", true},
      {"lqr-1e308", true},
      {"montecarlo-negative", true},
      {"nan-literal", true},
      {"one-point-route", false},  // loads (a route drawn half way); the analysing commands refuse it
      {"p-min-one", true},
      {"region-1e300", true},
      {"sensor-wrong-type", true},
      {"sigma-v-1e308", true},
      {"truncated", true},
      {"version-2-32-plus-1", true},
      {"version-negative", true},
      {"waypoint-string", true},
      {"wrong-format", true},
      {"zero-length-segment", true},
      // Generated below: too large to keep in the repository.
      {"generated-deep-nesting", true},
      {"generated-thousand-long-trajectories", true},
      {"generated-oversize", true},
      {"generated-folder", true},
      {"generated-fifo", true},
      {"generated-markers-at-one-spot", false},  // 10,000: export csv|fiducial-slam took 86 s and 3.9 GiB
  };
  return c;
}

// Writes the project of case `name` as dir/NAME.json (a copy, so that commands may replace it).
fs::path make_project(const std::string& name, const fs::path& dir) {
  const fs::path p = dir / (name + ".json");
  fs::remove_all(p);
  const std::string head =
      R"({"format": "waymark-project", "version": 1, "bounds": [-10, -10, 25000, 200], "sensor": "range", )";
  if (name == "generated-deep-nesting") {
    // 200,000 brackets inside a section a feature owns made analyze, place and export crash.
    std::ofstream(p) << head << R"("placement": {"x": )" << std::string(200'000, '[') << "}}";
  } else if (name == "generated-thousand-long-trajectories") {
    // 1,000 trajectories of 24 km: analyze grew to 4 GB.
    std::ofstream f(p);
    f << head << R"("trajectories": [)";
    for (int i = 0; i < 1000; ++i)
      f << (i ? "," : "") << R"({"waypoints": [{"x": 0, "y": )" << i * 0.1 << R"(}, {"x": 24000, "y": )" << i * 0.1
        << "}]}";
    f << "]}";
  } else if (name == "generated-oversize") {
    std::ofstream(p) << " ";
    fs::resize_file(p, 40u << 20);  // sparse: refused by its size before it is read
  } else if (name == "generated-folder") {
    fs::create_directories(p);
  } else if (name == "generated-fifo") {
    mkfifo(p.c_str(), 0644);
  } else if (name == "generated-markers-at-one-spot") {
    std::ofstream f(p);
    f << R"({"format": "waymark-project", "version": 1, "bounds": [0, 0, 20, 10], "sensor": "range", )"
      << R"("trajectories": [{"name": "aisle", "waypoints": [{"x": 2, "y": 5}, {"x": 18, "y": 5}]}], "landmarks": [)";
    for (int i = 0; i < 10'000; ++i) f << (i ? "," : "") << R"({"id": "L)" << i << R"(", "x": 5, "y": 7})";
    f << "]}";
  } else {
    fs::copy_file(corpus / (name + ".json"), p);
  }
  return p;
}

struct Command {
  std::vector<std::string> args;
  std::string writes;                // the file it replaces ("" when none): untouched unless it exits with
  std::set<int> writes_on{0, 3, 5};  // one of these: a report says "fails" (3) or "undecided" (5) too
  bool names_input = false;          // its output names the project: refused (exit 1), nothing written
};

std::vector<Command> commands(const fs::path& project, const fs::path& d) {
  const std::string P = project.string(), D = d.string();
  std::vector<Command> c = {
      {{"analyze", P}, ""},
      {{"analyze", P, "--json", D + "/analysis.json"}, D + "/analysis.json"},
      {{"place", P, "-o", P}, P, {0}},  // -o equal to the input: only a plan that holds replaces it
      {{"validate", P, "--episodes", "100", "--json", D + "/validation.json"}, D + "/validation.json"},
      {{"compare", P, "--no-mc", "--json", D + "/compare.json"}, D + "/compare.json"},
      {{"formation", P, "--ekf"}, ""},
      {{"render", P, "-o", D + "/render.png", "--size", "320x200"}, D + "/render.png"},
      {{"screenshot", P, "-o", D + "/screenshot.png", "--size", "800x500"}, D + "/screenshot.png"},
      {{"export", P, "--config", D + "/config.json"}, D + "/config.json"},
      {{"import-floorplan", P, (corpus / "plan-nan.obj").string(), "-o", P}, P, {0}},
      // The as-built record is written when it fails the guarantee too: that is where the markers are.
      {{"asbuilt", P, (corpus / "survey-bom.csv").string(), "-o", P}, P, {0, 3}},
  };
  for (const char* f : {"csv", "json", "svg", "pdf", "dxf", "gltf", "glb", "nav350", "sdf"})
    c.push_back({{"export", P, "--format", f, "-o", D + "/plan." + f}, D + "/plan." + f});
  c.push_back({{"export", P, "--format", "fiducial-slam", "--reuse-codes", "-o", D + "/map.txt"}, D + "/map.txt"});
  // Issue 34: an output that names the input, spelled otherwise too, is refused and replaces nothing.
  const std::string again = D + "/../" + d.filename().string() + "/" + project.filename().string();
  for (std::vector<std::string> args :
       std::vector<std::vector<std::string>>{{"export", P, "--format", "dxf", "-o", P},
                                             {"export", P, "--format", "csv", "-o", again},
                                             {"export", P, "--config", P},
                                             {"analyze", P, "--json", P},
                                             {"validate", P, "--episodes", "10", "--json", again},
                                             {"compare", P, "--no-mc", "--json", P},
                                             {"render", P, "-o", P, "--size", "320x200"}})
    c.push_back({args, P, {}, true});
  return c;
}

std::string command_line(const Command& c) {
  std::string s = "waymark";
  for (const auto& a : c.args) s += " " + a;
  return s;
}

// What every run must satisfy, whatever the input.
void expect_well_behaved(const CliRun& r, const Command& c, const std::vector<std::string>& inputs) {
  const std::string what = command_line(c);
  EXPECT_FALSE(r.signalled) << what << "\n" << r.err;
  const std::set<int> documented = {0, 1, 3, 4, 5, 6, 7, 8};  // 2 is a usage error, and no command here has one
  EXPECT_TRUE(documented.count(r.rc)) << what << ": exit " << r.rc << "\n" << r.err;
  EXPECT_LE(r.max_rss_kib, max_rss_kib) << what;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << what << "\n" << r.err;
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << what << "\n" << r.err;
  EXPECT_FALSE(has_nan(r.out)) << what << "\n" << r.out;
  if (r.rc == 1 || r.rc == 4) {
    bool named = false;
    for (const auto& in : inputs) named = named || r.err.find(fs::path(in).filename().string()) != std::string::npos;
    EXPECT_TRUE(named) << what << ": the message names no input file:\n" << r.err;
  }
}

class Corpus : public ::testing::TestWithParam<Case> {};

TEST_P(Corpus, EverySubcommandEndsWellAndLosesNothing) {
  const Case& k = GetParam();
  const fs::path dir = fs::path(::testing::TempDir()) / ("waymark_corpus_" + k.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const Command& c : commands(dir / (k.name + ".json"), dir)) {
    const fs::path project = make_project(k.name, dir);
    const bool regular = fs::is_regular_file(project);
    const std::string before = regular ? slurp(project) : "";
    if (!c.writes.empty() && c.writes != project.string()) fs::remove(c.writes);
    const CliRun r = run_waymark(c.args, dir);
    std::vector<std::string> inputs = {project.string()};
    if (c.args[0] == "import-floorplan" || c.args[0] == "asbuilt") inputs.push_back(c.args[2]);
    expect_well_behaved(r, c, inputs);
    if (k.refused || (c.names_input && regular)) {
      EXPECT_EQ(r.rc, 1) << command_line(c) << "\n" << r.err;
    }
    // Every project a command writes loads again.
    if (r.rc == 0 && c.writes == project.string() && !c.names_input) {
      const CliRun load = run_waymark({"export", project.string(), "--config", "-"}, dir);
      EXPECT_NE(load.rc, 1) << command_line(c) << " wrote a project the loader refuses:\n" << load.err;
    }
    if (!c.writes.empty() && !c.writes_on.count(r.rc)) {
      if (c.writes == project.string()) {
        if (regular) {
          EXPECT_EQ(slurp(project), before) << command_line(c) << ": failed, and changed its input";
        }
      } else {
        EXPECT_FALSE(fs::exists(c.writes)) << command_line(c) << ": failed, and still wrote " << c.writes;
      }
    }
    if (r.rc == 0 && !c.writes.empty() && fs::path(c.writes).extension() == ".json") {
      EXPECT_FALSE(has_nan(slurp(c.writes))) << command_line(c);
    }
    // Issue 19: place -o dropped the unknown keys it had only warned about.
    if (k.name == "unknown-key" && r.rc == 0 && c.writes == project.string()) {
      EXPECT_NE(slurp(project).find("whatever_new_key"), std::string::npos) << command_line(c) << " dropped a key";
    }
    for (const auto& e : fs::directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
          << command_line(c) << " left " << e.path();
  }
}

INSTANTIATE_TEST_SUITE_P(Inputs, Corpus, ::testing::ValuesIn(cases()), [](const auto& info) {
  std::string n = info.param.name;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

// The other inputs a command reads, each through the command that reads it, with -o equal to the
// project: a survey or floor plan that fails leaves the project as it was.
struct SideInput {
  std::string file, command;  // file: in the corpus, or generated-* (made here: too large to keep)
  int rc;                     // the exit status it must give
};

fs::path side_input(const std::string& name, const fs::path& dir) {
  if (name.rfind("generated-", 0) != 0) return corpus / name;
  const fs::path p = dir / name;
  std::ofstream f(p, std::ios::binary);
  if (name == "generated-checkerboard.yaml") {
    // 1000 x 1000 cells of alternating occupancy: a 100 MiB project before the cap.
    f << "image: generated-checkerboard.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
    std::ofstream g(dir / "generated-checkerboard.pgm", std::ios::binary);
    g << "P5\n1000 1000\n255\n";
    for (int r = 0; r < 1000; ++r)
      for (int c = 0; c < 1000; ++c) g << static_cast<char>((r + c) % 2 ? 0 : 254);
  } else {
    // LIF: a chain of 120,000 edges (past the limit), 1,002 separate routes, a NURBS of 20,000 points.
    const int edges = name == "generated-chain.lif.json" ? 120'000 : name == "generated-routes.lif.json" ? 1'002 : 1;
    const bool separate = name == "generated-routes.lif.json";
    f << R"({"layouts": [{"layoutId": "g", "nodes": [)";
    for (int i = 0; i <= edges * (separate ? 2 : 1); ++i)
      f << (i ? "," : "") << R"({"nodeId": "N)" << i << R"(", "nodePosition": {"x": )" << (separate ? i % 2 : i)
        << R"(, "y": )" << (separate ? i / 2 : 0) << "}}";
    f << R"(], "edges": [)";
    for (int i = 0; i < edges; ++i) {
      const int a = separate ? 2 * i : i;
      f << (i ? "," : "") << R"({"edgeId": "E)" << i << R"(", "startNodeId": "N)" << a << R"(", "endNodeId": "N)"
        << a + 1 << R"(")";
      if (name == "generated-nurbs.lif.json") {
        f << R"(, "vehicleTypeEdgeProperties": [{"vehicleTypeId": "agv", "trajectory": {"degree": 2, "controlPoints": [)";
        const int n = 20'000;
        for (int k = 0; k < n; ++k) f << (k ? "," : "") << R"({"x": )" << k / (n - 1.0) << R"(, "y": 0})";
        f << R"(], "knotVector": [0, 0, 0)";
        for (int k = 1; k + 2 < n; ++k) f << "," << k / (n - 2.0);
        f << ", 1, 1, 1]}}]";
      }
      f << "}";
    }
    f << "]}]}";
  }
  return p;
}
void PrintTo(const SideInput& s, std::ostream* os) { *os << s.command << " " << s.file; }

class SideInputs : public ::testing::TestWithParam<SideInput> {};

TEST_P(SideInputs, AreJudgedAndLoseNothing) {
  const SideInput& s = GetParam();
  const fs::path dir = fs::path(::testing::TempDir()) / ("waymark_corpus_side_" + fs::path(s.file).stem().string());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path project = make_project("control", dir);
  const std::string before = slurp(project);
  const fs::path file = side_input(s.file, dir);
  const Command c{{s.command, project.string(), file.string(), "-o", project.string()}, project.string()};
  const CliRun r = run_waymark(c.args, dir);
  fs::path image = file;  // a ROS map's message may name its image
  image.replace_extension(".pgm");
  expect_well_behaved(r, c, {project.string(), file.string(), image.string()});
  EXPECT_EQ(r.rc, s.rc) << command_line(c) << "\n" << r.err;
  if (r.rc != 0 && !(s.command == "asbuilt" && r.rc == 3)) {
    EXPECT_EQ(slurp(project), before) << command_line(c) << ": failed, and changed the project";
  } else {
    EXPECT_FALSE(has_nan(slurp(project))) << command_line(c);
    const CliRun load = run_waymark({"export", project.string(), "--config", "-"}, dir);
    EXPECT_NE(load.rc, 1) << command_line(c) << " wrote a project the loader refuses:\n" << load.err;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, SideInputs,
    ::testing::Values(
        SideInput{"survey-unknown-ids.csv", "asbuilt", 1},
        // The control's three hand-placed markers fail the guarantee.
        SideInput{"survey-bom.csv", "asbuilt", 3}, SideInput{"survey-extra-field.csv", "asbuilt", 1},
        SideInput{"survey-hex.csv", "asbuilt", 1}, SideInput{"survey-nan.csv", "asbuilt", 1},
        SideInput{"plan-nan.obj", "import-floorplan", 1}, SideInput{"plan-garbage.png", "import-floorplan", 1},
        SideInput{"plan-truncated.dxf", "import-floorplan", 1},
        // Issue 34: results no project could hold, images that lie.
        SideInput{"survey-far.csv", "asbuilt", 1}, SideInput{"plan-nan-coordinate.dxf", "import-floorplan", 1},
        SideInput{"map-short.yaml", "import-floorplan", 1}, SideInput{"map-half.yaml", "import-floorplan", 1},
        SideInput{"map-width-zero.yaml", "import-floorplan", 1}, SideInput{"map-fine-far.yaml", "import-floorplan", 1},
        SideInput{"generated-checkerboard.yaml", "import-floorplan", 1},
        SideInput{"layout-crawling.lif.json", "import-layout", 1},
        SideInput{"layout-weight-1e308.lif.json", "import-layout", 1},
        SideInput{"layout-node-far.lif.json", "import-layout", 1},
        SideInput{"generated-chain.lif.json", "import-layout", 1},
        SideInput{"generated-routes.lif.json", "import-layout", 1},
        SideInput{"generated-nurbs.lif.json", "import-layout", 1}),
    [](const auto& info) {
      std::string n = info.param.file;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace
