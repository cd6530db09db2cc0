// Plan against reality: a surveyed CSV read back, a marker moved out of place flagged, the guarantee
// re-checked with the as-built positions.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/base/error.hpp"
#include "core/io/asbuilt.hpp"
#include "core/io/installation_list.hpp"
#include "core/project/project_file.hpp"

namespace fs = std::filesystem;
using namespace waymark;

namespace {

project::Project placed() {
  return project::load_project(fs::path(WAYMARK_SOURCE_DIR) / "projects/t4-sweep-range-bearing.json").project;
}

}  // namespace

TEST(AsBuilt, SurveyCsvColumnsAndErrors) {
  const auto s = io::parse_survey_csv("Marker_ID,x_mm,y_mm,note\nL1,1500,-250,ok\n\"L,2\",0,1000,\n", "s.csv");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].id, "L,2");
  EXPECT_DOUBLE_EQ(s[0].x, 1.5);
  EXPECT_DOUBLE_EQ(s[0].y, -0.25);
  try {
    io::parse_survey_csv("id,x,y\nL1,1.0,abc\n", "s.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.csv: line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::parse_survey_csv("name,east,north\n", "s.csv"), Error);
}

// Issues 17 and 19: Excel's byte order mark is no part of the header; hexadecimal, infinities and rows
// with more fields than the header are errors that name the line, never numbers read shifted.
TEST(AsBuilt, SurveyBomHexAndExtraFields) {
  const auto bom = io::parse_survey_csv("\xEF\xBB\xBFid,x,y\nS\xC3\xA4ule 1,1.5,2\n", "excel.csv");
  ASSERT_EQ(bom.size(), 1u);
  EXPECT_EQ(bom[0].id, "S\xC3\xA4ule 1");
  EXPECT_DOUBLE_EQ(bom[0].x, 1.5);
  auto error = [](const std::string& text) {
    try {
      io::parse_survey_csv(text, "s.csv");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error("id,x,y\nL1,0x1A,2\n"), "s.csv: line 2: \"0x1A\" is not a decimal number");
  EXPECT_EQ(error("id,x,y\nL1,inf,2\n"), "s.csv: line 2: \"inf\" is not a decimal number");
  EXPECT_EQ(error("id,x,y\nL1,1e300,2\n"), "s.csv: line 2: \"1e300\" is not a decimal number");
  EXPECT_EQ(error("id,x,y\nL1,10,32,7\n"),
            "s.csv: line 2: 4 fields, the header has 3 (a comma inside an unquoted field?)");
  EXPECT_DOUBLE_EQ(io::parse_survey_csv("id,x,y\nL1, -2.5e1 ,3\n", "s.csv")[0].x, -25.0) << "spaces around";
}

TEST(AsBuilt, InstalledAsPlannedKeepsTheGuarantee) {
  const auto p = placed();
  // The installation list itself, filled in as surveyed (positions within a few mm).
  const auto survey = io::parse_survey_csv(io::installation_csv(io::installation_list(p)), "list.csv");
  const auto r = io::check_as_built(p, survey, 0.05);
  EXPECT_EQ(r.moved_count(), 0);
  EXPECT_EQ(r.missing_count(), 0);
  EXPECT_EQ(r.planned_analysis.guarantee_holds(), r.as_built_analysis.guarantee_holds());
  ASSERT_EQ(r.as_built_analysis.trajectories.size(), r.planned_analysis.trajectories.size());
  for (size_t i = 0; i < r.as_built_analysis.trajectories.size(); ++i)
    EXPECT_EQ(r.as_built_analysis.trajectories[i].apriori.t_max, r.planned_analysis.trajectories[i].apriori.t_max);
}

TEST(AsBuilt, MovedMarkerIsFlaggedAndTheGuaranteeRechecked) {
  const auto p = placed();
  ASSERT_TRUE(estimation::analyze(p).guarantee_holds()) << "the example is a placed, valid plan";
  std::vector<io::SurveyedMarker> survey;
  for (const auto& l : p.landmarks) survey.push_back({l.id, l.x + 0.01, l.y - 0.01});  // 1.4 cm: in place
  // One marker put up 6 m away from its place, one never installed, one extra that is not in the plan.
  survey[2].x += 6.0;
  const std::string missing = survey[5].id;
  survey.erase(survey.begin() + 5);
  survey.push_back({"STRAY", 1.0, 1.0});
  const auto r = io::check_as_built(p, survey, 0.10);
  EXPECT_EQ(r.moved_count(), 1);
  EXPECT_TRUE(r.markers[2].moved);
  EXPECT_NEAR(r.markers[2].displacement, std::hypot(6.01, 0.01), 1e-9);
  EXPECT_FALSE(r.markers[0].moved);
  EXPECT_EQ(r.missing_count(), 1);
  EXPECT_FALSE(r.markers[5].surveyed);
  EXPECT_EQ(r.markers[5].id, missing);
  ASSERT_EQ(r.unknown.size(), 1u);
  EXPECT_EQ(r.unknown[0], "STRAY");
  // The as-built project holds the surveyed positions, without the missing marker.
  EXPECT_EQ(r.as_built.landmarks.size(), p.landmarks.size() - 1);
  EXPECT_NEAR(r.as_built.landmarks[2].x, p.landmarks[2].x + 6.01, 1e-12);
  // The greedy placement keeps no spare marker: with one moved and one missing the guarantee is lost somewhere.
  EXPECT_FALSE(r.guarantee_holds());
  const auto j = io::as_built_json(r);
  EXPECT_EQ(j["moved"], 1);
  EXPECT_EQ(j["as_built"]["holds"], false);
}
