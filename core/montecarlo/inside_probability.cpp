#include "core/montecarlo/inside_probability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace waymark::montecarlo {
namespace {

constexpr int first_nodes = 64, most_nodes = 1 << 16;

// cos^2 of the nodes psi_k = 2 pi k / n over the first quarter period, k = 0..n/4, for every n the doubling
// visits; made once (the nodes are the same at every step of every trajectory).
const std::vector<double>& cos2_nodes(int n) {
  static const auto tables = [] {
    std::array<std::vector<double>, 11> t;
    for (int i = 0, m = first_nodes; m <= most_nodes; ++i, m *= 2)
      for (int k = 0; k <= m / 4; ++k) t[i].push_back(std::pow(std::cos(2.0 * std::numbers::pi * k / m), 2));
    return t;
  }();
  int i = 0;
  for (int m = first_nodes; m < n; m *= 2) ++i;
  return tables[i];
}

// The trapezoid rule with n nodes over one period: the mean of the integrand at psi_k = 2 pi k / n. It
// depends on psi through cos^2 psi alone, which has period pi and is even, so the n nodes take n/4 + 1 values:
// k = 0 and n/4 twice each, the others four times.
double trapezoid(double l1, double l2, double d2, int n) {
  const auto& c2 = cos2_nodes(n);
  auto f = [&](double c) {
    const double q = l1 * c + l2 * (1.0 - c);
    return q > 0.0 ? -std::expm1(-d2 / (2.0 * q)) : 1.0;
  };
  const int quarter = n / 4;
  double sum = 2.0 * (f(c2[0]) + f(c2[quarter]));
  for (int k = 1; k < quarter; ++k) sum += 4.0 * f(c2[k]);
  return sum / n;
}

}  // namespace

double inside_probability(double l1, double l2, double d) {
  if (!(d > 0.0)) return 0.0;
  l1 = std::max(l1, 0.0), l2 = std::max(l2, 0.0);
  if (l1 < l2) std::swap(l1, l2);
  if (l1 == 0.0) return 1.0;
  const double d2 = d * d;
  if (l1 == l2) return -std::expm1(-d2 / (2.0 * l1));  // the circle
  // Between the circles of the two eigenvalues: when both leave less than 1e-12 outside, so does the ellipse.
  const double out_wide = std::exp(-d2 / (2.0 * l1));
  if (out_wide < 1e-12) return 1.0 - 0.5 * out_wide;
  double prev = trapezoid(l1, l2, d2, first_nodes);
  for (int n = 2 * first_nodes; n <= most_nodes; n *= 2) {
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
