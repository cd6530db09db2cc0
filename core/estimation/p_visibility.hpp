#pragma once
// p-visibility of a landmark, in closed form (000 IV-C, extended to an annulus: docs/model.md,
// p-visibility): inside the field of view [r_min, r_max] from every point of the deviation ellipse, and,
// for rows undefined at r = 0, outside the ellipse itself.
#include <Eigen/Core>

#include "core/model/sensor.hpp"

namespace waymark::estimation {

// Largest distance from the point (l1, l2) to the axis-aligned ellipse with semi-axes a >= 0, b >= 0
// (000 IV-C: the maximum over the unit circle, its stationary points from a quartic).
double farthest_ellipse_distance(double a, double b, double l1, double l2);

// Smallest distance from the point (l1, l2) to the filled axis-aligned ellipse with semi-axes a >= b >= 0:
// 0 inside or on it; outside, the distance to the nearest boundary point (its Lagrange condition solved
// by bisection on a monotone function, robust for any eccentricity).
double nearest_ellipse_distance(double a, double b, double l1, double l2);

// The p-visibility test for one step: the c-ellipse of S_pos around the desired position, its principal
// axes computed once (lazily) for all the landmarks tested at that step.
class VisibilityTest {
 public:
  VisibilityTest(const Eigen::Matrix2d& S_pos, const Eigen::Vector2d& centre, double c, const model::Annulus& view);
  // Whether the landmark is p-visible with the test's field of view.
  bool operator()(const Eigen::Vector2d& landmark) const { return (*this)(landmark, view_); }
  // The same with another field of view (a landmark at another height).
  bool operator()(const Eigen::Vector2d& landmark, const model::Annulus& view) const;
  // The ellipse's major semi-axis, c sqrt(lambda_max(S_pos)); computed at the first landmark in range (most
  // steps of a placement trial test one landmark, often out of range).
  double major() const;

 private:
  void principal_axes() const;
  Eigen::Matrix2d S_;
  Eigen::Vector2d centre_;
  double c_;
  model::Annulus view_;
  mutable double major_ = -1.0;
  mutable bool axes_ = false;
  mutable double minor_ = 0.0, cs_ = 1.0, sn_ = 0.0;
};

// Whether the landmark is p-visible from the c-ellipse of S_pos centred at `centre`.
bool p_visible(const Eigen::Matrix2d& S_pos, const Eigen::Vector2d& centre, const Eigen::Vector2d& landmark, double c,
               const model::Annulus& view);
// 000's rule: a disc of radius fov, no inner radius, nothing excluded inside the ellipse.
inline bool p_visible(const Eigen::Matrix2d& S_pos, const Eigen::Vector2d& centre, const Eigen::Vector2d& landmark,
                      double c, double fov) {
  return p_visible(S_pos, centre, landmark, c, model::Annulus{0.0, fov, false});
}

// Real roots of c4 x^4 + c3 x^3 + c2 x^2 + c1 x + c0 (degree drops when leading terms vanish);
// returns their count, roots in `out`.
int solve_quartic(double c4, double c3, double c2, double c1, double c0, double out[4]);

}  // namespace waymark::estimation
