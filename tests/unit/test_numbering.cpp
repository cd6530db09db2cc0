// Marker numbers (core/project/numbering.hpp): along the installer's walk, kept in the project, gap-free
// after a placement, renumbered only on request.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/base/error.hpp"
#include "core/installation/installation_list.hpp"
#include "core/placement/placement.hpp"
#include "core/project/numbering.hpp"
#include "core/project/project_file.hpp"
#include "support/examples.hpp"

using namespace waymark;

namespace {

// An L-shaped route (0,0) -> (10,0) -> (10,8) and markers beside it, listed out of walk order.
project::Project l_route() {
  project::Project p;
  p.bounds = {-2, -2, 14, 12};
  model::TrajectorySpec t;
  t.name = "L";
  t.waypoints = {{{0, 0}}, {{10, 0}}, {{10, 8}}};
  p.trajectories.push_back(t);
  p.landmarks = {{"c", 11, 6}, {"a", 2, 1}, {"b", 7, -1}, {"d", 9, 2}};
  return p;
}

std::vector<int> numbers(const project::Project& p) {
  std::vector<int> n;
  for (const auto& l : p.landmarks) n.push_back(l.number);
  return n;
}

}  // namespace

TEST(Numbering, FollowsTheRouteFromItsStart) {
  auto p = l_route();
  EXPECT_EQ(project::walk_order(p), (std::vector<int>{1, 2, 3, 0}));  // a at s 2, b 7, d 10+2 (foot on leg 2), c 16
  EXPECT_EQ(project::number_landmarks(p), 4);
  EXPECT_EQ(numbers(p), (std::vector<int>{4, 1, 2, 3}));
}

TEST(Numbering, KeepsNumbersAndFillsTheSmallestFree) {
  auto p = l_route();
  project::number_landmarks(p);
  // Deleting b leaves a gap; a marker added later takes it, and no other number moves.
  p.landmarks.erase(p.landmarks.begin() + 2);
  p.landmarks.push_back({"e", 10.5, 7});
  EXPECT_EQ(project::number_landmarks(p), 1);
  EXPECT_EQ(numbers(p), (std::vector<int>{4, 1, 3, 2}));
  // A second one goes after the largest.
  p.landmarks.push_back({"f", 0.5, 0.5});
  project::number_landmarks(p);
  EXPECT_EQ(p.landmarks.back().number, 5);
  // Renumbering on request follows the walk again: f (s 0.5), a, d, c (s 16), e (s 17); c and d keep theirs.
  EXPECT_EQ(project::renumber_landmarks(p), 3);
  EXPECT_EQ(numbers(p), (std::vector<int>{4, 2, 3, 5, 1}));
  EXPECT_EQ(project::renumber_landmarks(p), 0);
}

TEST(Numbering, WithoutRoutesRowByRow) {
  project::Project p;
  p.landmarks = {{"x", 5, 5}, {"y", 1, 1}, {"z", 3, 1}};
  project::number_landmarks(p);
  EXPECT_EQ(numbers(p), (std::vector<int>{3, 1, 2}));
}

TEST(Numbering, TheProjectFileKeepsThemAndRefusesClashes) {
  auto p = l_route();
  project::number_landmarks(p);
  const std::string text = project::serialize_project(p);
  EXPECT_EQ(numbers(project::parse_project(text, "p.json").project), numbers(p));
  auto j = project::to_json(p);
  j["landmarks"][2]["number"] = j["landmarks"][0]["number"];
  try {
    project::parse_project(j.dump(), "clash.json");
    FAIL() << "a clash must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/landmarks/2/number"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("also c's"), std::string::npos) << e.what();
  }
  j["landmarks"][2]["number"] = 0;
  EXPECT_THROW(project::parse_project(j.dump(), "zero.json"), Error);
}

TEST(Numbering, TheInstallationListFollowsTheNumbersAndAnAdditionMovesNone) {
  auto p = project::load_project(test_support::examples_dir + "t2-square-range.json").project;
  for (auto& l : p.landmarks) l.number = 0;
  project::number_landmarks(p);
  const auto before = installation::installation_list(p, {});
  for (size_t i = 0; i < before.rows.size(); ++i) EXPECT_EQ(before.rows[i].number, static_cast<int>(i) + 1);
  p.landmarks.insert(p.landmarks.begin(), project::Landmark{"new", 7.5, 7.5});
  const auto after = installation::installation_list(p, {});
  ASSERT_EQ(after.rows.size(), before.rows.size() + 1);
  for (size_t i = 0; i < before.rows.size(); ++i) {
    EXPECT_EQ(after.rows[i].id, before.rows[i].id);
    EXPECT_EQ(after.rows[i].number, before.rows[i].number);
  }
  EXPECT_EQ(after.rows.back().id, "new");
  EXPECT_EQ(after.rows.back().number, static_cast<int>(after.rows.size()));
}

TEST(Numbering, APlacementIsGapFreeAlongTheRouteAndAnExtensionKeepsEveryNumber) {
  auto p = project::load_project(test_support::examples_dir + "t2-square-range.json").project;
  p.landmarks.clear();
  placement::Options o;
  auto r = placement::place_landmarks(p, o);
  ASSERT_TRUE(r.valid);
  p.landmarks = r.landmarks;
  std::vector<int> order = project::walk_order(p);
  for (size_t k = 0; k < order.size(); ++k) EXPECT_EQ(p.landmarks[order[k]].number, static_cast<int>(k) + 1);
  // Move one marker away so that the route needs another, then extend: the old numbers stay.
  const auto kept = p.landmarks;
  p.landmarks.erase(p.landmarks.begin());
  o.extend = true;
  r = placement::place_landmarks(p, o);
  ASSERT_TRUE(r.valid);
  std::set<int> seen;
  for (const auto& l : r.landmarks) {
    EXPECT_TRUE(seen.insert(l.number).second) << l.id;
    const auto it = std::find_if(kept.begin(), kept.end(), [&](const auto& k) { return k.id == l.id; });
    if (it != kept.end() && it != kept.begin()) EXPECT_EQ(l.number, it->number) << l.id;
  }
  // A fresh re-place (not an extension) numbers its plan 1..n again.
  o.extend = false;
  p.landmarks = r.landmarks;
  r = placement::place_landmarks(p, o);
  std::set<int> fresh;
  for (const auto& l : r.landmarks) fresh.insert(l.number);
  EXPECT_EQ(*fresh.begin(), 1);
  EXPECT_EQ(*fresh.rbegin(), static_cast<int>(r.landmarks.size()));
}
