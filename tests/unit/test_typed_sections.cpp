// The project's feature sections, typed and parsed once (issue 31): the floor plan with its layers, the
// marker codes, the Monte Carlo run a file recorded; and the one module that words verdicts.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/base/error.hpp"
#include "core/jobs/export.hpp"
#include "core/montecarlo/montecarlo.hpp"
#include "core/project/project_file.hpp"
#include "core/project/verdict.hpp"
#include "core/scene/input.hpp"
#include "support/examples.hpp"
#include "support/load_error.hpp"

namespace waymark {
namespace {

using nlohmann::json;

json version1_with_plan() {
  return json::parse(R"({"format": "waymark-project", "version": 1, "name": "old",
    "trajectories": [{"name": "a", "waypoints": [{"x": 1, "y": 1}, {"x": 5, "y": 1}, {"x": 5, "y": 4}]}],
    "landmarks": [{"id": "L1", "x": 2, "y": 2}],
    "floorplan": {"path": "hall.dxf", "kind": "model", "units": "mm", "up": "z",
                  "transform": {"scale": 0.001, "rotation_deg": 0, "origin": [0, 0], "flip_y": false},
                  "opacity": 0.4, "layers": ["WALLS"], "colour": "grey",
                  "outlines": [[[0, 0], [12, 0], [12, 6]], [[1, 1], [2, 1]]],
                  "installation": {"family": "aruco_4x4_50", "codes": {"L1": 7}}}})");
}

std::string error_of(const json& j) { return test_support::load_error(j); }

TEST(TypedSections, AVersionOneFloorPlanReadsAsOneLayerAndIsWrittenAsVersionTwo) {
  const auto loaded = project::from_json(version1_with_plan(), "old.json");
  const auto& p = loaded.project;
  ASSERT_TRUE(p.floorplan);
  ASSERT_EQ(p.floorplan->layers.size(), 1u);
  EXPECT_EQ(p.floorplan->layers[0].name, "WALLS") << "the one DXF layer read names the layer";
  EXPECT_EQ(p.floorplan->outline_count(), 2u);
  EXPECT_EQ(p.floorplan->point_count(), 5u);
  EXPECT_DOUBLE_EQ(p.floorplan->opacity, 0.4);
  ASSERT_TRUE(p.installation) << "the code table moved out of the floor plan";
  EXPECT_EQ(p.installation->codes.at("L1"), 7);
  // The unknown key is kept, and said so once, by its pointer; and the plan, from before line of sight,
  // blocks nothing and says how to make it block.
  ASSERT_EQ(loaded.warnings.size(), 2u);
  EXPECT_NE(loaded.warnings[0].find("old.json: /floorplan: its layers block no sight line"), std::string::npos)
      << loaded.warnings[0];
  EXPECT_NE(loaded.warnings[0].find("--layer-height LAYER=H|full"), std::string::npos);
  EXPECT_NE(loaded.warnings[1].find("old.json: /floorplan/colour: unknown key, not used (kept when saved)"),
            std::string::npos)
      << loaded.warnings[1];
  EXPECT_FALSE(p.floorplan->layers[0].occludes);
  const json j = project::to_json(p);
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(j["floorplan"]["layers"][0]["name"], "WALLS");
  EXPECT_EQ(j["floorplan"]["layers"][0]["outlines"].size(), 2u);
  EXPECT_FALSE(j["floorplan"].contains("outlines"));
  EXPECT_FALSE(j["floorplan"].contains("installation"));
  EXPECT_EQ(j["floorplan"]["colour"], "grey");
  EXPECT_EQ(j["installation"]["codes"]["L1"], 7);
  // And back: the same plan.
  const auto again = project::from_json(j, "new.json");
  EXPECT_EQ(project::floorplan_json(*again.project.floorplan), project::floorplan_json(*p.floorplan));
  EXPECT_EQ(*again.project.installation, *p.installation);
  EXPECT_EQ(again.warnings.size(), 1u) << "the kept key is still unknown; the layers now say they block nothing";
}

TEST(TypedSections, EveryLayerKeepsWhatItDoesNotKnowAndBadPointsNameTheirPlace) {
  auto j = project::to_json(project::from_json(version1_with_plan(), "old.json").project);
  j["floorplan"]["layers"][0]["surface_finish"] = "matte";  // a key a later build reads
  j["floorplan"]["layers"][0]["occludes"] = true;
  j["floorplan"]["layers"][0]["height"] = 9.5;
  const auto loaded = project::from_json(j, "t.json");
  EXPECT_EQ(loaded.project.floorplan->layers[0].extra["surface_finish"], "matte");
  EXPECT_EQ(*loaded.project.floorplan->layers[0].height, 9.5);
  const auto back = project::to_json(loaded.project)["floorplan"]["layers"][0];
  EXPECT_EQ(back["surface_finish"], "matte");
  EXPECT_EQ(back["height"], 9.5);
  EXPECT_EQ(back["occludes"], true);
  j["floorplan"]["layers"][0]["height"] = "tall";
  EXPECT_NE(error_of(j).find("t.json: /floorplan/layers/0/height: expected a height in metres or \"full\""),
            std::string::npos)
      << error_of(j);
  j["floorplan"]["layers"][0]["height"] = "full";
  EXPECT_FALSE(project::from_json(j, "t.json").project.floorplan->layers[0].height) << "full height";
  j["floorplan"]["layers"][0]["outlines"][1][1][0] = "x";
  EXPECT_NE(error_of(j).find("t.json: /floorplan/layers/0/outlines/1/1/0:"), std::string::npos) << error_of(j);
  j["floorplan"]["layers"][0]["outlines"][1][1][0] = 2e7;
  EXPECT_NE(error_of(j).find("/floorplan/layers/0/outlines/1/1/0"), std::string::npos) << "beyond 1,000 km";
  j = version1_with_plan();
  j["floorplan"]["kind"] = "sketch";
  EXPECT_NE(error_of(j).find("t.json: /floorplan/kind: expected \"model\" or \"raster\""), std::string::npos);
  j = version1_with_plan();
  j["floorplan"]["installation"]["codes"]["L1"] = -3;
  EXPECT_NE(error_of(j).find("/floorplan/installation/codes/L1: a marker code is 0 or more"), std::string::npos);
}

TEST(TypedSections, AFloorPlanSectionWithOnlyCodesIsNoFloorPlan) {
  auto j = version1_with_plan();
  j["floorplan"] = {{"installation", {{"family", "apriltag_36h11"}, {"codes", {{"L1", 4}}}}}};
  const auto p = project::from_json(j, "t.json").project;
  EXPECT_FALSE(p.floorplan) << "version 1 kept the codes there when nothing was imported";
  ASSERT_TRUE(p.installation);
  EXPECT_EQ(p.installation->family, "apriltag_36h11");
  EXPECT_FALSE(project::to_json(p).contains("floorplan"));
}

TEST(TypedSections, TheSceneTakesTheOutlinesOfEveryLayer) {
  auto p = project::from_json(version1_with_plan(), "old.json").project;
  p.floorplan->layers.push_back({.name = "RACKS", .outlines = {{{3, 3}, {4, 3}, {4, 4}, {3, 3}}}});
  const auto in = scene::input_from_project(p, nullptr);
  ASSERT_EQ(in.floorplan.size(), 3u);
  EXPECT_EQ(in.floorplan[2].size(), 4u);
}

TEST(Verdicts, ARecordedRunIsReadOnceAndWordedByOneModule) {
  auto j = version1_with_plan();
  j["montecarlo"] = {{"episodes", 200},
                     {"result",
                      {{"p_mc", 0.9931},
                       {"interval", {0.9902, 0.9960}},
                       {"episodes", 200},
                       {"p_run", 0.9},
                       {"p_run_interval", {0.85, 0.94}},
                       {"verdict", "meets"},
                       {"guarantee", "run"},
                       {"run_verdict", "fails"}}}};
  const auto p = project::from_json(j, "t.json").project;
  const auto m = p.recorded_montecarlo();
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->run_guarantee);
  ASSERT_TRUE(m->verdict);
  EXPECT_EQ(*m->verdict, project::Verdict::fails) << "the run guarantee decides";
  EXPECT_EQ(project::montecarlo_verdict_line(*m), "Monte Carlo, whole runs, FAILS p_min, 200 episodes");
  EXPECT_EQ(project::montecarlo_numbers_line(*m), "p_MC 0.9931 [0.9902, 0.9960], p_run 0.900 [0.850, 0.940]");
  EXPECT_EQ(project::to_json(p)["montecarlo"]["result"]["p_mc"], 0.9931) << "kept verbatim";
  EXPECT_EQ(project::verdict_from_string("undecided"), project::Verdict::undecided);
  EXPECT_THROW(project::verdict_from_string("maybe"), Error);
  EXPECT_STREQ(project::verdict_phrase(project::Verdict::undecided), "undecided (more episodes needed)");
  EXPECT_STREQ(project::verdict_mark(project::Verdict::fails), "FAIL");
  EXPECT_STREQ(project::apriori_word(false), "FAILS");
}

TEST(Verdicts, ARunsSummaryIsWhatItsResultSays) {
  montecarlo::Result r;
  r.p_mc = 0.995;
  r.interval = {0.993, 0.997};
  r.episodes_done = 300;
  r.p_run = 0.97;
  r.p_run_interval = {0.95, 0.98};
  r.verdict = montecarlo::Verdict::meets;
  r.run_verdict = montecarlo::Verdict::fails;
  auto m = r.summary();
  EXPECT_DOUBLE_EQ(m.p_mc, 0.995);
  EXPECT_DOUBLE_EQ(m.interval->x(), 0.993);
  EXPECT_EQ(m.episodes, 300);
  EXPECT_EQ(*m.verdict, project::Verdict::meets);
  EXPECT_FALSE(m.run_guarantee);
  r.guarantee = montecarlo::Guarantee::run;
  m = r.summary();
  EXPECT_EQ(*m.verdict, project::Verdict::fails) << "the decisive verdict";
  EXPECT_TRUE(m.run_guarantee);
}

TEST(Verdicts, TheExportReportsTheRunItIsGivenElseTheRecordedOne) {
  const auto p = test_support::load_example("t5-pick-place-range");
  jobs::ExportRequest r;
  r.format = "svg";
  r.out = test_support::scratch_file("typed", "plan.svg");
  auto text = [&] {
    std::stringstream ss;
    ss << std::ifstream(r.out).rdbuf();
    return ss.str();
  };
  jobs::run_export(p, r);
  EXPECT_NE(text().find("p_MC: not computed"), std::string::npos);
  project::MonteCarloSummary m;
  m.p_mc = 0.98;
  m.episodes = 40;
  m.verdict = project::Verdict::fails;
  r.montecarlo = m;
  jobs::run_export(p, r);
  EXPECT_NE(text().find("Monte Carlo FAILS p_min, 40 episodes"), std::string::npos);
  EXPECT_NE(text().find("do not install this plan"), std::string::npos) << "a failing run puts the banner on";
  r.format = "config";
  r.out = test_support::scratch_file("typed", "plan.config.json");
  jobs::run_export(p, r);
  const auto j = json::parse(text());
  EXPECT_EQ(j["montecarlo"]["verdict"], "fails");
  EXPECT_EQ(j["montecarlo"]["episodes"], 40);
}

}  // namespace
}  // namespace waymark
