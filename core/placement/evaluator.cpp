#include "core/placement/evaluator.hpp"

namespace waymark::placement {

using estimation::FilterState;

TrajectoryEvaluator::TrajectoryEvaluator(estimation::Linearization lin) : lin_(std::move(lin)) {
  states_.resize(lin_.T() + 1);
  a_.resize(lin_.T() + 1);
}

void TrajectoryEvaluator::reset(std::span<const Eigen::Vector2d> set) {
  set_.assign(set.begin(), set.end());
  FilterState st = FilterState::initial(lin_);
  states_[0] = st;
  a_[0] = estimation::deviation_bound(st.Sigma, lin_.c);
  for (int t = 1; t <= T(); ++t) {
    const Eigen::Matrix3d S = estimation::decoupled_step(lin_, t, st, set_, nullptr, nullptr);
    states_[t] = st;
    a_[t] = estimation::deviation_bound(S, lin_.c);
  }
  t_max_ = estimation::t_max(a_, lin_.d_max);
}

Outcome TrajectoryEvaluator::with_candidate(const Eigen::Vector2d& l) const {
  const double fov2 = lin_.profile.fov * lin_.profile.fov;
  const int t_fail = t_max_ + 1;
  // Before the first step that has the candidate inside the field of view nothing changes.
  int t0 = 1;
  while (t0 <= T() && (lin_.x[t0].head<2>() - l).squaredNorm() > fov2) ++t0;
  if (t_max_ == T() || t0 > t_fail || t_fail == 0) {
    if (t_max_ == T()) return {T(), 0.0, 1.0};
    return {t_max_, a_[t_fail], lin_.d_max[t_fail]};
  }
  FilterState st = states_[t0 - 1];
  for (int t = t0; t <= T(); ++t) {
    const Eigen::Matrix3d S = estimation::decoupled_step(lin_, t, st, set_, &l, nullptr);
    const double a = estimation::deviation_bound(S, lin_.c);
    if (!(a <= lin_.d_max[t])) return {t - 1, a, lin_.d_max[t]};
  }
  return {T(), 0.0, 1.0};
}

Outcome TrajectoryEvaluator::evaluate(std::span<const Eigen::Vector2d> set) const {
  FilterState st = FilterState::initial(lin_);
  const double a0 = estimation::deviation_bound(st.Sigma, lin_.c);
  if (!(a0 <= lin_.d_max[0])) return {-1, a0, lin_.d_max[0]};
  for (int t = 1; t <= T(); ++t) {
    const Eigen::Matrix3d S = estimation::decoupled_step(lin_, t, st, set, nullptr, nullptr);
    const double a = estimation::deviation_bound(S, lin_.c);
    if (!(a <= lin_.d_max[t])) return {t - 1, a, lin_.d_max[t]};
  }
  return {T(), 0.0, 1.0};
}

bool guarantee_holds(std::span<const TrajectoryEvaluator> trajectories, std::span<const Eigen::Vector2d> set) {
  for (const auto& tr : trajectories)
    if (tr.evaluate(set).t_max != tr.T()) return false;
  return true;
}

}  // namespace waymark::placement
