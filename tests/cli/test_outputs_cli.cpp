// An output never replaces an input (core/base/input_files.hpp): every command compares its outputs with
// the files it read by identity, refuses the match unless it writes its project in place by design, and
// writes only to regular files or new paths.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "cli/cli_run.hpp"
#include "core/exports/export_plan.hpp"

namespace {

namespace fs = std::filesystem;
using test_cli::run_waymark;
using test_cli::scratch;
using test_cli::slurp;

fs::path copy_of(const std::string& example, const std::string& name) {
  const fs::path p = scratch(name);
  fs::copy_file(test_cli::example(example), p, fs::copy_options::overwrite_existing);
  return p;
}

TEST(Outputs, NoReportOrExportReplacesTheProject) {
  const fs::path p = copy_of("t1-figure-eight-range.json", "p.json");
  const std::string before = slurp(p);
  for (const std::string args :
       {"export " + p.string() + " --format dxf -o " + p.string(), "export " + p.string() + " --config " + p.string(),
        "analyze " + p.string() + " --json " + p.string(),
        "validate " + p.string() + " --episodes 20 --json " + p.string()}) {
    const auto r = run_waymark(args);
    EXPECT_NE(r.rc, 0) << args;
    EXPECT_NE(r.err.find("is an input of this command"), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(slurp(p), before) << args << " changed the project";
  }
}

TEST(Outputs, IdentityNotSpellingDecides) {
  // A hard link and a path through ".." name the same file.
  const fs::path p = copy_of("t1-figure-eight-range.json", "p.json");
  const fs::path link = scratch("link.json");
  fs::remove(link);
  fs::create_hard_link(p, link);
  const std::string before = slurp(p);
  const fs::path dotted = p.parent_path() / ".." / p.parent_path().filename() / "p.json";
  for (const fs::path& out : {link, dotted}) {
    const auto r = run_waymark("export " + p.string() + " --format csv -o " + out.string());
    EXPECT_NE(r.rc, 0) << out;
    EXPECT_EQ(slurp(p), before);
  }
}

TEST(Outputs, TheOtherInputsAreProtectedToo) {
  const fs::path p = copy_of("t1-figure-eight-range.json", "p.json");
  const fs::path lif = scratch("l.lif.json");
  fs::copy_file(test_cli::example("layouts/example-hall.lif.json"), lif, fs::copy_options::overwrite_existing);
  const std::string layout = slurp(lif);
  const auto r = run_waymark("import-layout " + p.string() + " " + lif.string() + " -o " + lif.string());
  EXPECT_NE(r.rc, 0) << r.err;
  EXPECT_EQ(slurp(lif), layout) << "the layout was replaced";
}

TEST(Outputs, ProjectsWrittenInPlaceByDesignStillAre) {
  const fs::path p = copy_of("t1-figure-eight-range.json", "p.json");
  const auto placed = run_waymark("place " + p.string() + " -o " + p.string() + " --linearization-radius 0");
  EXPECT_EQ(placed.rc, 0) << placed.err;
  const auto renumbered = run_waymark("renumber " + p.string() + " -o " + p.string());
  EXPECT_EQ(renumbered.rc, 0) << renumbered.err;
  // ... and the result loads.
  EXPECT_EQ(run_waymark("analyze " + p.string()).rc, 0);
}

TEST(Outputs, OnlyRegularFilesOrNewPaths) {
  const fs::path p = copy_of("t1-figure-eight-range.json", "p.json");
  const fs::path fifo = scratch("fifo");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string out : {std::string("/dev/null"), fifo.string(), p.parent_path().string()}) {
    const auto r = run_waymark("export " + p.string() + " --format csv -o " + out);
    EXPECT_NE(r.rc, 0) << out;
    EXPECT_NE(r.err.find("an output is written only to a regular file or a new path"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::is_fifo(fifo)) << "the FIFO is still a FIFO";
  EXPECT_EQ(run_waymark("export " + p.string() + " --format csv -o " + scratch("new.csv").string()).rc, 0);
}

}  // namespace

// Issue 34 point 2: what a command writes as a project loads again. A layout whose speed makes a route of
// millions of steps is refused before anything is written, naming the limit; the old output stays.
TEST(Outputs, AWrittenProjectAlwaysLoads) {
  const fs::path p = copy_of("t1-figure-eight-range.json", "p.json");
  std::string lif = slurp(test_cli::example("layouts/example-hall.lif.json"));
  for (size_t at = lif.find("\"maxSpeed\""); at != std::string::npos; at = lif.find("\"maxSpeed\"", at + 1)) {
    const size_t colon = lif.find(':', at), end = lif.find_first_of(",}\n", colon);
    lif.replace(colon + 1, end - colon - 1, " 0.0001");
  }
  const fs::path slow = scratch("slow.lif.json");
  std::ofstream(slow) << lif;
  const fs::path out = scratch("out.json");
  std::ofstream(out) << "{\"old\": true}\n";
  const auto r = run_waymark("import-layout " + p.string() + " " + slow.string() + " -o " + out.string());
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find(out.string() + ": not written, as the loader would refuse it: /trajectories/"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("more than the 2000000 a trajectory may have"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out), "{\"old\": true}\n") << "the old output stays";
}

// Every number an option takes is finite: NaN passes a range check, so it is refused on its own.
TEST(Outputs, NoOptionTakesNaNOrInfinity) {
  const std::string t1 = test_cli::example("t1-figure-eight-range.json");
  const std::string lif = test_cli::example("layouts/example-hall.lif.json");
  const fs::path out = scratch("out.json");
  for (const std::string args : {"import-layout " + t1 + " " + lif + " --zone-size nan -o " + out.string(),
                                 "export " + t1 + " --format nav350 --size nan -o " + out.string(),
                                 "place " + t1 + " --install-tolerance nan -o " + out.string(),
                                 "asbuilt " + t1 + " " + lif + " --tolerance -nan"}) {
    const auto r = run_waymark(args);
    EXPECT_EQ(r.rc, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find("is not a finite number"), std::string::npos) << args << ": " << r.err;
  }
}

// Issue 34 point 5: temporary names never leak into what is written. assimp names a glTF's buffer after the
// file it writes (the temporary one) unless that name holds ".gltf"; the buffer takes the output's name.
TEST(Outputs, NoTemporaryNameLeaks) {
  const fs::path dir = scratch("gltf");
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const std::string name : {"scene.GLTF", "scene"}) {
    const auto r = run_waymark("export " + test_cli::example("t1-figure-eight-camera-marker.json") +
                               " --format gltf -o " + (dir / name).string());
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("wrote " + (dir / "scene.bin").string()), std::string::npos) << r.out;
    EXPECT_NE(slurp(dir / name).find("\"uri\": \"scene.bin\""), std::string::npos) << name;
  }
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files.insert(e.path().filename().string());
  EXPECT_EQ(files, (std::set<std::string>{"scene", "scene.GLTF", "scene.bin"}));
}

// "-o -" writes the one file to stdout and nothing else there; a format with companion files is refused.
TEST(Outputs, DashWritesTheFileToStdout) {
  const std::string project = test_cli::example("warehouse-60x40-nav350-racks.json");
  const fs::path file = scratch("plan.csv");
  ASSERT_EQ(run_waymark("export " + project + " --format csv -o " + file.string()).rc, 0);
  const auto r = run_waymark("export " + project + " --format csv -o -");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out, slurp(file));
  EXPECT_FALSE(fs::exists("-"));
  // The list's notes, a file beside it otherwise, go to stderr with the list on stdout.
  EXPECT_TRUE(fs::exists(waymark::exports::csv_notes_path(file)));
  EXPECT_NE(r.err.find("note: units: metres"), std::string::npos) << r.err;
  const auto pdf = run_waymark("export " + project + " --format pdf -o -");
  ASSERT_EQ(pdf.rc, 0) << pdf.err;
  EXPECT_EQ(pdf.out.rfind("%PDF-", 0), 0u);
  const auto gltf = run_waymark("export " + project + " --format gltf -o -");
  EXPECT_EQ(gltf.rc, 1);
  EXPECT_TRUE(gltf.out.empty());
  EXPECT_NE(gltf.err.find("give -o a path"), std::string::npos) << gltf.err;
}

// Issue 43 point 5: the printed plan of a free-navigation area draws its coverage map with a legend band, and
// its title block counts areas and lanes, not lanes as routes.
TEST(PlanSheet, AnAreasPlanShowsItsCoverageLegendAndCountsAreas) {
  const auto out = test_cli::scratch("amr.svg");
  const auto r = test_cli::run_waymark("export " + test_cli::example("warehouse-60x40-nav350-amr.json") +
                                       " --format svg -o " + out.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string svg = test_cli::slurp(out);
  EXPECT_NE(svg.find("free-navigation area: robots drive any path inside"), std::string::npos);
  EXPECT_NE(svg.find("coverage: the worst a / d_max of the area"), std::string::npos);
  EXPECT_NE(svg.find("blind cell: fewer than 3 landmarks in view"), std::string::npos);
  EXPECT_NE(svg.find("A-priori check: guarantee holds on 1 of 1 area (3310 lanes, 4072 turns)"), std::string::npos);
}
