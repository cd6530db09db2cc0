#include "core/imports/nurbs.hpp"

#include <algorithm>
#include <cmath>

namespace waymark::imports {

Nurbs::Nurbs(int degree, std::vector<double> knots, const std::vector<Eigen::Vector2d>& points,
             const std::vector<double>& weights)
    : p_(degree), U_(std::move(knots)) {
  Pw_.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    Pw_.emplace_back(weights[i] * points[i].x(), weights[i] * points[i].y(), weights[i]);
}

Eigen::Vector2d Nurbs::at(double u) const {
  u = std::clamp(u, u_begin(), u_end());
  const int n = static_cast<int>(Pw_.size()) - 1;
  // The span k with U[k] <= u < U[k+1], p <= k <= n (the last span closed at its end).
  const auto first = U_.begin() + p_ + 1, last = U_.begin() + n + 1;
  const int k = static_cast<int>(std::upper_bound(first, last, u) - U_.begin()) - 1;
  Eigen::Vector3d d[11];  // degree <= 10 (the reader's limit)
  for (int j = 0; j <= p_; ++j) d[j] = Pw_[j + k - p_];
  for (int r = 1; r <= p_; ++r)
    for (int j = p_; j >= r; --j) {
      const double den = U_[j + 1 + k - r] - U_[j + k - p_];
      const double a = den > 0.0 ? (u - U_[j + k - p_]) / den : 0.0;
      d[j] = (1.0 - a) * d[j - 1] + a * d[j];
    }
  return d[p_].head<2>() / d[p_].z();
}

std::vector<Eigen::Vector2d> Nurbs::sample(double tolerance) const {
  std::vector<double> breaks;
  for (size_t i = p_; i + p_ + 1 < U_.size(); ++i)
    if (U_[i + 1] > U_[i])
      for (int q = 0; q < 4; ++q) breaks.push_back(U_[i] + (U_[i + 1] - U_[i]) * q / 4.0);
  breaks.push_back(u_end());
  std::vector<Eigen::Vector2d> out{at(breaks.front())};
  // Depth-first halving with an explicit stack: a curve of many spans cannot overflow the call stack.
  struct Piece {
    double a, b;
    Eigen::Vector2d pa, pb;
    int depth;
  };
  std::vector<Piece> stack;
  for (size_t i = 1; i < breaks.size(); ++i) {
    stack.push_back({breaks[i - 1], breaks[i], at(breaks[i - 1]), at(breaks[i]), 0});
    while (!stack.empty()) {
      const Piece s = stack.back();
      stack.pop_back();
      const double m = 0.5 * (s.a + s.b);
      const Eigen::Vector2d pm = at(m), ab = s.pb - s.pa;
      const double len = ab.norm();
      const double off =
          len > 0 ? std::abs(ab.x() * (pm - s.pa).y() - ab.y() * (pm - s.pa).x()) / len : (pm - s.pa).norm();
      if (off > tolerance && s.depth < 16) {
        stack.push_back({m, s.b, pm, s.pb, s.depth + 1});  // the second half after the first
        stack.push_back({s.a, m, s.pa, pm, s.depth + 1});
      } else {
        out.push_back(s.pb);
      }
    }
  }
  return out;
}

Eigen::Vector2d nurbs_point(int degree, const std::vector<double>& knots, const std::vector<Eigen::Vector2d>& points,
                            const std::vector<double>& weights, double u) {
  return Nurbs(degree, knots, points, weights).at(u);
}

}  // namespace waymark::imports
