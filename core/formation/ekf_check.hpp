#pragma once
// 003 Fig. 2: the team's EKF run on simulated, non-linear range-and-bearing measurements (with sampled
// velocity, orientation, range, bearing and absolute-position noise), and its trace(P_k) set against
// the analytic trace(P_inf). The filter linearizes at its own estimates, as a real one does.
#include <cstdint>
#include <vector>

#include "core/base/cancel.hpp"
#include "core/formation/team.hpp"

namespace waymark::formation {

struct EkfCheckOptions {
  int steps = 600;
  std::uint64_t seed = 1;
  double sigma_0 = 0.05;  // m, initial standard deviation of every coordinate
  friend bool operator==(const EkfCheckOptions&, const EkfCheckOptions&) = default;
};

struct EkfCheck {
  std::vector<double> trace_P;        // trace(P_{k+1|k}) after each propagation (what P_inf describes)
  std::vector<double> squared_error;  // ||X_hat - X||^2 at the same instants
  double trace_P_inf = 0.0;
  double settled_trace = 0.0;          // mean of trace_P over the second half
  double settled_squared_error = 0.0;  // mean of squared_error over the second half
  double relative_difference = 0.0;    // settled_trace / trace_P_inf - 1
};

// Floating-point operations of a check (two 2N x 2N inversions a step), and the most one may take,
// checked before anything is allocated.
double ekf_check_work(int robots, int steps);
inline constexpr double max_ekf_check_work = 2e11;
// Throws waymark::Error ("/formation/ekf: ...", what to change) past that limit.
void check_ekf_work(int robots, const EkfCheckOptions& options);

EkfCheck ekf_check(const Team& team, const EkfCheckOptions& options = {}, const base::CancelToken* cancel = nullptr);

}  // namespace waymark::formation
