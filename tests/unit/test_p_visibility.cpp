// p-visibility in closed form (000 IV-C) against dense sampling of the ellipse.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "core/estimation/deviation.hpp"
#include "core/estimation/p_visibility.hpp"

using namespace waymark::estimation;

namespace {

double sampled_farthest(const Eigen::Matrix2d& S, const Eigen::Vector2d& centre, const Eigen::Vector2d& l, double c) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
  const Eigen::Matrix2d U = es.eigenvectors();
  const Eigen::Vector2d ax = c * es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  double best = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double phi = 2 * M_PI * k / n;
    const Eigen::Vector2d p = centre + U * Eigen::Vector2d(ax[0] * std::cos(phi), ax[1] * std::sin(phi));
    best = std::max(best, (p - l).norm());
  }
  return best;
}

// The nearest and farthest distance from l to the filled c-ellipse of S about `centre`, from 4,000 boundary
// points (0 nearest where l lies inside or on it).
struct Extremes {
  double near = 1e300, far = 0.0;
  bool inside = false;
};
Extremes sampled_extremes(const Eigen::Matrix2d& S, const Eigen::Vector2d& centre, const Eigen::Vector2d& l, double c) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
  Extremes e;
  for (int k = 0; k < 4000; ++k) {
    const double phi = 2 * M_PI * k / 4000.0;
    const Eigen::Vector2d q = centre + c * es.eigenvectors() *
                                           Eigen::Vector2d(std::sqrt(es.eigenvalues()[0]) * std::cos(phi),
                                                           std::sqrt(es.eigenvalues()[1]) * std::sin(phi));
    e.near = std::min(e.near, (q - l).norm());
    e.far = std::max(e.far, (q - l).norm());
  }
  const Eigen::Vector2d rel = es.eigenvectors().transpose() * (l - centre);
  e.inside =
      std::pow(rel[0], 2) / (c * c * es.eigenvalues()[0]) + std::pow(rel[1], 2) / (c * c * es.eigenvalues()[1]) <= 1.0;
  if (e.inside) e.near = 0.0;
  return e;
}

Eigen::Matrix2d covariance(double l1, double l2, double angle) {
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(angle).toRotationMatrix();
  return R * Eigen::Vector2d(l1, l2).asDiagonal() * R.transpose();
}

TEST(PVisibility, FarthestDistanceMatchesSampling) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  for (int trial = 0; trial < 3000; ++trial) {
    const double a = 1.5 * pos(rng), b = a * pos(rng);
    double l1 = 3 * u(rng), l2 = 3 * u(rng);
    if (trial % 5 == 1) l2 = 0.0;  // on the major axis
    if (trial % 5 == 2) l1 = 0.0;  // on the minor axis
    const double exact = farthest_ellipse_distance(a, trial % 7 == 3 ? a : b, l1, l2);
    double sampled = 0.0;
    const double bb = trial % 7 == 3 ? a : b;
    for (int k = 0; k < 20000; ++k) {
      const double phi = 2 * M_PI * k / 20000;
      sampled = std::max(sampled, std::hypot(a * std::cos(phi) - l1, bb * std::sin(phi) - l2));
    }
    ASSERT_GE(exact, sampled - 1e-9) << a << " " << bb << " " << l1 << " " << l2;
    ASSERT_LE(exact, sampled + 1e-6) << a << " " << bb << " " << l1 << " " << l2;
  }
}

TEST(PVisibility, DegenerateEllipses) {
  // A circle: farthest distance is |l| + r.
  EXPECT_NEAR(farthest_ellipse_distance(0.5, 0.5, 1.0, 0.7), std::hypot(1.0, 0.7) + 0.5, 1e-12);
  // Flat (lambda_2 = 0): a segment of half-length a.
  EXPECT_NEAR(farthest_ellipse_distance(1.0, 0.0, 0.5, 2.0), std::hypot(1.5, 2.0), 1e-12);
  // Landmark at the centre: the major semi-axis.
  EXPECT_NEAR(farthest_ellipse_distance(1.0, 0.3, 0.0, 0.0), 1.0, 1e-12);
  // A point: distance to the centre.
  EXPECT_NEAR(farthest_ellipse_distance(0.0, 0.0, 3.0, 4.0), 5.0, 1e-12);
}

TEST(PVisibility, DecisionMatchesSamplingIncludingBoundary) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  const double c = confidence_scale(0.99), fov = 2.0;
  int near_boundary = 0, visible = 0, invisible = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double l1 = 0.05 * pos(rng) + 1e-6;
    const double l2 = trial % 4 == 0 ? l1 : l1 * pos(rng);  // circles too
    const Eigen::Matrix2d S = covariance(l1, l2, M_PI * u(rng));
    const Eigen::Vector2d centre(5 * u(rng), 5 * u(rng));
    const double dist = 2.6 * pos(rng);
    const double dir = M_PI * u(rng);
    const Eigen::Vector2d l = centre + dist * Eigen::Vector2d(std::cos(dir), std::sin(dir));
    const double far = sampled_farthest(S, centre, l, c);
    if (std::abs(far - fov) < 1e-4) {
      ++near_boundary;
      continue;  // within the sampling resolution of the boundary
    }
    const bool expected = far <= fov;
    ASSERT_EQ(p_visible(S, centre, l, c, fov), expected) << "trial " << trial << " far " << far;
    (expected ? visible : invisible)++;
  }
  EXPECT_GT(visible, 200);
  EXPECT_GT(invisible, 200);
  // Exactly on the boundary: a landmark at distance fov - major along the major axis is visible,
  // one a hair further is not.
  const Eigen::Matrix2d S = covariance(0.01, 0.002, 0.3);
  const double major = c * std::sqrt(0.01);
  const Eigen::Vector2d dir(std::cos(0.3), std::sin(0.3));
  EXPECT_TRUE(p_visible(S, Eigen::Vector2d::Zero(), (fov - major - 1e-9) * dir, c, fov));
  EXPECT_FALSE(p_visible(S, Eigen::Vector2d::Zero(), (fov - major + 1e-6) * dir, c, fov));
}

// The nearest distance to the filled ellipse, against a dense sampling of its boundary.
TEST(PVisibility, NearestEllipseDistanceMatchesSampling) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double a = 0.01 + pos(rng), b = a * (trial % 5 == 0 ? 1.0 : pos(rng));
    const double l1 = 3.0 * u(rng), l2 = 3.0 * u(rng);
    const bool inside = (l1 / a) * (l1 / a) + (l2 / b) * (l2 / b) <= 1.0;
    double best = 1e300;
    for (int k = 0; k < 20000; ++k) {
      const double phi = 2 * M_PI * k / 20000.0;
      best = std::min(best, std::hypot(a * std::cos(phi) - l1, b * std::sin(phi) - l2));
    }
    const double d = nearest_ellipse_distance(a, b, l1, l2);
    if (inside)
      EXPECT_EQ(d, 0.0);
    else
      EXPECT_NEAR(d, best, 1e-6 + 2e-4 * a) << a << " " << b << " " << l1 << " " << l2;
  }
  EXPECT_NEAR(nearest_ellipse_distance(2.0, 0.0, 3.0, 0.0), 1.0, 1e-12) << "a segment";
  EXPECT_NEAR(nearest_ellipse_distance(0.0, 0.0, 3.0, 4.0), 5.0, 1e-12) << "a point";
}

// docs/model.md, p-visibility: the annulus [r_min, r_max] from every point of the ellipse, and never a
// landmark inside or on the ellipse for rows undefined at r = 0 (the singularity 000's rule lets in).
TEST(PVisibility, TheAnnulusAndTheInsideRuleMatchSampling) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  const double c = confidence_scale(0.99);
  const waymark::model::Annulus view{0.5, 2.0, true};
  int seen = 0, excluded_inside = 0, excluded_inner = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double s1 = 0.05 * pos(rng) + 1e-6, s2 = s1 * pos(rng);
    const Eigen::Matrix2d S = covariance(s1, s2, M_PI * u(rng));
    const Eigen::Vector2d centre(5 * u(rng), 5 * u(rng));
    const double dist = trial % 3 == 0 ? 0.8 * pos(rng) : 2.6 * pos(rng);
    const double dir = M_PI * u(rng);
    const Eigen::Vector2d l = centre + dist * Eigen::Vector2d(std::cos(dir), std::sin(dir));
    const auto [near, far, inside] = sampled_extremes(S, centre, l, c);
    if (std::abs(far - view.r_max) < 1e-4 || std::abs(near - view.r_min) < 1e-4) continue;
    const bool expected = !inside && near >= view.r_min && far <= view.r_max;
    ASSERT_EQ(p_visible(S, centre, l, c, view), expected) << "trial " << trial << " near " << near << " far " << far;
    seen += expected;
    excluded_inside += inside;
    excluded_inner += !inside && near < view.r_min;
  }
  EXPECT_GT(seen, 300);
  EXPECT_GT(excluded_inside, 20);
  EXPECT_GT(excluded_inner, 100);
  // The T4 case of the issue: a landmark 2.3e-14 m from x*_t. 000's rule counts it; ours does not.
  const Eigen::Matrix2d S = covariance(0.004, 0.001, 0.2);
  const Eigen::Vector2d x(3.0, 4.0), l = x + Eigen::Vector2d(2.3e-14, 0.0);
  EXPECT_TRUE(p_visible(S, x, l, c, 2.0));
  EXPECT_FALSE(p_visible(S, x, l, c, waymark::model::Annulus{0.0, 2.0, true}));
  EXPECT_TRUE(p_visible(S, x, l, c, waymark::model::Annulus{0.0, 2.0, false})) << "camera: straight overhead is seen";
}

TEST(Quartic, KnownRoots) {
  double r[4];
  // (x-1)(x-2)(x+3)(x-0.5) = x^4 - 0.5x^3 - 7x^2 + 9.5x - 3
  const int n = solve_quartic(1, -0.5, -7, 9.5, -3, r);
  ASSERT_EQ(n, 4);
  std::vector<double> v(r, r + 4);
  std::sort(v.begin(), v.end());
  EXPECT_NEAR(v[0], -3, 1e-10);
  EXPECT_NEAR(v[1], 0.5, 1e-10);
  EXPECT_NEAR(v[2], 1, 1e-10);
  EXPECT_NEAR(v[3], 2, 1e-10);
  EXPECT_EQ(solve_quartic(0, 0, 0, 2, -1, r), 1);
  EXPECT_NEAR(r[0], 0.5, 1e-15);
}

}  // namespace

// With the install margin the boundaries move inwards and the inside rule reaches the margin's width
// around the ellipse; the cheap bounds that spare most bisections must not change a decision.
TEST(PVisibility, TheMarginMatchesSampling) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  const double c = confidence_scale(0.99);
  const waymark::model::Annulus view{0.5, 2.0, true, 0.05};
  int seen = 0, excluded_margin = 0, excluded_inner = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double s1 = 0.05 * pos(rng) + 1e-6, s2 = s1 * pos(rng);
    const Eigen::Matrix2d S = covariance(s1, s2, M_PI * u(rng));
    const Eigen::Vector2d centre(5 * u(rng), 5 * u(rng));
    const double dist = trial % 3 == 0 ? 0.8 * pos(rng) : 2.6 * pos(rng);
    const double dir = M_PI * u(rng);
    const Eigen::Vector2d l = centre + dist * Eigen::Vector2d(std::cos(dir), std::sin(dir));
    const auto [near, far, inside] = sampled_extremes(S, centre, l, c);
    const double r_min = view.r_min + view.margin, r_max = view.r_max - view.margin;
    if (std::abs(far - r_max) < 1e-4 || std::abs(near - r_min) < 1e-4 || std::abs(near - view.margin) < 1e-4) continue;
    const bool expected = near >= view.margin && near >= r_min && far <= r_max;
    ASSERT_EQ(p_visible(S, centre, l, c, view), expected) << "trial " << trial << " near " << near << " far " << far;
    seen += expected;
    excluded_margin += near < view.margin;
    excluded_inner += near >= view.margin && near < r_min;
  }
  EXPECT_GT(seen, 300);
  EXPECT_GT(excluded_margin, 20);
  EXPECT_GT(excluded_inner, 100);
}

// The shortcut before the quartic: sqrt(d^2 + 2 |(a l1, b l2)| + a^2) bounds the farthest ellipse point, so a
// landmark it accepts is visible by the exact rule too. Landmarks in the band where the quartic decides (the
// ellipse reaches past the field of view along its major axis, not towards the landmark).
TEST(PVisibility, TheFarthestPointBoundAgreesWithTheQuartic) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  const double c = confidence_scale(0.99), fov = 2.0;
  int by_bound = 0, by_quartic = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double a = 0.6 * pos(rng) + 1e-3, b = a * pos(rng);
    double l1 = 2.5 * u(rng), l2 = 2.5 * u(rng);
    const double d = std::hypot(l1, l2);
    const double far = farthest_ellipse_distance(a, b, l1, l2);
    const double bound = std::sqrt(d * d + 2.0 * std::hypot(a * l1, b * l2) + a * a);
    ASSERT_GE(bound, far - 1e-12) << a << " " << b << " " << l1 << " " << l2;
    if (d > fov || d + a <= fov) continue;  // decided before the band
    const double angle = M_PI * u(rng);
    const Eigen::Matrix2d S = covariance(a * a / (c * c), b * b / (c * c), angle);
    const Eigen::Vector2d l = Eigen::Rotation2Dd(angle).toRotationMatrix() * Eigen::Vector2d(l1, l2);
    if (std::abs(far - fov) < 1e-9) continue;  // on the boundary: the eigen-decomposition's rounding decides
    ASSERT_EQ(p_visible(S, Eigen::Vector2d::Zero(), l, c, fov), far <= fov) << "trial " << trial;
    (bound <= fov ? by_bound : by_quartic)++;
  }
  EXPECT_GT(by_bound, 500);
  EXPECT_GT(by_quartic, 500);
}
