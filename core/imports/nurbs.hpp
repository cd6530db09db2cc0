#pragma once
// NURBS curves as LIF gives an edge's trajectory: degree p, knots U (control points + p + 1 of them,
// non-decreasing), control points with weights. Evaluated by de Boor's algorithm on the homogeneous points
// (w x, w y, w), the knot span found by bisection: O(p^2 + log n) a point, so sampling a curve is linear
// in its control points (up to the logarithm).
#include <Eigen/Core>
#include <vector>

namespace waymark::imports {

class Nurbs {
 public:
  // The caller has checked the sizes (knots = points + degree + 1, degree >= 1) and a non-empty domain.
  Nurbs(int degree, std::vector<double> knots, const std::vector<Eigen::Vector2d>& points,
        const std::vector<double>& weights);
  double u_begin() const { return U_[p_]; }
  double u_end() const { return U_[U_.size() - 1 - p_]; }
  // The curve at u, u clamped to the domain.
  Eigen::Vector2d at(double u) const;
  // A polyline within `tolerance` of the curve: each non-empty knot span cut in four, then halved where
  // the curve leaves the chord by more than the tolerance (at most 16 times).
  std::vector<Eigen::Vector2d> sample(double tolerance) const;

 private:
  int p_;
  std::vector<double> U_;
  std::vector<Eigen::Vector3d> Pw_;
};

// One point of a curve (tests; builds the curve each call).
Eigen::Vector2d nurbs_point(int degree, const std::vector<double>& knots, const std::vector<Eigen::Vector2d>& points,
                            const std::vector<double>& weights, double u);

}  // namespace waymark::imports
