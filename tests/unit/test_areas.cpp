// Free-navigation areas (docs/model.md, Free navigation): the lane lattice recomputed by hand, the file's
// section and its errors, the entry covariance, placement over an area, and starts below the entry covariance.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "core/base/error.hpp"
#include "core/estimation/analysis.hpp"
#include "core/estimation/coverage.hpp"
#include "core/estimation/lanes.hpp"
#include "core/jobs/verdict.hpp"
#include "core/model/area.hpp"
#include "core/model/missions.hpp"
#include "core/placement/placement.hpp"
#include "core/project/project_file.hpp"
#include "support/load_error.hpp"

using namespace waymark;
using nlohmann::json;

namespace {

model::Area rect_area(double w, double h, int headings = 4) {
  model::Area a;
  a.name = "floor";
  a.outline = model::rectangle(0, 0, w, h);
  a.headings = headings;
  return a;
}

json area_project() {
  return json::parse(R"({"format": "waymark-project", "version": 2, "name": "a", "bounds": [0, 0, 10, 6],
    "areas": [{"name": "floor", "outline": [[0, 0], [10, 0], [10, 6], [0, 6]], "lane_spacing": 1.0, "headings": 4}]})");
}

std::string error_of(const json& j) { return test_support::load_error(j); }

}  // namespace

TEST(LaneLattice, RectangleGivesTheLinesOfTheSpacingInsideTheClearance) {
  const auto lanes = model::lane_lattice(rect_area(10, 6), {}, 0.3);
  // Heading 0 and 180: y = 1..5; heading 90 and 270: x = 1..9; each from 0.3 m off one wall to 0.3 m off the other.
  ASSERT_EQ(lanes.size(), 2u * 5 + 2u * 9);
  int seen[4] = {0, 0, 0, 0};
  for (const auto& l : lanes) {
    ++seen[l.heading_index];
    const Eigen::Vector2d d(std::cos(l.heading_deg * M_PI / 180), std::sin(l.heading_deg * M_PI / 180));
    EXPECT_NEAR((l.b - l.a).normalized().dot(d), 1.0, 1e-12) << "driven along its heading";
    EXPECT_NEAR(l.length(), l.heading_index % 2 == 0 ? 9.4 : 5.4, 1e-9);
    const Eigen::Vector2d n(-d.y(), d.x());
    EXPECT_NEAR(n.dot(l.a), l.k * 1.0, 1e-9) << "on the line n . p = k spacing";
  }
  EXPECT_EQ(seen[0], 5);
  EXPECT_EQ(seen[1], 9);
  EXPECT_EQ(seen[2], 5);
  EXPECT_EQ(seen[3], 9);
}

// Turns (docs/model.md, Free navigation, Turns): on a 10 x 6 floor with 4 headings the turn lines are y = 3 and
// x = 3, 6, 9 (every third line); each crossing has 8 turns, each from the cut before it to the cut after it.
TEST(LaneLattice, TurnsRunBetweenTheCutsAroundEachCrossingOfTurnLines) {
  const model::Area a = rect_area(10, 6);
  EXPECT_EQ(model::turn_line_every(a), 3);
  model::Area fine = a;
  fine.headings = 72;  // 36 lines through a point: every 27th line turns, as many turns per square metre as 8 give
  EXPECT_EQ(model::turn_line_every(fine), 27);
  const auto lattice = model::lattice_with_turns(a, {}, 0.3);
  ASSERT_EQ(lattice.lanes.size(), 28u + 4u) << "y = 3, both senses, cut into three pieces";
  ASSERT_EQ(lattice.turns.size(), 3u * 8u);
  // y = 3 heading 0 from x 0.3 to 9.7, its crossings at x 3, 6, 9: cuts at 0.3, 4.5, 7.5, 9.7.
  std::vector<double> cuts;
  for (const auto& l : lattice.lanes)
    if (l.heading_index == 0 && l.k == 3) cuts.push_back(l.a.x()), cuts.push_back(l.b.x());
  ASSERT_EQ(cuts.size(), 6u);
  const double want[6] = {0.3, 4.5, 4.5, 7.5, 7.5, 9.7};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(cuts[i], want[i], 1e-9);
  const auto& first = lattice.turns.front();  // leaving heading 0 at x = 3, onto heading 90
  EXPECT_EQ(first.from_heading, 0);
  EXPECT_EQ(first.to_heading, 1);
  EXPECT_NEAR((first.a - model::Point(0.3, 3)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((first.c - model::Point(3, 3)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((first.b - model::Point(3, 5.7)).norm(), 0.0, 1e-9) << "x = 3 has one crossing: its end is the cut";
  // Every turn leaves from where a piece of its first heading starts and ends where one of its second ends, so a
  // chain of pieces can always go on from where a turn ends.
  auto near_any = [&](const model::Point& p, int heading, bool start) {
    for (const auto& l : lattice.lanes)
      if (l.heading_index == heading && ((start ? l.a : l.b) - p).norm() < 1e-9) return true;
    return false;
  };
  for (const auto& t : lattice.turns) {
    EXPECT_NE(t.from_heading % 2, t.to_heading % 2) << "a turn changes lines";
    EXPECT_TRUE(near_any(t.a, t.from_heading, true));
    EXPECT_TRUE(near_any(t.b, t.to_heading, false));
    EXPECT_TRUE(near_any(t.b, t.to_heading, true) || std::abs(t.b.x() - 0.3) < 1e-9 || std::abs(t.b.x() - 9.7) < 1e-9 ||
                std::abs(t.b.y() - 0.3) < 1e-9 || std::abs(t.b.y() - 5.7) < 1e-9)
        << "a turn ends where the next piece starts, or at the lane's end";
  }
}

TEST(LaneLattice, RackAndHoleCutTheLanesWithTheRobotsClearance) {
  model::Area a = rect_area(20, 4, 2);
  a.holes = {model::rectangle(15, 0.5, 16, 1.5)};
  model::Occluder rack;
  rack.points = model::rectangle(8, 1, 12, 3);
  rack.closed = rack.solid = true;
  const auto obstacles = model::obstacles_of({rack});
  const auto lanes = model::lane_lattice(a, obstacles, 0.3);
  // Heading 0: y = 1, 2, 3. The rack (and its 0.3 m) cuts x in (7.7, 12.3) on all three; the hole cuts y = 1
  // in (14.7, 16.3).
  std::vector<std::pair<double, double>> y1, y2;
  for (const auto& l : lanes)
    if (l.heading_index == 0 && l.k == 1)
      y1.emplace_back(l.a.x(), l.b.x());
    else if (l.heading_index == 0 && l.k == 2)
      y2.emplace_back(l.a.x(), l.b.x());
  ASSERT_EQ(y1.size(), 3u);
  EXPECT_NEAR(y1[0].first, 0.3, 1e-9);
  EXPECT_NEAR(y1[0].second, 7.7, 1e-9);
  EXPECT_NEAR(y1[1].first, 12.3, 1e-9);
  EXPECT_NEAR(y1[1].second, 14.7, 1e-9);
  EXPECT_NEAR(y1[2].first, 16.3, 1e-9);
  EXPECT_NEAR(y1[2].second, 19.7, 1e-9);
  ASSERT_EQ(y2.size(), 2u);
  EXPECT_NEAR(y2[0].second, 7.7, 1e-9);
  EXPECT_NEAR(y2[1].first, 12.3, 1e-9);
  EXPECT_TRUE(model::drivable(a, obstacles, 0.3, {5, 2}));
  EXPECT_FALSE(model::drivable(a, obstacles, 0.3, {10, 2})) << "inside the rack";
  EXPECT_FALSE(model::drivable(a, obstacles, 0.3, {7.8, 2})) << "within the clearance of the rack";
  EXPECT_FALSE(model::drivable(a, obstacles, 0.3, {15.5, 1})) << "inside the hole";
  EXPECT_FALSE(model::drivable(a, obstacles, 0.3, {5, 0.1})) << "within the clearance of the outline";
}

TEST(AreasFile, RoundTripsAndAProjectWithoutAreasWritesNone) {
  const auto p = project::from_json(area_project(), "t.json").project;
  ASSERT_EQ(p.areas.size(), 1u);
  EXPECT_EQ(p.areas[0].headings, 4);
  EXPECT_FALSE(p.areas[0].d_max.has_value());
  const auto again = project::parse_project(project::serialize_project(p), "again").project;
  EXPECT_EQ(again.areas, p.areas);
  json j = area_project();
  j.erase("areas");
  EXPECT_FALSE(project::to_json(project::from_json(j, "t.json").project).contains("areas"));
}

TEST(AreasFile, BadValuesNameTheirPlace) {
  json j = area_project();
  j["areas"][0]["headings"] = 3;
  EXPECT_NE(error_of(j).find("t.json: /areas/0/headings: headings must be an even number"), std::string::npos)
      << error_of(j);
  j = area_project();
  j["areas"][0]["lane_spacing"] = 0.01;
  EXPECT_NE(error_of(j).find("/areas/0/lane_spacing: lane_spacing must be in [0.1, 20] m"), std::string::npos);
  j = area_project();
  j["areas"][0]["outline"] = json::parse("[[0, 0], [1, 1], [2, 2]]");
  EXPECT_NE(error_of(j).find("/areas/0/outline: the outline encloses no area"), std::string::npos);
  j = area_project();
  j["areas"][0]["d_max"] = -1;
  EXPECT_NE(error_of(j).find("/areas/0/d_max"), std::string::npos);
  j = area_project();
  j["areas"].push_back(j["areas"][0]);
  EXPECT_NE(error_of(j).find("/areas/1/name: another area is called \"floor\""), std::string::npos);
  j = area_project();
  j["areas"][0]["outline"] = json::parse("[[0, 0], [10000, 0], [10000, 10000], [0, 10000]]");
  j["areas"][0]["lane_spacing"] = 0.1;
  EXPECT_NE(error_of(j).find("/areas/0/lane_spacing: its lanes would need about"), std::string::npos);
  j = area_project();
  j["robot"] = {{"radius", -0.1}};
  EXPECT_NE(error_of(j).find("/robot"), std::string::npos);
}

TEST(AreasAnalysis, LanesAreNamedAndStartFromTheEntryCovariance) {
  const auto p = project::from_json(area_project(), "t.json").project;
  const auto a = estimation::analyze(p);
  // 28 lanes, four more where y = 3 is cut between its crossings with x = 3, 6 and 9, then 8 turns at each.
  ASSERT_EQ(a.trajectories.size(), 32u + 24u);
  EXPECT_EQ(a.trajectories[0].trajectory.name, "floor / heading 0 deg / lane 1");
  EXPECT_EQ(a.trajectories[7].trajectory.name, "floor / heading 90 deg / lane 1");
  EXPECT_EQ(a.trajectories[32].trajectory.name, "floor / turn 0 to 90 deg / 1");
  EXPECT_TRUE(a.trajectories[32].lin.turn);
  EXPECT_EQ(a.trajectories[32].lin.Sigma0, a.trajectories[0].lin.Sigma0) << "a turn starts from the entry covariance";
  // mu = (d_max / 2c)^2 / sigma0_xy^2: the entry ellipse takes half of d_max.
  const double c = estimation::confidence_scale(p.p_min), half = p.d_max / (2 * c);
  const double mu = half * half / (0.01 * 0.01);
  ASSERT_EQ(a.areas.size(), 1u);
  EXPECT_NEAR(a.areas[0].scale, mu, 1e-9 * mu);
  EXPECT_NEAR(a.trajectories[0].apriori.a[0], p.d_max / 2, 1e-12);
  EXPECT_NEAR(a.trajectories[0].lin.Sigma0(2, 2), mu * std::pow(M_PI / 180, 2), 1e-15);
  // No landmark: the filter covariance leaves the entry covariance, and every lane fails.
  EXPECT_EQ(a.areas[0].holding, 0);
  EXPECT_EQ(a.areas[0].lanes, 32);
  EXPECT_EQ(a.areas[0].turns, 24);
  EXPECT_EQ(a.areas[0].turns_holding, 0);
  EXPECT_GT(a.areas[0].carry, 1.0);
  EXPECT_FALSE(a.guarantee_holds());
}

// A pick zone with a tighter d_max inside the area sets the entry covariance of every lane: a lane that starts
// in the zone starts within it, and the area's lanes share one entry covariance.
TEST(AreasAnalysis, ATighterZoneInsideSetsTheEntryCovariance) {
  json j = area_project();
  j["d_max"] = 0.5;
  j["regions"] = json::parse(R"([{"name": "pick", "d_max": 0.2, "rect": [0, 0, 2, 6]}])");
  const auto p = project::from_json(j, "t.json").project;
  const auto a = estimation::analyze(p);
  const double c = estimation::confidence_scale(p.p_min), half = 0.2 / (2 * c);
  const double mu = half * half / (0.01 * 0.01);
  ASSERT_EQ(a.areas.size(), 1u);
  EXPECT_NEAR(a.areas[0].scale, mu, 1e-9 * mu);
  for (const auto& t : a.trajectories) {
    EXPECT_NEAR(t.lin.entry_scale, mu, 1e-9 * mu) << t.trajectory.name;
    EXPECT_LE(t.apriori.a[0], 0.1 + 1e-12) << t.trajectory.name << " starts within the zone's d_max";
  }
}

// The placement's carry: the whitened trace spares the eigenvalues only where the carry cannot exceed 1.
TEST(AreasAnalysis, TheCarryAboveOneIsTheCarryWhereItMatters) {
  const auto p = project::from_json(area_project(), "t.json").project;
  const auto a = estimation::analyze(p);
  const auto& lin = a.trajectories[0].lin;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  int above = 0, below = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::Matrix3d G;
    for (int i = 0; i < 9; ++i) G(i / 3, i % 3) = n(rng) * lin.entry_sd[i % 3] * std::sqrt(lin.entry_scale) * 0.45;
    const Eigen::Matrix3d Sigma = G * G.transpose();
    const double exact = estimation::entry_carry(lin, 1, Sigma), fast = estimation::entry_carry_above_one(lin, 1, Sigma);
    if (exact > 1.0) {
      ASSERT_EQ(fast, exact);
      ++above;
    } else {
      ASSERT_LE(fast, 1.0);
      ++below;
    }
  }
  EXPECT_GT(above, 100);
  EXPECT_GT(below, 100);
}

// Placement covers the area; the analysis of the plan holds on every lane with the filter covariance
// within the entry covariance; and lanes started below the entry covariance stay below its deviation bound.
TEST(AreasAnalysis, PlacedAreaHoldsAndStartsBelowTheEntryCovarianceStayWithin) {
  auto p = project::from_json(area_project(), "t.json").project;
  placement::Options o;
  o.threads = 1;
  const auto r = placement::place_landmarks(p, o);
  ASSERT_TRUE(r.valid) << (r.infeasible ? r.infeasible->message : "");
  p.landmarks = r.landmarks;
  const auto a = estimation::analyze(p);
  ASSERT_TRUE(a.guarantee_holds());
  EXPECT_EQ(a.areas[0].holding, a.areas[0].lanes);
  EXPECT_EQ(a.areas[0].turns_holding, a.areas[0].turns);
  EXPECT_GT(a.areas[0].turns, 0);
  EXPECT_LE(a.areas[0].carry, 1.0);
  const auto maps = estimation::coverage_maps(p, a);
  ASSERT_EQ(maps.size(), 1u);
  EXPECT_GT(maps[0].covered(), 40);
  EXPECT_EQ(maps[0].failing(), 0);

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto landmarks = p.landmark_positions();
  int worse = 0, runs = 0;
  double largest_excess = 0.0;
  for (const auto& ta : a.trajectories) {
    const Eigen::Matrix3d L = ta.lin.Sigma0.llt().matrixL();
    for (int k = 0; k < 4; ++k, ++runs) {
      // Sigma' = L R L' with R = V diag(lambda in [0, 1]) V' random: at or below Sigma_in.
      Eigen::Matrix3d G;
      for (int i = 0; i < 9; ++i) G(i / 3, i % 3) = u(rng) - 0.5;
      const Eigen::Matrix3d V = Eigen::HouseholderQR<Eigen::Matrix3d>(G).householderQ();
      const Eigen::Matrix3d R = V * Eigen::Vector3d(u(rng), u(rng), u(rng)).asDiagonal() * V.transpose();
      auto lin = ta.lin;
      lin.Sigma0 = L * R * L.transpose();
      const auto below = estimation::apriori_covariances(lin, landmarks);
      for (int t = 0; t <= lin.T(); ++t) {
        const double excess = below.a[t] - ta.apriori.a[t];
        largest_excess = std::max(largest_excess, excess);
        EXPECT_LE(below.a[t], ta.lin.d_max[t]) << ta.trajectory.name << " t " << t;
        EXPECT_LE(below.carry[t], 1.0 + 1e-9) << ta.trajectory.name << " t " << t;
      }
      worse += largest_excess > 1e-9 ? 1 : 0;
    }
  }
  EXPECT_GT(runs, 100);
  // The deviation bound from a smaller start may exceed the lane's (S_t is not monotone in Sigma_0), but not
  // by more than a few millimetres here; the guarantee above holds for every start regardless.
  EXPECT_LT(largest_excess, 0.01) << worse << " of " << runs << " starts gave a larger a_t somewhere";
  RecordProperty("largest_excess_m", std::to_string(largest_excess));
}

TEST(Missions, AreSeededDrivableAndAtLeastTenMetresEndToEnd) {
  model::Area a = rect_area(30, 12, 8);
  model::Occluder rack;
  rack.points = model::rectangle(8, 3, 22, 9);
  rack.closed = rack.solid = true;
  const auto obstacles = model::obstacles_of({rack});
  const auto m = model::random_missions(a, 0, obstacles, 0.3, 1.0, 12, 5);
  ASSERT_EQ(m.size(), 12u);
  EXPECT_EQ(m[3].name, "floor / mission 4");
  const auto again = model::random_missions(a, 0, obstacles, 0.3, 1.0, 12, 5);
  for (size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i], again[i]) << "the same seed draws the same missions";
  EXPECT_NE(model::random_missions(a, 0, obstacles, 0.3, 1.0, 1, 6)[0], m[0]);
  EXPECT_NE(model::random_missions(a, 1, obstacles, 0.3, 1.0, 1, 5)[0], m[0]) << "another area draws apart";
  for (const auto& spec : m) {
    EXPECT_GE((spec.waypoints.back().p - spec.waypoints.front().p).norm(), model::min_mission_distance);
    EXPECT_EQ(spec.cruise_speed, 1.0);
    // Every point of the drawn polyline is drivable: clear of the rack and the walls by the radius.
    for (size_t i = 1; i < spec.waypoints.size(); ++i)
      for (int k = 0; k <= 100; ++k) {
        const auto q = spec.waypoints[i - 1].p + (spec.waypoints[i].p - spec.waypoints[i - 1].p) * (k / 100.0);
        EXPECT_TRUE(model::drivable(a, obstacles, 0.3, q)) << spec.name << " at " << q.transpose();
      }
  }
}

TEST(AreasVerdict, AnAreaIsOneRowNotOneRowPerLane) {
  const auto p = project::from_json(area_project(), "t.json").project;
  const auto a = estimation::analyze(p);
  const auto rows = jobs::verdict_rows(p, &a, nullptr);
  ASSERT_EQ(rows.size(), 2u) << "overall and the area; its lanes and turns get no rows";
  EXPECT_EQ(rows[0].scope, "overall");
  EXPECT_EQ(rows[0].apriori_tone, jobs::Tone::bad);
  EXPECT_NE(rows[0].apriori.find("0 of 1 routes and areas"), std::string::npos) << rows[0].apriori;
  EXPECT_EQ(rows[1].area, 0);
  EXPECT_EQ(rows[1].scope, "floor");
  EXPECT_NE(rows[1].apriori.find("0 of 32 lanes and 0 of 24 turns"), std::string::npos) << rows[1].apriori;
  EXPECT_NE(rows[1].apriori.find("\"floor / heading 0 deg / lane 1\""), std::string::npos) << rows[1].apriori;
  ASSERT_TRUE(rows[1].fails_at.has_value());
}
