// Plane geometry on polygons: closed forms for shapes whose area and boundary are known.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/model/geometry.hpp"

namespace waymark::model {
namespace {

TEST(Geometry, RectangleAreaAndPerimeter) {
  const Polygon r = rectangle(1.0, 2.0, 4.0, 4.0);  // 3 m x 2 m
  EXPECT_DOUBLE_EQ(polygon_area(r), 6.0);
  EXPECT_DOUBLE_EQ(polygon_perimeter(r), 10.0);
  Polygon clockwise(r.rbegin(), r.rend());
  EXPECT_DOUBLE_EQ(polygon_area(clockwise), 6.0) << "orientation does not matter";
}

TEST(Geometry, RegularPolygonApproachesTheCircle) {
  const int n = 720;
  const double radius = 2.5;
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    p.emplace_back(radius * std::cos(t), radius * std::sin(t));
  }
  // Exact for the regular n-gon: (n/2) r^2 sin(2 pi / n) and 2 n r sin(pi / n).
  EXPECT_NEAR(polygon_area(p), 0.5 * n * radius * radius * std::sin(2.0 * std::numbers::pi / n), 1e-9);
  EXPECT_NEAR(polygon_perimeter(p), 2.0 * n * radius * std::sin(std::numbers::pi / n), 1e-9);
}

TEST(Geometry, NonConvexLShape) {
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_DOUBLE_EQ(polygon_area(l), 4.0);
  EXPECT_DOUBLE_EQ(polygon_perimeter(l), 10.0);
  EXPECT_TRUE(contains(l, {0.5, 2.5}));
  EXPECT_FALSE(contains(l, {1.5, 2.5}));
}

TEST(Geometry, DegenerateInputs) {
  EXPECT_EQ(polygon_area({}), 0.0);
  EXPECT_EQ(polygon_perimeter({{1, 1}}), 0.0);
  EXPECT_DOUBLE_EQ(polygon_area({{0, 0}, {1, 1}, {2, 2}}), 0.0) << "collinear corners enclose nothing";
}

}  // namespace
}  // namespace waymark::model
