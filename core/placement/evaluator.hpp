#pragma once
// Incremental evaluation of the guarantee for landmark sets (000 Algorithm 1's inner loop): the
// recursion state of the current set is kept at every step, so a candidate's recursion starts at
// the first step it can be visible and stops at the first failure.
#include <span>
#include <vector>

#include "core/estimation/apriori.hpp"

namespace waymark::placement {

// The outcome of a landmark set on one trajectory.
struct Outcome {
  int t_max = -1;
  double a_fail = 0.0;  // a_{t_max+1} (0 when t_max = T)
  double d_fail = 1.0;  // d_max(x*_{t_max+1})
  // Larger is better: t_max first, then a smaller a at the first failing step (000 V-A).
  double score() const { return a_fail > 0.0 ? t_max + d_fail / a_fail : t_max + 1.0; }
};

// One trajectory with the recursion states of the current landmark set.
class TrajectoryEvaluator {
 public:
  explicit TrajectoryEvaluator(estimation::Linearization lin);

  const estimation::Linearization& lin() const { return lin_; }
  int T() const { return lin_.T(); }
  int t_max() const { return t_max_; }
  double a(int t) const { return a_[t]; }

  // Recomputes the stored states for the set (from scratch).
  void reset(std::span<const Eigen::Vector2d> set);
  // The set plus one candidate, from the stored states. Only valid after reset(set) with the same set.
  Outcome with_candidate(const Eigen::Vector2d& l) const;
  // A set evaluated from scratch, stopping at the first failure (no stored state used or changed).
  Outcome evaluate(std::span<const Eigen::Vector2d> set) const;

 private:
  estimation::Linearization lin_;
  std::vector<Eigen::Vector2d> set_;
  std::vector<estimation::FilterState> states_;  // after step t
  std::vector<double> a_;
  int t_max_ = -1;
};

// Whether a set keeps the guarantee on every trajectory (each evaluated from scratch).
bool guarantee_holds(std::span<const TrajectoryEvaluator> trajectories, std::span<const Eigen::Vector2d> set);

}  // namespace waymark::placement
