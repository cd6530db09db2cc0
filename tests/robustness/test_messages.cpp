// Issue 34 point 6: every message names the file and the place, and states the real cause.
#include <gtest/gtest.h>

#include <fstream>

#include "core/base/error.hpp"
#include "core/formation/formation_json.hpp"
#include "core/imports/asbuilt.hpp"
#include "core/imports/lif_import.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;
using nlohmann::json;

namespace {

const std::string source = WAYMARK_SOURCE_DIR;

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

json example(const std::string& name) {
  std::ifstream in(source + "/projects/" + name);
  return json::parse(in);
}

}  // namespace

TEST(Messages, AHugeDminIsRefusedWhereItIsWritten) {
  json j = example("formation-n4.json");
  j["formation"]["d_min"] = 1e300;
  EXPECT_EQ(error_of([&] { project::from_json(j, "team.json"); }),
            "team.json: /formation/d_min: d_min must be at most 1000 m (the closest two robots may come)");
}

TEST(Messages, ASurveyedTwiceMarkerNamesTheSurveyAndItsLines) {
  const auto plan = project::from_json(example("t1-figure-eight-range.json"), "t1.json").project;
  const std::string id = plan.landmarks.at(0).id;
  const auto survey = imports::parse_survey_csv("id,x,y\n" + id + ",1,1\n" + id + ",1.1,1\n", "crew.csv");
  EXPECT_EQ(error_of([&] { imports::check_as_built(plan, survey); }),
            "crew.csv: lines 2 and 3: marker " + id +
                " surveyed twice; each marker is surveyed once: delete or correct one of the rows");
}

TEST(Messages, ALayoutWhoseRoutesHaveNoLengthNamesItsPlace) {
  std::ifstream in(source + "/projects/layouts/example-hall.lif.json");
  json lif = json::parse(in);
  for (auto& n : lif["layouts"][0]["nodes"]) n["nodePosition"]["x"] = 1.0, n["nodePosition"]["y"] = 1.0;
  for (auto& e : lif["layouts"][0]["edges"])
    for (auto& v : e["vehicleTypeEdgeProperties"]) v.erase("trajectory");
  auto layout = imports::read_lif(lif, "hall.lif.json");
  auto p = project::from_json(example("t1-figure-eight-range.json"), "t1.json").project;
  const std::string m = error_of([&] { imports::apply_layout(p, layout); });
  EXPECT_EQ(m.rfind("hall.lif.json: /layouts/0: layout \"", 0), 0u) << m;
  EXPECT_NE(m.find("every route's nodes coincide"), std::string::npos) << m;
}
