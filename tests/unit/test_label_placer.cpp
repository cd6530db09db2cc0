// Issue 33 point 7: labels never overlap. Five labels at one point: the first keeps its place, the next
// three go to the other sides of the point, the fifth is left out and counted; a label under the legend's
// text (screen space) moves aside; a route's name gives way to a failure's label, not the reverse.
#include <gtest/gtest.h>

#include "core/scene/geometry.hpp"
#include "core/scene/label_placer.hpp"

namespace waymark {
namespace {

using namespace scene;

Text label(const std::string& s, Point at = {5.0, 5.0}) {
  Text t;
  t.text = s;
  t.position = at;
  t.size = 12.0f;
  t.anchor = Anchor::bottom_left;
  t.offset = {6.0f, -4.0f};
  return t;
}

View view() {
  View v;
  v.width = 400;
  v.height = 300;
  v.px_per_m = 40.0;
  v.centre = {5.0, 5.0};
  return v;
}

bool overlap(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

std::vector<Text> texts(const Scene& s) {
  std::vector<Text> out;
  for (const auto& l : s.layers)
    for (const auto& i : l.items)
      if (const auto* t = std::get_if<Text>(&i)) out.push_back(*t);
  return out;
}

TEST(LabelPlacer, LabelsAtOnePointGoToItsSidesAndTheRestIsCounted) {
  Scene s;
  s.layers.push_back({LayerId::failures, {}});
  for (const char* n : {"first", "second", "third", "fourth", "fifth"}) s.layers[0].items.push_back(label(n));
  const View v = view();
  EXPECT_EQ(place_labels(s, v), 1);
  const auto placed = texts(s);
  ASSERT_EQ(placed.size(), 4u);
  EXPECT_EQ(placed[0].anchor, Anchor::bottom_left) << "the first keeps its place";
  for (size_t i = 0; i < placed.size(); ++i)
    for (size_t j = i + 1; j < placed.size(); ++j)
      EXPECT_FALSE(overlap(estimated_text_box(placed[i], v), estimated_text_box(placed[j], v))) << i << " " << j;
}

// Issue 47 point 4: the legend's panel is drawn over the scene, so a name under its box (not only under its
// text) is hidden: "block 2 aisles 13-14" under the distribution centre's legend. It moves beside its point.
TEST(LabelPlacer, ANameUnderTheLegendsPanelMovesAside) {
  Scene s;
  s.layers.push_back({LayerId::trajectories, {label("block 2 aisles 13-14")}});
  const View v = view();
  const Eigen::Vector4d spot = estimated_text_box(std::get<Text>(s.layers[0].items[0]), v);
  Polygon panel;  // covers the name's own spot, none of its mirrored ones
  panel.space = Space::screen;
  panel.points = {{spot[0] - 2, spot[1] - 2}, {spot[2] + 40, spot[1] - 2}, {spot[2] + 40, spot[3]}, {spot[0] - 2, spot[3]}};
  s.layers.push_back({LayerId::legend, {panel}});
  EXPECT_EQ(place_labels(s, v), 0);
  const auto placed = texts(s);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_NE(placed[0].anchor, Anchor::bottom_left) << "the name stayed under the panel";
  const Eigen::Vector4d box = estimated_text_box(placed[0], v);
  EXPECT_FALSE(overlap(box, {spot[0] - 2, spot[1] - 2, spot[2] + 40, spot[3]}));
}

TEST(LabelPlacer, AFailureOutranksARouteNameAndScreenTextIsAvoided) {
  Scene s;
  s.layers.push_back({LayerId::trajectories, {label("aisle 8-9 aisle 8-9")}});
  s.layers.push_back({LayerId::failures, {label("fails at t 1528")}});
  Text legend = label("legend entry");
  legend.space = Space::screen;
  legend.position = view().to_pixel({5.0, 5.0});
  legend.anchor = Anchor::top_right;
  legend.offset = {-6.0f, 4.0f};  // below left of the point: the mirror of the labels' spot
  s.layers.push_back({LayerId::legend, {legend}});
  const View v = view();
  place_labels(s, v);
  const auto placed = texts(s);
  std::vector<Eigen::Vector4d> boxes;
  for (const auto& t : placed) boxes.push_back(estimated_text_box(t, v));
  for (size_t i = 0; i < boxes.size(); ++i)
    for (size_t j = i + 1; j < boxes.size(); ++j) EXPECT_FALSE(overlap(boxes[i], boxes[j])) << i << " " << j;
  // The failure kept its own place; the route's name moved.
  const auto failure = std::find_if(placed.begin(), placed.end(), [](const Text& t) { return t.text[0] == 'f'; });
  ASSERT_NE(failure, placed.end());
  EXPECT_EQ(failure->anchor, Anchor::bottom_left);
}

}  // namespace
}  // namespace waymark
