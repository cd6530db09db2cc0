// Issue 32 point 4: every concrete example of the LIF specification (1.0.0 section 10, 2.0 section 11)
// imports, or is refused with the specification's reason. The files are written here in the spec's
// shapes (the same nodes, edges, vehicle types and stations; our own numbers), each in its LIF 1.0 form
// and converted to the form of the LIF 2 draft (VDMA dev/V2's LIF.md: origins, vehicleTypeIds[] as
// "manufacturer.seriesName", maxSpeed). Plus what the draft adds: a type chosen by --vehicle-type,
// corridors, allowed deviations, and the limits on edges and control points.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/imports/lif_import.hpp"
#include "core/model/region.hpp"

namespace waymark {
namespace {

using imports::LayoutImportOptions;
using nlohmann::json;

struct N {
  const char* id;
  double x, y;
};
struct E {
  const char* id;
  const char* from;
  const char* to;
  std::vector<const char*> types = {"Vehicle_Type_1"};  // one vehicleTypeEdgeProperty each
  json extra = json::object();                          // merged into every property
};
struct S {
  const char* id;
  std::vector<const char*> nodes;
};

json layout(const char* id, const char* level, const std::vector<N>& nodes, const std::vector<E>& edges,
            const std::vector<S>& stations = {}) {
  json l = {{"layoutId", id}, {"layoutName", id}, {"layoutVersion", "1"}, {"layoutDescription", "example"}};
  if (level) l["layoutLevelId"] = level;
  l["nodes"] = json::array();
  for (const N& n : nodes)
    l["nodes"].push_back({{"nodeId", n.id},
                          {"mapId", "Map_Z-Level_1"},
                          {"nodePosition", {{"x", n.x}, {"y", n.y}}},
                          {"vehicleTypeNodeProperties", {{{"vehicleTypeId", "Vehicle_Type_1"}}}}});
  l["edges"] = json::array();
  for (const E& e : edges) {
    json props = json::array();
    for (const char* t : e.types) {
      json q = {{"vehicleTypeId", t},
                {"vehicleOrientation", 0.0},
                {"orientationType", "TANGENTIAL"},
                {"rotationAllowed", false}};
      q.update(e.extra);
      props.push_back(q);
    }
    l["edges"].push_back(
        {{"edgeId", e.id}, {"startNodeId", e.from}, {"endNodeId", e.to}, {"vehicleTypeEdgeProperties", props}});
  }
  if (!stations.empty()) {
    l["stations"] = json::array();
    for (const S& s : stations)
      l["stations"].push_back({{"stationId", s.id},
                               {"interactionNodeIds", s.nodes},
                               {"stationName", s.id},
                               {"stationHeight", "0.0"}});  // example 15 writes it as a string
  }
  return l;
}

json lif1(std::vector<json> layouts) {
  return {{"metaInformation",
           {{"projectIdentification", "LIF Example"},
            {"creator", "test"},
            {"exportTimestamp", "2026-12-22T10:00:00.00Z"},
            {"lifVersion", "1.0.0"}}},
          {"layouts", layouts}};
}

// The draft's form: each level its own origin (as its example 5 has it), vehicle types as vehicleTypeIds[]
// "Manufacturer_A.Series_N" (LIF.md's tables; its examples and schema write one vehicleTypeId).
json to_v2(const json& v1) {
  json origins = json::array();
  for (json l : v1["layouts"]) {
    const std::string level = l.value("layoutLevelId", "0");
    auto type_of = [](json& q) {
      const std::string t = q["vehicleTypeId"];
      q.erase("vehicleTypeId");
      q["vehicleTypeIds"] = {"Manufacturer_A.Series_" + t.substr(13)};
    };
    for (auto& n : l["nodes"])
      for (auto& q : n["vehicleTypeNodeProperties"]) type_of(q);
    for (auto& e : l["edges"])
      for (auto& q : e["vehicleTypeEdgeProperties"]) type_of(q);
    auto it = std::find_if(origins.begin(), origins.end(),
                           [&](const json& o) { return o["originId"] == "Origin_Level_" + level; });
    if (it == origins.end()) {
      origins.push_back({{"originId", "Origin_Level_" + level}, {"layouts", json::array()}});
      it = origins.end() - 1;
    }
    (*it)["layouts"].push_back(l);
  }
  return {{"metaInformation",
           {{"projectIdentification", "LIF Example"},
            {"creator", "test"},
            {"exportTimestamp", "2026-12-22T10:00:00.00Z"},
            {"lifVersion", "2.0.0"}}},
          {"origins", origins}};
}

// 1.0's "Vehicle_Type_2" is the draft's "Manufacturer_A.Series_2".
std::string type_in(const std::string& t, bool v2) { return v2 ? "Manufacturer_A.Series_" + t.substr(13) : t; }

std::string error_of(const json& j, const LayoutImportOptions& o = {}) {
  try {
    imports::read_lif(j, "example.json", o);
  } catch (const Error& e) {
    return e.what();
  }
  return "(imported)";
}

bool has_note(const imports::ImportedLayout& l, const std::string& part) {
  for (const auto& n : l.notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

std::vector<std::string> names(const imports::ImportedLayout& l) {
  std::vector<std::string> out;
  for (const auto& t : l.trajectories) out.push_back(t.name);
  return out;
}

const std::vector<N> line{{"N1", 0.0, 0.0}, {"N2", 11.0, 0.0}};
const std::vector<E> both_ways{{"N1-N2", "N1", "N2"}, {"N2-N1", "N2", "N1"}};

class Examples : public ::testing::TestWithParam<bool> {
 protected:
  bool v2() const { return GetParam(); }
  json in_form(const json& v1) const { return v2() ? to_v2(v1) : v1; }
  imports::ImportedLayout read(const json& v1, LayoutImportOptions o = {}) const {
    if (o.vehicle_type) o.vehicle_type = type_in(*o.vehicle_type, v2());
    return imports::read_lif(in_form(v1), "example.json", o);
  }
};

TEST_P(Examples, OneToFourEdgesBetweenTwoNodes) {
  // 1 forward edge; 2 bidirectional; 3 rotation on a node; 4 omnidirectional: one stretch of route.
  const auto forward = read(lif1({layout("Layout_Ground_Level", nullptr, line, {{"N1-N2", "N1", "N2"}})}));
  ASSERT_EQ(forward.trajectories.size(), 1u);
  EXPECT_EQ(forward.trajectories[0].name, "Layout_Ground_Level: N1 -> N2");
  EXPECT_DOUBLE_EQ(model::route_length(forward.trajectories[0]), 11.0);
  for (const json& extra :
       {json::object(), json{{"rotationAtStartNodeAllowed", "NONE"}, {"rotationAtEndNodeAllowed", "CCW"}},
        json{{"orientationType", "GLOBAL"}, {"vehicleOrientation", 1.5708}}}) {
    std::vector<E> edges = both_ways;
    for (auto& e : edges) e.extra = extra;
    const auto l = read(lif1({layout("Layout_Ground_Level", nullptr, line, edges)}));
    ASSERT_EQ(l.trajectories.size(), 1u) << extra;
    EXPECT_TRUE(has_note(l, "1 two-way edge")) << extra;
  }
}

TEST_P(Examples, FiveMultipleLayoutsAreLevelsChosenOneAtATime) {
  const json f = lif1(
      {layout("Layout_Ground_Level", "0", line, {{"N1-N2", "N1", "N2"}}),
       layout("Layout_Upper_Level", "1", {{"N101", 12.4, 3.4}, {"N102", 12.0, 3.4}}, {{"N101-N102", "N101", "N102"}})});
  EXPECT_EQ(error_of(in_form(f)),
            "example.json: /: the file holds the levels 0 (Layout_Ground_Level), 1 (Layout_Upper_Level): choose one "
            "with --level (every layout of a level is imported as one site), or a layout with --layout");
  EXPECT_EQ(names(read(f, {.level = "0"})), std::vector<std::string>{"Layout_Ground_Level: N1 -> N2"});
  EXPECT_EQ(names(read(f, {.level = "1"})), std::vector<std::string>{"Layout_Upper_Level: N101 -> N102"});
  EXPECT_EQ(read(f, {.layout_id = "Layout_Upper_Level"}).level, "1");
  EXPECT_NE(error_of(in_form(f), {.level = "7"}).find("no layout of level \"7\"; the file's levels: 0, 1"),
            std::string::npos);
}

TEST_P(Examples, SixSevenNineThirteenStationsBecomeZones) {
  // 6: one interaction node.
  auto l = read(lif1({layout("L", nullptr, line, both_ways, {{"S01", {"N2"}}})}));
  ASSERT_EQ(l.zones.size(), 1u);
  EXPECT_NEAR(l.zones[0].polygon[0].x(), 10.5, 1e-12);  // a 1 m square around N2
  // 7: two interaction nodes, and a junction N3 with two loops through it.
  const std::vector<N> seven{{"N1", 0, 5}, {"N2", 10, 5}, {"N3", 5, 0}, {"N11", 2, 5}, {"N21", 8, 5}};
  l = read(lif1({layout("L", nullptr, seven,
                        {{"N11-N1", "N11", "N1"},
                         {"N3-N11", "N3", "N11"},
                         {"N1-N3", "N1", "N3"},
                         {"N3-N21", "N3", "N21"},
                         {"N21-N2", "N21", "N2"},
                         {"N2-N3", "N2", "N3"}},
                        {{"S01", {"N1", "N2"}}})}));
  ASSERT_EQ(l.trajectories.size(), 2u);
  EXPECT_TRUE(l.trajectories[0].closed && l.trajectories[1].closed);
  ASSERT_EQ(l.zones.size(), 1u);
  EXPECT_NEAR(0.5 * (l.zones[0].polygon[0] + l.zones[0].polygon[2]).x(), 5.0, 1e-12);  // between N1 and N2
  // 9: a rotation station on the way.
  l = read(lif1({layout("L", nullptr, {{"N1", 0, 0}, {"N11", 3, 0}, {"N21", 6, 0}, {"N2", 9, 0}},
                        {{"N1-N11", "N1", "N11"}, {"N11-N21", "N11", "N21"}, {"N21-N2", "N21", "N2"}},
                        {{"S01", {"N11", "N21"}}})}));
  EXPECT_EQ(names(l), std::vector<std::string>{"L: N1 -> N2"});
  EXPECT_EQ(l.zones.size(), 1u);
  // 13: a charger.
  l = read(lif1({layout("L", nullptr, {{"N_CHARGER", 0, 0}, {"N1", 4, 0}},
                        {{"N_CHARGER-N1", "N_CHARGER", "N1"}, {"N1-N_CHARGER", "N1", "N_CHARGER"}},
                        {{"N_CHARGER", {"N_CHARGER"}}})}));
  EXPECT_EQ(l.trajectories.size(), 1u);
  EXPECT_EQ(l.zones.size(), 1u);
}

TEST_P(Examples, EightTenNineteenRestrictedTypesNeedAChoice) {
  // 8: two types on separate edges, one station reached by both.
  const json eight = lif1({layout("L", nullptr, {{"N1", 0, 0}, {"N2", 5, 0}, {"N3", 5, 2}, {"N4", 0, 2}},
                                  {{"N1-N2", "N1", "N2"},
                                   {"N2-N1", "N2", "N1"},
                                   {"N4-N3", "N4", "N3", {"Vehicle_Type_2"}},
                                   {"N3-N4", "N3", "N4", {"Vehicle_Type_2"}}},
                                  {{"S01", {"N2", "N3"}}})});
  EXPECT_NE(error_of(in_form(eight))
                .find("the edges name the vehicle types " + type_in("Vehicle_Type_1", v2()) + ", " +
                      type_in("Vehicle_Type_2", v2()) + ": choose one with --vehicle-type"),
            std::string::npos);
  auto l = read(eight, {.vehicle_type = "Vehicle_Type_1"});
  EXPECT_EQ(names(l), std::vector<std::string>{"L: N1 -> N2"});
  EXPECT_TRUE(has_note(l, "2 edges for other vehicle types left out"));
  // 10: three stations' nodes, one edge pair shared by two types.
  const json ten = lif1(
      {layout("L", nullptr, {{"N1", 0, 0}, {"NSL", 0, 3}, {"N2", 3, 0}, {"NSB", 3, 3}, {"N3", 6, 0}, {"NSR", 6, 3}},
              {{"N1-NSL", "N1", "NSL"},
               {"NSL-N1", "NSL", "N1"},
               {"N2-NSB", "N2", "NSB"},
               {"NSB-N2", "NSB", "N2"},
               {"N3-NSR", "N3", "NSR", {"Vehicle_Type_2", "Vehicle_Type_3"}},
               {"NSR-N3", "NSR", "N3", {"Vehicle_Type_2", "Vehicle_Type_3"}}},
              {{"NS", {"NSL", "NSB", "NSR"}}})});
  EXPECT_EQ(read(ten, {.vehicle_type = "Vehicle_Type_1"}).trajectories.size(), 2u);
  EXPECT_EQ(names(read(ten, {.vehicle_type = "Vehicle_Type_3"})), std::vector<std::string>{"L: N3 -> NSR"});
  // 19: one edge, two types with their own orientation (and speed).
  const json nineteen =
      lif1({layout("L", nullptr, line, {{"N1-N2", "N1", "N2", {"Vehicle_Type_1", "Vehicle_Type_2"}}})});
  EXPECT_NE(error_of(in_form(nineteen)).find("choose one with --vehicle-type"), std::string::npos);
  EXPECT_EQ(read(nineteen, {.vehicle_type = "Vehicle_Type_2"}).trajectories.size(), 1u);
}

TEST_P(Examples, ElevenTwelveSixteenRepeatedEdgesAreTakenOnce) {
  // 11: a line of two-way edges with load restrictions: one route through the pass-through nodes.
  std::vector<E> eleven;
  const std::vector<N> five{{"N0", 0, 0}, {"N1", 2, 0}, {"N2", 4, 0}, {"N3", 6, 0}, {"N4", 8, 0}};
  for (int i = 0; i < 4; ++i) {
    const json load = {{"loadRestriction", {{"unloaded", i % 2 == 0}, {"loaded", true}}}};
    eleven.push_back({"", five[i].id, five[i + 1].id, {"Vehicle_Type_1"}, load});  // ids given below
    eleven.push_back({"", five[i + 1].id, five[i].id, {"Vehicle_Type_1"}, load});
  }
  json f = lif1({layout("L", nullptr, five, eleven)});
  for (size_t i = 0; i < f["layouts"][0]["edges"].size(); ++i)
    f["layouts"][0]["edges"][i]["edgeId"] = "E" + std::to_string(i);
  auto l = read(f);
  EXPECT_EQ(names(l), std::vector<std::string>{"L: N0 -> N4"});
  // 12: two edges N1 -> N0 for different load states: the same path, driven once.
  l = read(
      lif1({layout("L", nullptr, {{"N0", 0, 0}, {"N1", 5, 0}, {"N2", 5, 3}},
                   {{"N0-N1", "N0", "N1"},
                    {"N1-N0-unloaded", "N1", "N0", {"Vehicle_Type_1"}, {{"loadRestriction", {{"loaded", false}}}}},
                    {"N1-N0-loaded", "N1", "N0", {"Vehicle_Type_1"}, {{"loadRestriction", {{"unloaded", false}}}}}})}));
  EXPECT_EQ(l.trajectories.size(), 1u);
  EXPECT_TRUE(has_note(l, "2 two-way edges"));
  // 16: a rack reached by three nodes; the spec's edge "NB-N2" starts at NA, so NA -> N2 is there twice.
  l = read(lif1({layout("L", nullptr, {{"N2", 0, 0}, {"NA", 0, 1}, {"NB", 1, 1}, {"NC", 1, 0}},
                        {{"NA-N2", "NA", "N2"},
                         {"N2-NA", "N2", "NA"},
                         {"NB-N2", "NA", "N2"},
                         {"N2-NB", "N2", "NB"},
                         {"NC-N2", "NC", "N2"},
                         {"N2-NC", "N2", "NC"}},
                        {{"S01_Level_A", {"NA"}}, {"S01_Level_B", {"NB"}}, {"S01_Level_C", {"NC"}}})}));
  EXPECT_TRUE(has_note(l, "1 edge along the same path as another between the same nodes taken once"));
  EXPECT_EQ(l.zones.size(), 3u);
  EXPECT_GE(l.trajectories.size(), 2u);
}

TEST_P(Examples, FifteenThreeStationsOnOneNode) {
  const auto l =
      read(lif1({layout("L", nullptr, {{"N1", 7.2, 0}, {"N2", 9.2, 0}}, {{"N1-N2", "N1", "N2"}, {"N2-N1", "N2", "N1"}},
                        {{"S01_Level_A", {"N2"}}, {"S01_Level_B", {"N2"}}, {"S01_Level_C", {"N2"}}})}));
  ASSERT_EQ(l.zones.size(), 3u);
  EXPECT_EQ(l.zones[0].polygon, l.zones[2].polygon);
  EXPECT_NE(l.zones[0].name, l.zones[2].name);
}

TEST_P(Examples, FourteenATransitionBetweenLevelsIsLeftOut) {
  const json f =
      lif1({layout("Layout_Ground_Level", "0", line, {{"N1-N2", "N1", "N2"}, {"N2-N102", "N2", "N102"}}),
            layout("Layout_Upper_Level", "1", {{"N102", 12.4, 3.4}, {"N101", 12.0, 3.4}},
                   {{"N102-N101", "N102", "N101"}, {"N101-N102", "N101", "N102"}, {"N102-N2", "N102", "N2"}})});
  const auto ground = read(f, {.level = "0"});
  EXPECT_EQ(names(ground), std::vector<std::string>{"Layout_Ground_Level: N1 -> N2"});
  EXPECT_TRUE(has_note(ground,
                       "1 transition to another level left out (edge N2-N102 to node N102 of layout "
                       "Layout_Upper_Level (level 1))"));
  const auto upper = read(f, {.level = "1"});
  EXPECT_EQ(upper.trajectories.size(), 1u);
  EXPECT_TRUE(has_note(upper, "edge N102-N2 to node N2 of layout Layout_Ground_Level (level 0)"));
}

TEST_P(Examples, SeventeenTrajectoriesAreFollowed) {
  const json curve = {
      {"trajectory",
       {{"degree", 2},
        {"knotVector", {0, 0, 0, 0.5, 1, 1, 1}},
        {"controlPoints",
         {{{"x", 0}, {"y", 0}}, {{"x", 0}, {"y", 1.8}}, {{"x", 3.6}, {"y", 1.8}}, {{"x", 3.6}, {"y", 0}}}}}}};
  json back = curve;
  auto& cp = back["trajectory"]["controlPoints"];
  std::reverse(cp.begin(), cp.end());
  const auto l = read(lif1(
      {layout("L", nullptr, {{"N1", 0, 0}, {"N2", 3.6, 0}},
              {{"N1-N2", "N1", "N2", {"Vehicle_Type_1"}, curve}, {"N2-N1", "N2", "N1", {"Vehicle_Type_1"}, back}})}));
  ASSERT_EQ(l.trajectories.size(), 1u);  // the reverse curve is the same path
  EXPECT_GT(model::route_length(l.trajectories[0]), 3.6 + 2.0);
}

TEST_P(Examples, EighteenActionsAreReadAsRoutes) {
  std::vector<E> edges = both_ways;
  edges[0].extra = {{"actions", {{{"actionType", "manufacturer_beep"}, {"blockingType", "NONE"}}}}};
  EXPECT_EQ(read(lif1({layout("L", nullptr, line, edges)})).trajectories.size(), 1u);
}

TEST_P(Examples, LayoutsOfOneLevelAreOneSite) {
  // Two layouts of level 0 (one hall in two parts) joined by an edge between them: one route through.
  const json f =
      lif1({layout("West", "0", {{"W1", 0, 0}, {"W2", 10, 0}}, {{"W1-W2", "W1", "W2"}, {"W2-E1", "W2", "E1"}}),
            layout("East", "0", {{"E1", 20, 0}, {"E2", 30, 0}}, {{"E1-E2", "E1", "E2"}})});
  const auto l = read(f);
  EXPECT_EQ(l.layout_id, "West + East");
  EXPECT_EQ(names(l), std::vector<std::string>{"West: W1 -> E2"});
  EXPECT_DOUBLE_EQ(model::route_length(l.trajectories[0]), 30.0);
  EXPECT_TRUE(has_note(l, "level 0: 2 layouts imported as one site (West + East)"));
}

INSTANTIATE_TEST_SUITE_P(Lif, Examples, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "v2_0" : "v1_0"; });

// --- what LIF 2.0 adds ----------------------------------------------------------------------------

json two_series() {
  json f = to_v2(lif1({layout("L", nullptr, line, {{"N1-N2", "N1", "N2", {"Vehicle_Type_1", "Vehicle_Type_2"}}})}));
  auto& props = f["origins"][0]["layouts"][0]["edges"][0]["vehicleTypeEdgeProperties"];
  props[0]["maxSpeed"] = 1.5;
  props[1]["maxSpeed"] = 0.4;
  return f;
}

TEST(Lif2, TheSeriesChosenGivesItsOwnSpeed) {
  for (const char* asked : {"Manufacturer_A.Series_2", "Series_2"}) {
    const auto l = imports::read_lif(two_series(), "x.json", {.vehicle_type = asked});
    EXPECT_EQ(l.vehicle_type, "Manufacturer_A.Series_2");
    ASSERT_EQ(l.trajectories.size(), 1u);
    EXPECT_DOUBLE_EQ(*l.trajectories[0].cruise_speed, 0.4) << asked;
  }
  EXPECT_DOUBLE_EQ(
      *imports::read_lif(two_series(), "x.json", {.vehicle_type = "Series_1"}).trajectories[0].cruise_speed, 1.5);
  // One property may list several types; a series of two manufacturers must be named in full.
  json f = two_series();
  f["origins"][0]["layouts"][0]["edges"][0]["vehicleTypeEdgeProperties"][1]["vehicleTypeIds"][0] =
      "Manufacturer_B.Series_1";
  EXPECT_NE(error_of(f, {.vehicle_type = "Series_1"})
                .find("--vehicle-type \"Series_1\" names several types: Manufacturer_A.Series_1, "
                      "Manufacturer_B.Series_1 (give the whole vehicleTypeId)"),
            std::string::npos);
  EXPECT_NE(error_of(f, {.vehicle_type = "Series_9"}).find("no edge has properties for vehicle type \"Series_9\""),
            std::string::npos);
}

json with_corridor(const json& corridor) {
  json f = to_v2(lif1({layout("L", nullptr, line, both_ways)}));
  for (auto& e : f["origins"][0]["layouts"][0]["edges"]) e["vehicleTypeEdgeProperties"][0]["corridor"] = corridor;
  return f;
}

TEST(Lif2, CorridorsSetTheRoutesDMax) {
  // For the kinematic centre (the default), the narrower side is what the centre may deviate.
  auto l = imports::read_lif(with_corridor({{"maximumLeftWidth", 0.6}, {"maximumRightWidth", 0.4}}), "x.json");
  ASSERT_EQ(l.corridors.size(), 1u);
  EXPECT_DOUBLE_EQ(l.corridors[0].d_max, 0.4);
  EXPECT_EQ(l.corridors[0].name, "corridor N1-N2");
  // The zone holds the whole route, and its width is the corridor's.
  for (double x = 0.0; x <= 11.0; x += 0.5) EXPECT_DOUBLE_EQ(model::d_max_at({x, 0.0}, l.corridors, 9.0), 0.4) << x;
  EXPECT_DOUBLE_EQ(model::d_max_at({5.0, 0.55}, l.corridors, 9.0), 0.4);
  EXPECT_DOUBLE_EQ(model::d_max_at({5.0, -0.45}, l.corridors, 9.0), 9.0);
  // For the contour: half the free width the robot leaves (narrower side less half its width).
  const json contour = {{"maximumLeftWidth", 0.6}, {"maximumRightWidth", 0.6}, {"corridorReferencePoint", "CONTOUR"}};
  l = imports::read_lif(with_corridor(contour), "x.json", {.vehicle_width = 0.8});
  ASSERT_EQ(l.corridors.size(), 1u);
  EXPECT_NEAR(l.corridors[0].d_max, 0.2, 1e-12);
  // Without the width, nothing is guessed.
  l = imports::read_lif(with_corridor(contour), "x.json");
  EXPECT_TRUE(l.corridors.empty());
  EXPECT_TRUE(has_note(l,
                       "1 edge has a corridor for the robot's contour: its d_max needs the robot's width "
                       "(--vehicle-width)"));
  EXPECT_NE(error_of(with_corridor(contour), {.vehicle_width = 1.2}).find("leaves a 1.2 m wide robot no room"),
            std::string::npos);
  // A side of no width leaves the centre nothing (found by fuzz_lif_layout: a zone of d_max 0).
  EXPECT_NE(error_of(with_corridor({{"maximumLeftWidth", 0.6}, {"maximumRightWidth", 0}}))
                .find("for the robot's kinematic centre) leaves the robot no room to deviate"),
            std::string::npos);
  EXPECT_NE(error_of(with_corridor(
                         {{"maximumLeftWidth", 0.6}, {"maximumRightWidth", 0.6}, {"corridorReferencePoint", "CENTRE"}}))
                .find("corridorReferencePoint: expected KINEMATIC_CENTER or CONTOUR"),
            std::string::npos);
}

TEST(Lif2, AnEdgeMayNotStartOnAnotherLevel) {
  json f = lif1(
      {layout("A", "0", line, {{"N1-N2", "N1", "N2"}, {"N9-N1", "N9", "N1"}}), layout("B", "1", {{"N9", 3, 3}}, {})});
  EXPECT_NE(error_of(f, {.level = "0"})
                .find("/layouts/0/edges/1/startNodeId: edge \"N9-N1\" starts at node \"N9\" of layout \"B\" (another "
                      "level): LIF starts an edge in its own layout"),
            std::string::npos);
}

}  // namespace
}  // namespace waymark
