// Issue 46 point 1: layouts written to the LIF 2 draft (VDMA's dev/V2 LIF.md), checked first by a JSON
// schema of the draft with python3-jsonschema (tests/readers/lif2_draft.schema.json says why it is not the
// draft's own file), then imported by `waymark import-layout` as a user would.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_run.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;
using nlohmann::json;
using test_cli::python;
using test_cli::run_waymark;
using test_cli::scratch;
using test_cli::shell;

namespace {

const std::string schema = std::string(WAYMARK_SOURCE_DIR) + "/tests/readers/lif2_draft.schema.json";

// A 20 m x 10 m loop for two vehicle types, in the draft's shape: origins, vehicleTypeIds[], maxSpeed,
// corridor, allowedDeviationXY on a node and on an edge. `tug_first` swaps the order of the properties.
json draft_loop(bool tug_first) {
  const std::vector<std::pair<const char*, Eigen::Vector2d>> nodes = {
      {"N1", {5, 5}}, {"N2", {25, 5}}, {"N3", {25, 15}}, {"N4", {5, 15}}};
  json ns = json::array(), es = json::array();
  for (size_t i = 0; i < nodes.size(); ++i) {
    json n = {{"nodeId", nodes[i].first},
              {"nodePosition", {{"x", nodes[i].second.x()}, {"y", nodes[i].second.y()}}},
              {"vehicleTypeNodeProperties", {{{"vehicleTypeIds", {"acme.amr1", "acme.tug2"}}}}}};
    if (i == 0) n["vehicleTypeNodeProperties"][0]["allowedDeviationXY"] = {{"a", 0.3}, {"b", 0.12}, {"theta", 0.0}};
    ns.push_back(n);
    const std::string from = nodes[i].first, to = nodes[(i + 1) % nodes.size()].first;
    json amr = {{"vehicleTypeIds", {"acme.amr1"}},
                {"maxSpeed", 1.0},
                {"corridor", {{"maximumLeftWidth", 0.6}, {"maximumRightWidth", 0.6}, {"corridorReferencePoint", "KINEMATIC_CENTER"}}}};
    json tug = {{"vehicleTypeIds", {"acme.tug2"}}, {"maxSpeed", 0.8}};
    if (i == 2) tug["allowedDeviationXY"] = {{"a", 0.2}, {"b", 0.2}, {"theta", 0.0}};
    es.push_back({{"edgeId", from + "-" + to},
                  {"startNodeId", from},
                  {"endNodeId", to},
                  {"vehicleTypeEdgeProperties", tug_first ? json::array({tug, amr}) : json::array({amr, tug})}});
  }
  return {{"metaInformation",
           {{"projectIdentification", "draft loop"},
            {"creator", "waymark tests"},
            {"exportTimestamp", "2026-12-25T10:00:00.00Z"},
            {"lifVersion", "2.0.0"}}},
          {"origins",
           {{{"originId", "site"},
             {"layouts", {{{"layoutId", "hall"}, {"layoutVersion", "1"}, {"nodes", ns}, {"edges", es}}}}}}}};
}

// The draft's own example 11.1 (one forward edge), as LIF.md prints it: layouts at the top, vehicleTypeId.
json draft_example_11_1() {
  json node = {{"mapId", "Map_Z-Level_1"}, {"vehicleTypeNodeProperties", {{{"vehicleTypeId", "Vehicle_Type_1"}}}}};
  json n1 = node, n2 = node;
  n1["nodeId"] = "N1", n1["nodePosition"] = {{"x", 0.0}, {"y", 0.0}};
  n2["nodeId"] = "N2", n2["nodePosition"] = {{"x", 11.0}, {"y", 0.0}};
  return {{"metaInformation",
           {{"projectIdentification", "LIF Example 01"},
            {"creator", "VDMA"},
            {"exportTimestamp", "2023-09-28T10:00:00.00Z"},
            {"lifVersion", "0.11.0"}}},
          {"layouts",
           {{{"layoutId", "Layout_Ground_Level"},
             {"layoutName", "Name of Layout Ground Level"},
             {"layoutVersion", "1"},
             {"layoutDescription", "Ground level of Customer"},
             {"nodes", {n1, n2}},
             {"edges",
              {{{"edgeId", "N1-N2"},
                {"startNodeId", "N1"},
                {"endNodeId", "N2"},
                {"vehicleTypeEdgeProperties",
                 {{{"vehicleTypeId", "Vehicle_Type_1"},
                   {"vehicleOrientations", {0.0}},
                   {"orientationType", "TANGENTIAL"},
                   {"reachOrientationBeforeEntering", true}}}}}}}}}}};
}

// python3-jsonschema's verdict: "valid", or the first error's message.
std::string validate(const std::string& file) {
  const auto [rc, out] = shell(python + " -c \"import json, sys, jsonschema; s = json.load(open(sys.argv[1])); "
                                        "e = next(jsonschema.Draft7Validator(s).iter_errors(json.load(open(sys.argv[2]))), None); "
                                        "print('valid' if e is None else e.message)\" " +
                               schema + " " + file);
  return rc == 0 ? out.substr(0, out.find('\n')) : "python failed: " + out;
}

std::string write(const json& j, const std::string& name) {
  const auto f = scratch(name);
  std::ofstream(f) << j.dump(2);
  return f.string();
}

}  // namespace

TEST(LifDraft, FilesWrittenToTheDraftValidateAndImport) {
  if (shell(python + " -c 'import jsonschema'").first != 0) {
    ADD_FAILURE() << "python3-jsonschema is not installed (packaging/setup.sh test installs it)";
    return;
  }
  const std::string t1 = test_cli::example("t1-figure-eight-range.json");
  for (const bool tug_first : {false, true}) {
    const std::string lif = write(draft_loop(tug_first), "loop.lif.json");
    ASSERT_EQ(validate(lif), "valid");
    const auto out = scratch("loop.json");
    // Two vehicle types and none chosen: refused, listing them.
    auto r = run_waymark("import-layout " + t1 + " " + lif + " -o " + out.string());
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("the edges name the vehicle types acme.amr1, acme.tug2: choose one with --vehicle-type"),
              std::string::npos)
        << r.err;
    for (const auto& [type, speed] : {std::pair{"acme.amr1", 1.0}, std::pair{"acme.tug2", 0.8}}) {
      r = run_waymark("import-layout " + t1 + " " + lif + " --vehicle-type " + type + " -o " + out.string());
      ASSERT_EQ(r.rc, 0) << r.err;
      const auto p = project::load_project(out).project;
      ASSERT_EQ(p.trajectories.size(), 1u);
      EXPECT_DOUBLE_EQ(*p.trajectories[0].cruise_speed, speed) << type << (tug_first ? ", tug first" : "");
      auto zone = [&](const std::string& name) {
        for (const auto& z : p.regions)
          if (z.name == name) return z.d_max;
        return -1.0;
      };
      EXPECT_DOUBLE_EQ(zone("allowed deviation N1"), 0.12) << type;
      if (std::string(type) == "acme.amr1") {
        EXPECT_DOUBLE_EQ(zone("corridor N1-N2 .. N4-N1"), 0.6);
        EXPECT_DOUBLE_EQ(zone("allowed deviation N3-N4"), -1.0) << "the tug's deviation is not the AMR's";
      } else {
        EXPECT_DOUBLE_EQ(zone("allowed deviation N3-N4"), 0.2);
      }
    }
  }
  // The draft's own example 11.1 validates and imports: one route of 11 m.
  const std::string example = write(draft_example_11_1(), "example-11-1.lif.json");
  ASSERT_EQ(validate(example), "valid");
  const auto out = scratch("example.json");
  const auto r = run_waymark("import-layout " + t1 + " " + example + " -o " + out.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto p = project::load_project(out).project;
  ASSERT_EQ(p.trajectories.size(), 1u);
  EXPECT_NEAR(model::route_length(p.trajectories[0]), 11.0, 1e-9);
  // The names no LIF document uses: the schema refuses them, and so does the import, naming the draft's.
  std::string text = draft_loop(false).dump();
  for (size_t at; (at = text.find("\"maxSpeed\"")) != std::string::npos;) text.replace(at, 10, "\"maximumSpeed\"");
  const std::string old = write(json::parse(text), "old.lif.json");
  EXPECT_NE(validate(old), "valid");
  const auto bad = run_waymark("import-layout " + t1 + " " + old + " --vehicle-type acme.amr1 -o " + out.string());
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.err.find("\"maximumSpeed\" is no LIF name (earlier Waymark versions read it); the LIF 2 draft writes "
                         "\"maxSpeed\""),
            std::string::npos)
      << bad.err;
}
