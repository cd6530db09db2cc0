// The point grid against a scan of every point where its cells are so few that a query covers them all.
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

}  // namespace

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
