#pragma once
// The formation minimising trace(P_inf) (003 eq. 22) with every pair at least d_min apart (003 V).
// 003 used a genetic algorithm; this is a multistart: compact triangular-lattice patches and random
// scatters as seeds, each polished by SLSQP with the analytic gradient and the pair constraints,
// then pairwise swaps of robots (the team is heterogeneous, so who stands where matters).
// Translation is removed by holding the first absolute-sensing robot where it is; the orientation with
// respect to phi_o is free. Deterministic for a fixed seed (and no time limit hit).
#include <cstdint>
#include <optional>

#include "core/base/cancel.hpp"
#include "core/base/progress.hpp"
#include "core/formation/team.hpp"

namespace waymark::formation {

struct OptimizerOptions {
  std::uint64_t seed = 1;
  int starts = 0;             // 0: 16 + 8 N
  double time_limit_s = 0.0;  // 0: none (the work limit applies); otherwise the search stops after this long
  int max_evaluations = 500;  // per local polish
  friend bool operator==(const OptimizerOptions&, const OptimizerOptions&) = default;
};

struct OptimizationResult {
  Team team;                            // the input team at the optimized positions
  double trace = 0.0;                   // trace(P_inf) there
  std::optional<double> initial_trace;  // at the input positions, where they can be localized
  int starts = 0, evaluations = 0;
  double seconds = 0.0;
  double min_distance = 0.0;  // the closest pair, >= d_min
};

// The search's work, about starts x evaluations x (2N)^3, and its bound without a time limit (about a
// minute on a 2-core machine: N = 20 with the default starts). check_optimize_work throws waymark::Error
// naming /formation/optimizer and what to set when the work is over it; optimize_formation calls it first.
// With a time limit, it refuses a limit shorter than twice one SLSQP step, which nothing interrupts.
inline constexpr double max_optimize_work = 6e9;
double optimize_work(int robots, const OptimizerOptions& options);
double slsqp_step_seconds(int robots);
void check_optimize_work(int robots, const OptimizerOptions& options);

OptimizationResult optimize_formation(const Team& team, const OptimizerOptions& options = {},
                                      const base::ProgressFn& progress = {}, const base::CancelToken* cancel = nullptr);

double min_pair_distance(const Eigen::VectorXd& X);

}  // namespace waymark::formation
