// The point grid against a scan of every point: after erasures in place, and where its cells are so few
// that a query covers them all.
#include <gtest/gtest.h>

#include <random>

#include "core/estimation/point_grid.hpp"

using waymark::estimation::PointGrid;

namespace {

std::vector<int> brute_force(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& x, double r) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    if ((points[i] - x).squaredNorm() <= r * r) out.push_back(i);
  return out;
}

std::vector<Eigen::Vector2d> random_points(std::mt19937_64& rng, int n, double w, double h) {
  std::uniform_real_distribution<double> ux(0.0, w), uy(0.0, h);
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) out.emplace_back(ux(rng), uy(rng));
  return out;
}

}  // namespace

TEST(PointGrid, ErasuresInPlaceMatchAGridBuiltAfresh) {
  std::mt19937_64 rng(5);
  auto points = random_points(rng, 300, 60.0, 40.0);
  const Eigen::Vector4d area(-4.0, -4.0, 64.0, 44.0);
  PointGrid grid(points, 4.0, &area, true);
  std::uniform_real_distribution<double> ux(0.0, 60.0), uy(0.0, 40.0);
  for (int round = 0; round < 120; ++round) {
    const int j = static_cast<int>(rng() % points.size());
    grid.erase(j);
    points.erase(points.begin() + j);
    if (round % 3 == 0) {
      points.emplace_back(ux(rng), uy(rng));
      grid.push_back(points.back());
    }
    ASSERT_EQ(grid.points(), points);
    std::vector<int> near;
    for (int q = 0; q < 20; ++q) {
      const Eigen::Vector2d x(ux(rng), uy(rng));
      grid.near(x, near);
      ASSERT_EQ(near, brute_force(points, x, 4.0)) << "round " << round;
    }
  }
  grid.erase(-1);
  grid.erase(grid.size());
  EXPECT_EQ(grid.size(), static_cast<int>(points.size())) << "an index out of range erases nothing";
}

TEST(PointGrid, AReachWiderThanTheSiteScansInIndexOrder) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> px(-30.0, 50.0), py(-30.0, 40.0), qx(0.0, 20.0), qy(0.0, 10.0);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 200; ++i) points.emplace_back(px(rng), py(rng));
  // A short lane's box grown by a 30 m reach: 3 x 3 cells, which every query covers; and a longer one's.
  for (const Eigen::Vector4d area : {Eigen::Vector4d(-30.0, -30.0, 50.0, 40.0), Eigen::Vector4d(-30.0, -30.0, 110.0, 40.0)}) {
    const PointGrid grid(points, 30.0, &area, true);
    std::vector<int> near;
    for (int q = 0; q < 500; ++q) {
      const Eigen::Vector2d x(qx(rng), qy(rng));
      grid.near(x, near);
      ASSERT_EQ(near, brute_force(points, x, 30.0));
    }
  }
}
