#pragma once
// The Wilson score interval for a binomial proportion (Wilson 1927): p_run's interval over episodes
// (docs/model.md, Confidence).
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace waymark::montecarlo {

struct Interval {
  double lo = 0.0;
  double hi = 1.0;
};

// z = 1.959964: the two-sided 95% normal quantile.
inline Interval wilson_interval(std::int64_t successes, std::int64_t n, double z = 1.959963984540054) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denom;
  // At p = 0 or 1 the interval ends at p exactly (centre -+ half rounds a few ulp short of it).
  return {successes <= 0 ? 0.0 : std::max(0.0, centre - half), successes >= n ? 1.0 : std::min(1.0, centre + half)};
}

}  // namespace waymark::montecarlo
