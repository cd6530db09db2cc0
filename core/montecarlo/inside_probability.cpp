#include "core/montecarlo/inside_probability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace waymark::montecarlo {
namespace {

// The trapezoid rule with n nodes over one period: the mean of the integrand at psi_k = 2 pi k / n.
double trapezoid(double l1, double l2, double d2, int n) {
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double psi = 2.0 * std::numbers::pi * k / n, c = std::cos(psi), s = std::sin(psi);
    const double q = l1 * c * c + l2 * s * s;
    sum += q > 0.0 ? -std::expm1(-d2 / (2.0 * q)) : 1.0;
  }
  return sum / n;
}

}  // namespace

double inside_probability(double l1, double l2, double d) {
  if (!(d > 0.0)) return 0.0;
  l1 = std::max(l1, 0.0), l2 = std::max(l2, 0.0);
  if (l1 == 0.0 && l2 == 0.0) return 1.0;
  const double d2 = d * d;
  if (l1 == l2) return -std::expm1(-d2 / (2.0 * l1));  // the circle
  double prev = trapezoid(l1, l2, d2, 64);
  for (int n = 128; n <= (1 << 20); n *= 2) {
    const double next = trapezoid(l1, l2, d2, n);
    if (std::abs(next - prev) <= 1e-10) return next;
    prev = next;
  }
  return prev;
}

double inside_probability(const Eigen::Matrix2d& S, double d) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (S + S.transpose()), Eigen::EigenvaluesOnly);
  return inside_probability(eig.eigenvalues()[1], eig.eigenvalues()[0], d);
}

}  // namespace waymark::montecarlo
