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

// Liang-Barsky against the plain rule: a segment meets a rectangle where an end lies in it or it crosses
// one of the four sides.
TEST(Geometry, SegmentMeetsRectangle) {
  const Eigen::Vector4d r{1.0, 2.0, 4.0, 3.0};
  EXPECT_TRUE(segment_meets_rectangle({0.0, 2.5}, {5.0, 2.5}, r)) << "through, no end inside";
  EXPECT_TRUE(segment_meets_rectangle({2.0, 2.5}, {2.0, 2.5}, r)) << "a point inside";
  EXPECT_TRUE(segment_meets_rectangle({0.0, 3.0}, {5.0, 3.0}, r)) << "along the top side";
  EXPECT_TRUE(segment_meets_rectangle({3.0, 4.0}, {5.0, 2.0}, r)) << "through the top right corner";
  EXPECT_FALSE(segment_meets_rectangle({3.1, 4.0}, {5.0, 2.1}, r)) << "past the corner";
  EXPECT_FALSE(segment_meets_rectangle({0.0, 3.5}, {5.0, 3.5}, r)) << "parallel, above";
  EXPECT_FALSE(segment_meets_rectangle({5.0, 2.5}, {5.0, 2.5}, r)) << "a point outside";
  auto crosses = [](const Point& a, const Point& b, const Point& c, const Point& d) {
    auto cross = [](const Point& u, const Point& v) { return u.x() * v.y() - u.y() * v.x(); };
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return d1 * d2 <= 0.0 && d3 * d4 <= 0.0;
  };
  auto in = [&r](const Point& q) { return q.x() >= r[0] && q.x() <= r[2] && q.y() >= r[1] && q.y() <= r[3]; };
  const Point corners[4] = {{r[0], r[1]}, {r[2], r[1]}, {r[2], r[3]}, {r[0], r[3]}};
  unsigned seed = 7;
  auto next = [&seed] { return (seed = seed * 1103515245u + 12345u) / 4294967296.0 * 6.0 - 0.5; };
  int met = 0;
  for (int k = 0; k < 20000; ++k) {
    const Point a{next(), next()}, b{next(), next()};
    bool expected = in(a) || in(b);
    for (int e = 0; e < 4; ++e) expected = expected || crosses(a, b, corners[e], corners[(e + 1) % 4]);
    EXPECT_EQ(segment_meets_rectangle(a, b, r), expected) << a.transpose() << " - " << b.transpose();
    met += expected;
  }
  EXPECT_GT(met, 2000);
  EXPECT_LT(met, 18000);
}

}  // namespace
}  // namespace waymark::model
