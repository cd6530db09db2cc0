// The facility commands end to end: as-built checks, every export format, floor-plan import.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "core/imports/asbuilt.hpp"
#include "core/installation/installation_list.hpp"
#include "core/project/project_file.hpp"
#include "core/scene/input.hpp"

namespace fs = std::filesystem;
using namespace waymark;
using test_cli::example;
using test_cli::scratch;

namespace {

std::string dxf_line(double x0, double y0, double x1, double y1) {
  return "0\nLINE\n8\nWALLS\n10\n" + std::to_string(x0) + "\n20\n" + std::to_string(y0) + "\n30\n0.0\n11\n" +
         std::to_string(x1) + "\n21\n" + std::to_string(y1) + "\n31\n0.0\n";
}

}  // namespace

TEST(AsBuilt, Cli) {
  const fs::path dir = scratch("").parent_path();
  const auto p = project::load_project(example("t4-sweep-range-bearing.json")).project;
  std::ofstream(dir / "survey.csv") << installation::installation_csv(installation::installation_list(p));
  const std::string proj = example("t4-sweep-range-bearing.json");
  const std::string base = std::string(WAYMARK_BINARY) + " asbuilt " + proj + " ";
  EXPECT_EQ(
      std::system(
          (base + (dir / "survey.csv").string() + " --json " + (dir / "r.json").string() + " >/dev/null 2>&1").c_str()),
      0);
  // Move one marker by 5 m in the survey: flagged, and the exit code says the guarantee fails (3).
  auto rows = installation::parse_csv(installation::installation_csv(installation::installation_list(p)));
  std::string text;
  // Row 0 is the header: move the first marker's x.
  for (size_t i = 0; i < rows.size(); ++i) {
    if (i == 1) rows[i][4] = std::to_string(std::stod(rows[i][4]) + 5.0);
    for (size_t k = 0; k < rows[i].size(); ++k) text += (k ? "," : "") + rows[i][k];
    text += "\n";
  }
  const std::string moved_id = rows[1][1];
  std::ofstream(dir / "moved.csv") << text;
  const int rc = std::system((base + (dir / "moved.csv").string() + " > " + (dir / "out.txt").string()).c_str());
  std::ifstream in(dir / "out.txt");
  const std::string out((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(out.find(moved_id + " (#1, code "), std::string::npos) << out;
  EXPECT_NE(out.find("): MOVED 5.000 m"), std::string::npos) << out;
  const auto r = imports::check_as_built(p, imports::parse_survey_csv(text, "moved.csv"));
  EXPECT_EQ(WEXITSTATUS(rc), r.guarantee_holds() ? 0 : 3);
}

// Issue 19: a survey none of whose ids is in the plan is the wrong file: -o, even onto the project
// itself, is not written (it used to remove every marker).
TEST(AsBuilt, AForeignSurveyNeverWipesTheProject) {
  const auto copy = scratch("plan.json");
  fs::copy_file(example("t5-pick-place-range.json"), copy, fs::copy_options::overwrite_existing);
  const auto survey = scratch("foreign.csv");
  std::ofstream(survey) << "id,x,y\nX1,1.0,2.0\nX2,3.0,4.0\n";
  const std::string before = test_cli::slurp(copy);
  const auto r = test_cli::run_waymark("asbuilt " + copy.string() + " " + survey.string() + " -o " + copy.string());
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("none of its 2 ids is a marker of"), std::string::npos) << r.err;
  EXPECT_EQ(test_cli::slurp(copy), before);
}

TEST(Export, CliWritesEveryFormat) {
  const fs::path proj = scratch("cli.json");
  fs::copy_file(fs::path(WAYMARK_SOURCE_DIR) / "projects/t5-pick-place-range-bearing.json", proj,
                fs::copy_options::overwrite_existing);
  for (const char* f : {"csv", "json", "svg", "pdf", "dxf", "gltf", "nav350"}) {
    const fs::path out = scratch(std::string("cli-out.") + f);
    const std::string cmd = std::string(WAYMARK_BINARY) + " export " + proj.string() + " --format " + f + " -o " +
                            out.string() + " --save-codes >/dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << f;
    EXPECT_GT(fs::file_size(out), 20u) << f;
  }
  // --save-codes kept the table in the project.
  const auto p = project::load_project(proj).project;
  ASSERT_TRUE(p.installation);
  EXPECT_EQ(p.installation->codes.size(), p.landmarks.size());
  const std::string bad = std::string(WAYMARK_BINARY) + " export " + proj.string() + " --format docx -o x 2>/dev/null";
  EXPECT_NE(std::system(bad.c_str()), 0);
}

TEST(Floorplan, CliImportLeavesProjectUntouchedOnError) {
  const fs::path proj = scratch("cli-project.json");
  fs::copy_file(fs::path(WAYMARK_SOURCE_DIR) / "projects/t1-figure-eight-range-bearing.json", proj,
                fs::copy_options::overwrite_existing);
  std::ifstream before_in(proj);
  const std::string before((std::istreambuf_iterator<char>(before_in)), {});
  const std::string bin = WAYMARK_BINARY;
  const std::string bad = bin + " import-floorplan " + proj.string() + " " + scratch("missing.dxf").string() + " -o " +
                          proj.string() + " -q 2>" + scratch("err.txt").string();
  EXPECT_NE(std::system(bad.c_str()), 0);
  std::ifstream after_in(proj);
  const std::string after((std::istreambuf_iterator<char>(after_in)), {});
  EXPECT_EQ(before, after);
  std::ifstream err(scratch("err.txt"));
  const std::string msg((std::istreambuf_iterator<char>(err)), {});
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
  // And a good import writes the layer: a 10 m x 5 m hall drawn in millimetres.
  const fs::path hall_dxf = scratch("hall.dxf");
  std::ofstream(hall_dxf) << "0\nSECTION\n2\nENTITIES\n"
                          << dxf_line(0, 0, 10000, 0) << dxf_line(10000, 0, 10000, 5000)
                          << dxf_line(10000, 5000, 0, 5000) << dxf_line(0, 5000, 0, 0) << "0\nENDSEC\n0\nEOF\n";
  const std::string good = bin + " import-floorplan " + proj.string() + " " + hall_dxf.string() +
                           " --units mm --origin 0,0 --rotation 0 -q -o " + proj.string() + " >/dev/null";
  ASSERT_EQ(std::system(good.c_str()), 0);
  const auto p = project::load_project(proj).project;
  ASSERT_TRUE(p.floorplan);
  EXPECT_EQ(p.floorplan->path, "hall.dxf");
  EXPECT_EQ(p.floorplan->outline_count(), 1u);
}

// Issue 43 point 6: a DXF layer's closed outlines become free-navigation areas; a layer the plan does not have
// is refused by name and nothing is written.
TEST(Floorplan, CliAreaLayersBecomeFreeNavigationAreas) {
  const fs::path proj = scratch("areas-project.json"), out = scratch("areas-out.json"), dxf = scratch("floor.dxf");
  fs::copy_file(fs::path(WAYMARK_SOURCE_DIR) / "projects/t1-figure-eight-range-bearing.json", proj,
                fs::copy_options::overwrite_existing);
  auto rect = [](const std::string& layer, double x0, double y0, double x1, double y1) {
    auto n = [](double v) { return std::to_string(v); };
    return "0\nLWPOLYLINE\n8\n" + layer + "\n90\n4\n70\n1\n10\n" + n(x0) + "\n20\n" + n(y0) + "\n10\n" + n(x1) +
           "\n20\n" + n(y0) + "\n10\n" + n(x1) + "\n20\n" + n(y1) + "\n10\n" + n(x0) + "\n20\n" + n(y1) + "\n";
  };
  std::ofstream(dxf) << "0\nSECTION\n2\nENTITIES\n"
                     << rect("WALLS", 0, 0, 15, 15) << rect("FLOOR", 1, 1, 7, 14) << rect("FLOOR", 8, 1, 14, 14)
                     << "0\nENDSEC\n0\nEOF\n";
  const auto r = test_cli::run_waymark("import-floorplan " + proj.string() + " " + dxf.string() +
                                       " --units m --area-layers FLOOR -q -o " + out.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("2 free-navigation areas from 1 layer"), std::string::npos) << r.out;
  const auto p = project::load_project(out).project;
  ASSERT_EQ(p.areas.size(), 2u);
  EXPECT_EQ(p.areas[0].name, "FLOOR 1");
  EXPECT_EQ(p.areas[1].name, "FLOOR 2");
  EXPECT_EQ(p.areas[1].outline.size(), 4u) << "the closing point is not a corner";
  EXPECT_NEAR(model::polygon_area(p.areas[1].outline), 6.0 * 13.0, 1e-9);
  const auto bad = test_cli::run_waymark("import-floorplan " + proj.string() + " " + dxf.string() +
                                         " --units m --area-layers DOCK -q -o " + scratch("bad.json").string());
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.err.find("--area-layers: no layer \"DOCK\""), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(scratch("bad.json")));
}

// Issue 43 point 6: `import-layout --corridors area` makes each LIF corridor a free-navigation area, which
// places and validates with its missions; the default keeps today's zones.
TEST(Layout, CliCorridorsBecomeAreasOnRequest) {
  auto lif = nlohmann::json::parse(std::ifstream(fs::path(WAYMARK_SOURCE_DIR) / "projects/layouts/example-hall.lif.json"));
  for (auto& e : lif["layouts"][0]["edges"])
    e["vehicleTypeEdgeProperties"][0]["corridor"] = {{"maximumLeftWidth", 1.0}, {"maximumRightWidth", 1.0}};
  const fs::path file = scratch("corridors.lif.json"), zones = scratch("corridor-zones.json"),
                 areas = scratch("corridor-areas.json"), placed = scratch("corridor-placed.json");
  std::ofstream(file) << lif.dump();
  const std::string t1 = example("t1-figure-eight-range-bearing.json");
  const auto z = test_cli::run_waymark("import-layout " + t1 + " " + file.string() + " -o " + zones.string());
  ASSERT_EQ(z.rc, 0) << z.err;
  EXPECT_NE(z.out.find("2 corridor zones"), std::string::npos) << z.out;
  EXPECT_TRUE(project::load_project(zones).project.areas.empty());
  const auto a =
      test_cli::run_waymark("import-layout " + t1 + " " + file.string() + " --corridors area -o " + areas.string());
  ASSERT_EQ(a.rc, 0) << a.err;
  EXPECT_NE(a.out.find("2 corridor areas"), std::string::npos) << a.out;
  const auto p = project::load_project(areas).project;
  ASSERT_EQ(p.areas.size(), 2u);
  EXPECT_EQ(p.areas[1].name, "corridor ES");
  EXPECT_DOUBLE_EQ(*p.areas[1].speed, 0.3);
  EXPECT_EQ(p.regions.size(), 1u) << "the station's zone only";
  const auto pl = test_cli::run_waymark("place " + areas.string() + " -o " + placed.string());
  ASSERT_EQ(pl.rc, 0) << pl.err;
  // The short spur's band (10.8 m) has missions too, half its drivable diagonal long.
  const auto v = test_cli::run_waymark("validate " + placed.string() + " --missions 10 --json -");
  ASSERT_EQ(v.rc, 0) << v.err;
  const auto j = nlohmann::json::parse(v.out);
  ASSERT_EQ(j["areas"].size(), 2u);
  EXPECT_EQ(j["areas"][1]["name"], "corridor ES");
  EXPECT_EQ(j["areas"][1]["missions"], 10);
  const auto bad =
      test_cli::run_waymark("import-layout " + t1 + " " + file.string() + " --corridors lanes -o " + areas.string());
  EXPECT_NE(bad.rc, 0);
}

// Issue 43 point 6: `import-floorplan --area-from-free NAME` makes a ROS map's free cells an area; a plan
// without free cells (a DXF) is refused by name and nothing is written.
TEST(Floorplan, CliFreeCellsOfARosMapBecomeAnArea) {
  const fs::path dir = scratch("").parent_path();
  const int W = 120, H = 80;  // 6 m x 4 m of 5 cm cells, walled, a 1 m pillar in the middle
  std::string pgm = "P5\n" + std::to_string(W) + " " + std::to_string(H) + "\n255\n";
  for (int row = 0; row < H; ++row)
    for (int c = 0; c < W; ++c) {
      const bool wall = row == 0 || c == 0 || row == H - 1 || c == W - 1 || (c >= 50 && c < 70 && row >= 30 && row < 50);
      pgm += static_cast<char>(wall ? 0 : 254);
    }
  std::ofstream(dir / "room.pgm", std::ios::binary) << pgm;
  std::ofstream(dir / "room.yaml") << "image: room.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                      "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const fs::path out = scratch("room-area.json");
  const std::string t1 = example("t1-figure-eight-range-bearing.json");
  const auto r = test_cli::run_waymark("import-floorplan " + t1 + " " + (dir / "room.yaml").string() +
                                       " --area-from-free room -q -o " + out.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("1 free-navigation area from the map's free cells"), std::string::npos) << r.out;
  const auto p = project::load_project(out).project;
  ASSERT_EQ(p.areas.size(), 1u);
  EXPECT_EQ(p.areas[0].name, "room");
  EXPECT_NEAR(model::polygon_area(p.areas[0].outline), 5.9 * 3.9, 1e-9);
  ASSERT_EQ(p.areas[0].holes.size(), 1u);
  EXPECT_NEAR(model::polygon_area(p.areas[0].holes[0]), 1.0, 1e-9);
  const fs::path dxf = scratch("lines.dxf"), bad = scratch("room-bad.json");
  std::ofstream(dxf) << "0\nSECTION\n2\nENTITIES\n" << dxf_line(0, 0, 5, 0) << "0\nENDSEC\n0\nEOF\n";
  const auto no = test_cli::run_waymark("import-floorplan " + t1 + " " + dxf.string() +
                                        " --units m --area-from-free room -q -o " + bad.string());
  EXPECT_EQ(no.rc, 1);
  EXPECT_NE(no.err.find("--area-from-free: no free part"), std::string::npos) << no.err;
  EXPECT_FALSE(fs::exists(bad));
}
