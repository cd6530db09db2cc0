#include "core/montecarlo/confidence.hpp"

#include <algorithm>
#include <cmath>

namespace waymark::montecarlo {

Verdict verdict(const Interval& i, double p_min) {
  if (i.lo >= p_min) return Verdict::meets;
  if (i.hi < p_min) return Verdict::fails;
  return Verdict::undecided;
}

Interval episode_interval(std::int64_t n, std::int64_t steps, std::int64_t inside, std::int64_t inside_sq, double z) {
  if (n <= 0 || steps <= 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n), m = static_cast<double>(steps);
  const double mean = static_cast<double>(inside) / (nn * m);  // mean(f), f_k = inside_k / steps
  // s(f)^2 = (sum f_k^2 - n mean^2) / (n - 1), from integer sums (exact whatever the episode order).
  const double sum_f2 = static_cast<double>(inside_sq) / (m * m);
  const double var = n > 1 ? std::max(0.0, (sum_f2 - nn * mean * mean) / (nn - 1.0)) : 0.0;
  if (var <= 0.0) {
    // Every episode the same: all inside (or all outside) is the Wilson interval of n such episodes.
    if (mean >= 1.0) return wilson_interval(n, n, z);
    if (mean <= 0.0) return wilson_interval(0, n, z);
    return {mean, mean};
  }
  const double half = z * std::sqrt(var / nn);
  return {std::max(0.0, mean - half), std::min(1.0, mean + half)};
}

ControlVariateEstimate control_variate(const EpisodeSums& s) {
  ControlVariateEstimate c;
  if (s.n <= 0 || s.steps <= 0) return c;
  // In long double: sums of squared counts reach 1e13 and the spread is their small difference.
  using ld = long double;
  const ld n = static_cast<ld>(s.n), m = static_cast<ld>(s.steps);
  const ld f = static_cast<ld>(s.inside) / (n * m), g = static_cast<ld>(s.linear) / (n * m);
  c.plain = static_cast<double>(f);
  c.p = c.plain;
  if (s.n < 2) return c;
  const ld var_f = std::max<ld>(0.0L, (static_cast<ld>(s.inside_sq) / (m * m) - n * f * f) / (n - 1.0L));
  c.plain_se = static_cast<double>(std::sqrt(var_f / n));
  c.se = c.plain_se;
  // beta is fitted on the same episodes: below a few dozen the estimate of var(r) is no better than var(f).
  if (!s.has_linear || s.n < min_control_variate_episodes) return c;
  const ld var_g = std::max<ld>(0.0L, (static_cast<ld>(s.linear_sq) / (m * m) - n * g * g) / (n - 1.0L));
  const ld cov = (static_cast<ld>(s.cross) / (m * m) - n * f * g) / (n - 1.0L);
  if (var_g <= 0.0L) return c;
  const ld beta = cov / var_g;
  // The residuals' variance with beta fitted from the same episodes: one degree of freedom fewer.
  const ld var_r = std::max<ld>(0.0L, var_f - 2.0L * beta * cov + beta * beta * var_g) * (n - 1.0L) / (n - 2.0L);
  c.beta = static_cast<double>(beta);
  c.p = std::clamp(static_cast<double>(f - beta * (g - static_cast<ld>(s.gamma))), 0.0, 1.0);
  c.se = static_cast<double>(std::sqrt(var_r / n));
  c.variance_reduction = var_r > 0.0L ? static_cast<double>(var_f / var_r) : 1.0;
  return c;
}

Interval control_variate_interval(const EpisodeSums& s, double z) {
  if (s.n <= 0 || s.steps <= 0) return {0.0, 1.0};
  const ControlVariateEstimate c = control_variate(s);
  if (c.se <= 0.0) {
    if (s.inside >= s.n * s.steps) return wilson_interval(s.n, s.n, z);
    if (s.inside <= 0) return wilson_interval(0, s.n, z);
    return {c.p, c.p};
  }
  const double half = z * c.se;
  return {std::max(0.0, c.p - half), std::min(1.0, c.p + half)};
}

}  // namespace waymark::montecarlo
