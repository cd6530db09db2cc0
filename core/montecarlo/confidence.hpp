#pragma once
// Confidence over episodes (docs/model.md, Confidence). The (episode, t) pairs of one episode are
// correlated, so the episode is the independent unit: p_MC's interval comes from the spread of the
// episodes' inside fractions, p_run's (the share of episodes never outside d_max) is Wilson over episodes,
// and the verdict against p_min reads the interval, never the point estimate.
#include <cstdint>
#include <string_view>

#include "core/montecarlo/wilson.hpp"
#include "core/project/verdict.hpp"

namespace waymark::montecarlo {

inline constexpr double z95 = 1.959963984540054;  // the intervals that are reported
inline constexpr double z99 = 2.5758293035489;    // when to stop automatic runs (allows for repeated looks)

using Verdict = project::Verdict;  // core/project/verdict.hpp: typed and worded below every sink
using project::to_string;

// "meets" when lo >= p_min, "fails" when hi < p_min, else "undecided".
Verdict verdict(const Interval& interval, double p_min);

// mean(f) +- z s(f) / sqrt(n) clipped to [0, 1], for n episodes of `steps` steps with `inside` steps
// inside in all and `inside_sq` the sum of the squared per-episode counts; with s = 0 the Wilson interval
// of n episodes all inside (or all outside).
Interval episode_interval(std::int64_t n, std::int64_t steps, std::int64_t inside, std::int64_t inside_sq, double z);

// The integer sums over one trajectory's episodes that the control-variate estimate needs: f_k = inside_k /
// steps from the real loop, g_k = linear_k / steps from the linearized loop on the same draws, whose mean
// gamma is known (docs/model.md, Control variate).
struct EpisodeSums {
  std::int64_t n = 0, steps = 0;
  std::int64_t inside = 0, inside_sq = 0;  // sum f_k, sum f_k^2 (times steps, steps^2)
  std::int64_t linear = 0, linear_sq = 0;  // the same of g_k
  std::int64_t cross = 0;                  // sum f_k g_k (times steps^2)
  double gamma = 1.0;
  bool has_linear = false;  // the linearized loop ran (else the plain estimate)
};

struct ControlVariateEstimate {
  double p = 0.0;                   // mean(f) - beta (mean(g) - gamma), clipped to [0, 1]
  double plain = 0.0;               // mean(f)
  double se = 0.0;                  // s(r) / sqrt(n), r_k = f_k - beta g_k
  double plain_se = 0.0;            // s(f) / sqrt(n)
  double beta = 0.0;                // cov(f, g) / var(g), 0 when var(g) = 0
  double variance_reduction = 1.0;  // var(f) / var(r); 1 without the linear loop or without spread
};
// Fewer episodes than this give the plain estimate (beta is fitted on the same episodes).
inline constexpr std::int64_t min_control_variate_episodes = 20;
ControlVariateEstimate control_variate(const EpisodeSums& s);

// p +- z se clipped to [0, 1]; with se = 0 the Wilson interval of n episodes all inside (or all outside).
Interval control_variate_interval(const EpisodeSums& s, double z);

}  // namespace waymark::montecarlo
