// Plan against reality: a surveyed CSV read back, a marker moved out of place flagged, the guarantee
// re-checked with the as-built positions.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/base/error.hpp"
#include "core/imports/asbuilt.hpp"
#include "core/installation/installation_list.hpp"
#include "core/installation/marker_codes.hpp"
#include "core/project/project_file.hpp"

namespace fs = std::filesystem;
using namespace waymark;

namespace {

project::Project placed() {
  return project::load_project(fs::path(WAYMARK_SOURCE_DIR) / "projects/t4-sweep-range-bearing.json").project;
}

}  // namespace

TEST(AsBuilt, SurveyCsvColumnsAndErrors) {
  const auto s = imports::parse_survey_csv("Marker_ID,x_mm,y_mm,note\nL1,1500,-250,ok\n\"L,2\",0,1000,\n", "s.csv");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].id, "L,2");
  EXPECT_DOUBLE_EQ(s[0].x, 1.5);
  EXPECT_DOUBLE_EQ(s[0].y, -0.25);
  try {
    imports::parse_survey_csv("id,x,y\nL1,1.0,abc\n", "s.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.csv: line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(imports::parse_survey_csv("name,east,north\n", "s.csv"), Error);
}

// Issues 17 and 19: Excel's byte order mark is no part of the header; hexadecimal, infinities and rows
// with more fields than the header are errors that name the line, never numbers read shifted.
TEST(AsBuilt, SurveyBomHexAndExtraFields) {
  const auto bom = imports::parse_survey_csv("\xEF\xBB\xBFid,x,y\nS\xC3\xA4ule 1,1.5,2\n", "excel.csv");
  ASSERT_EQ(bom.size(), 1u);
  EXPECT_EQ(bom[0].id, "S\xC3\xA4ule 1");
  EXPECT_DOUBLE_EQ(bom[0].x, 1.5);
  auto error = [](const std::string& text) {
    try {
      imports::parse_survey_csv(text, "s.csv");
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
  EXPECT_DOUBLE_EQ(imports::parse_survey_csv("id,x,y\nL1, -2.5e1 ,3\n", "s.csv")[0].x, -25.0) << "spaces around";
}

TEST(AsBuilt, InstalledAsPlannedKeepsTheGuarantee) {
  const auto p = placed();
  // The installation list itself, filled in as surveyed (positions within a few mm).
  const auto survey =
      imports::parse_survey_csv(installation::installation_csv(installation::installation_list(p)), "list.csv");
  const auto r = imports::check_as_built(p, survey, 0.05);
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
  std::vector<imports::SurveyedMarker> survey;
  for (const auto& l : p.landmarks) survey.push_back({l.id, l.x + 0.01, l.y - 0.01});  // 1.4 cm: in place
  // One marker put up 6 m away from its place, one never installed, one extra that is not in the plan.
  survey[2].x += 6.0;
  const std::string missing = survey[5].id;
  survey.erase(survey.begin() + 5);
  survey.push_back({"STRAY", 1.0, 1.0});
  const auto r = imports::check_as_built(p, survey, 0.10);
  EXPECT_EQ(r.moved_count(), 1);
  EXPECT_TRUE(r.markers[2].moved);
  EXPECT_NEAR(r.markers[2].displacement, std::hypot(6.01, 0.01), 1e-9);
  EXPECT_FALSE(r.markers[0].moved);
  EXPECT_EQ(r.missing_count(), 1);
  EXPECT_FALSE(r.markers[5].surveyed);
  EXPECT_EQ(r.markers[5].id, missing);
  ASSERT_EQ(r.strays.size(), 1u);
  EXPECT_EQ(r.strays[0].id, "STRAY");
  EXPECT_EQ(r.strays[0].carries, "") << "it has no code";
  // The as-built project holds the surveyed positions, without the missing marker.
  EXPECT_EQ(r.as_built.landmarks.size(), p.landmarks.size() - 1);
  EXPECT_NEAR(r.as_built.landmarks[2].x, p.landmarks[2].x + 6.01, 1e-12);
  // The greedy placement keeps no spare marker: with one moved and one missing the guarantee is lost somewhere.
  EXPECT_FALSE(r.guarantee_holds());
  const auto j = imports::as_built_json(r);
  EXPECT_EQ(j["moved"], 1);
  EXPECT_EQ(j["as_built"]["holds"], false);
}

// Issue 17: the code on each marker is checked against the plan; rows without a planned id are matched by
// their code; a second marker with a planned code is a stray, and a code on two markers a duplicate.
TEST(AsBuilt, CodesSwappedWrongDuplicateAndStray) {
  const auto p = placed();
  const auto list = installation::installation_list(p, {installation::default_marker_family(p)});
  auto survey_of = [&]() {
    std::vector<imports::SurveyedMarker> s;
    int line = 2;
    for (const auto& r : list.rows) s.push_back({r.id, r.x, r.y, r.code, line++});
    return s;
  };
  auto as_planned = imports::check_as_built(p, survey_of(), 0.05);
  EXPECT_EQ(as_planned.code_problem_count(), 0);
  for (const auto& m : as_planned.markers) EXPECT_EQ(m.code, imports::CodeCheck::matches) << m.id;

  auto s = survey_of();
  std::swap(s[0].code, s[3].code);                                 // the crew swapped the prints of markers 1 and 4
  s[5].code = 999;                                                 // a print no marker of the plan has
  s[6].id.clear();                                                 // the crew wrote no id: the code finds the marker
  s.push_back({"", s[1].x + 5.0, s[1].y, list.rows[1].code, 99});  // a second marker with 2's code
  s.push_back({"X1", 1.0, 1.0, s[2].code, 100});                   // and another, named, with 3's code
  const auto r = imports::check_as_built(p, s, 0.05);
  auto marker = [&](const std::string& id) {
    return *std::find_if(r.markers.begin(), r.markers.end(), [&](const auto& m) { return m.id == id; });
  };
  EXPECT_EQ(marker(list.rows[0].id).code, imports::CodeCheck::swapped);
  EXPECT_EQ(marker(list.rows[3].id).code, imports::CodeCheck::swapped);
  EXPECT_EQ(marker(list.rows[5].id).code, imports::CodeCheck::wrong);
  EXPECT_EQ(r.code_problem_count(), 3);
  EXPECT_TRUE(marker(list.rows[6].id).by_code);
  EXPECT_EQ(marker(list.rows[6].id).code, imports::CodeCheck::matches);
  ASSERT_EQ(r.strays.size(), 2u);
  EXPECT_EQ(r.strays[0].carries, list.rows[1].id);
  EXPECT_EQ(r.strays[0].line, 99);
  EXPECT_EQ(r.strays[1].carries, list.rows[2].id);
  EXPECT_EQ(r.planned_code_strays(), 2);
  ASSERT_EQ(r.duplicate_codes.size(), 2u);
  EXPECT_EQ(r.duplicate_codes[0].second.size(), 2u);
  // Wrongly coded markers count as not installed.
  EXPECT_EQ(r.as_built.landmarks.size(), p.landmarks.size() - 3);
  const auto j = imports::as_built_json(r);
  EXPECT_EQ(j["code_problems"], 3);
  EXPECT_EQ(j["strays"][0]["carries_code_of"], list.rows[1].id);
}

// Where the as-built guarantee fails, the report names the place and the markers whose return mends it.
TEST(AsBuilt, SaysWhereTheGuaranteeFailsAndWhichMarkersCauseIt) {
  const auto p = placed();
  std::vector<imports::SurveyedMarker> survey;
  for (const auto& l : p.landmarks) survey.push_back({l.id, l.x, l.y});
  survey[2].x += 6.0;
  const auto r = imports::check_as_built(p, survey, 0.10);
  ASSERT_FALSE(r.guarantee_holds());
  ASSERT_FALSE(r.failures.empty());
  for (const auto& f : r.failures) {
    const auto& ta = r.as_built_analysis.trajectories[f.trajectory];
    EXPECT_EQ(f.t, ta.first_failure());
    EXPECT_EQ(f.at, Eigen::Vector2d(ta.trajectory.x[f.t].head<2>()));
    // Only one marker is off: it is the cause.
    EXPECT_EQ(f.causes, std::vector<std::string>{p.landmarks[2].id});
  }
}
