#include "core/placement/evaluator.hpp"

#include <algorithm>

namespace waymark::placement {

using estimation::FilterState;

namespace {

// Relative agreement at which a changed recursion counts as back on the stored one: far below anything
// a_t <= d_max can resolve, and reached within a few filter time constants of leaving the change behind.
constexpr double converged_tolerance = 1e-10;

bool agrees(const FilterState& a, const FilterState& b) {
  const double scale = b.Sigma.cwiseAbs().maxCoeff() + b.M.cwiseAbs().maxCoeff();
  const double tol = converged_tolerance * scale;
  return (a.Sigma - b.Sigma).cwiseAbs().maxCoeff() <= tol && (a.M - b.M).cwiseAbs().maxCoeff() <= tol;
}

}  // namespace

TrajectoryEvaluator::TrajectoryEvaluator(estimation::Linearization lin) : lin_(std::move(lin)) {
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(lin_.x.size());
  for (const auto& x : lin_.x) xy.push_back(x.head<2>());
  reach_ = std::max(estimation::reach(lin_), 1e-3);  // every landmark placed here is at the default height
  steps_ = estimation::PointGrid(xy, reach_);
  // A landmark outside the steps' box grown by the field of view is seen by no step (area_).
  const double r = reach_;
  area_ << xy[0].x(), xy[0].y(), xy[0].x(), xy[0].y();
  for (const auto& q : xy)
    area_ << std::min(area_[0], q.x()), std::min(area_[1], q.y()), std::max(area_[2], q.x()), std::max(area_[3], q.y());
  area_ += Eigen::Vector4d(-r, -r, r, r);
  states_.resize(lin_.T() + 1);
  a_.resize(lin_.T() + 1);
  need_ = lin_.profile.min_visible;
  double d_max = 0.0;
  for (double d : lin_.d_max) d_max = std::max(d_max, d);
  sight_cap_ = 4.0 * d_max;
}

const estimation::LandmarkSight* TrajectoryEvaluator::sight_of(const Eigen::Vector2d& l) {
  if (!lin_.occluders || lin_.occluders->empty()) return nullptr;
  // No step sees a landmark outside the steps' box grown by the field of view: it needs no clearances (an
  // area's lanes are thousands, each far from most of the set).
  if (!in_area(l)) return nullptr;
  auto& known = sight_cache_[{l.x(), l.y()}];
  if (!known)
    known = std::make_unique<const estimation::LandmarkSight>(lin_, steps_, l, lin_.profile.sensor_height + lin_.dz,
                                                              sight_cap_);
  return known.get();
}

void TrajectoryEvaluator::local_add(const Eigen::Vector2d& l) {
  const int j = set_size_++;
  if (!in_area(l)) return;
  const int slot = static_cast<int>(index_of_slot_.size());
  index_of_slot_.push_back(static_cast<int>(local_.size()));
  slot_of_local_.push_back(slot);
  set_index_.push_back(j);
  local_.push_back(l);
  if (lin_.occluders && !lin_.occluders->empty()) sight_.push_back(sight_of(l));
  thread_local std::vector<int> steps;
  steps_.near(l, steps);
  for (int t : steps) near_slots_[t].push_back(slot);
}

void TrajectoryEvaluator::local_erase(int j) {
  --set_size_;
  const int k = local_of(j);
  const auto later = std::upper_bound(set_index_.begin(), set_index_.end(), j);
  for (auto it = later; it != set_index_.end(); ++it) --*it;
  if (k < 0) return;
  const int slot = slot_of_local_[k];
  thread_local std::vector<int> steps;
  steps_.near(local_[k], steps);
  for (int t : steps) {
    auto& at = near_slots_[t];
    at.erase(std::find(at.begin(), at.end(), slot));
  }
  index_of_slot_[slot] = -1;
  for (size_t i = k + 1; i < slot_of_local_.size(); ++i) --index_of_slot_[slot_of_local_[i]];
  slot_of_local_.erase(slot_of_local_.begin() + k);
  set_index_.erase(set_index_.begin() + k);
  local_.erase(local_.begin() + k);
  if (!sight_.empty()) sight_.erase(sight_.begin() + k);
}

void TrajectoryEvaluator::adopt(std::span<const Eigen::Vector2d> points) {
  set_size_ = 0;
  set_index_.clear();
  local_.clear();
  sight_.clear();
  near_slots_.assign(lin_.x.size(), {});
  index_of_slot_.clear();
  slot_of_local_.clear();
  for (const auto& l : points) local_add(l);
}

estimation::StepLandmarks TrajectoryEvaluator::observed(const Change& change) const {
  return {
      local_,       nullptr,       {local_of(change.removed[0]), local_of(change.removed[1])}, change.added, {}, sight_,
      &near_slots_, index_of_slot_};
}

Outcome TrajectoryEvaluator::outcome() const {
  if (t_max_ == T()) return {T(), 0.0, 1.0, 0, need_};
  const int t = t_max_ + 1;
  return failing_at(t, a_[t], states_[t].seen);
}

void TrajectoryEvaluator::reset(std::span<const Eigen::Vector2d> set) {
  adopt(set);
  FilterState st = FilterState::initial(lin_);
  states_[0] = st;
  a_[0] = estimation::deviation_bound(st.Sigma, lin_.c);
  const estimation::StepLandmarks sl = observed({});
  for (int t = 1; t <= T(); ++t) {
    double a_t = 0.0;
    estimation::decoupled_step(lin_, t, st, sl, nullptr, &a_t);
    states_[t] = st;
    a_[t] = bound(t, a_t, st);
  }
  int s = 0;
  while (s <= T() && holds(s, a_[s], states_[s].seen)) ++s;
  t_max_ = s - 1;
  exact_ = T();
}

void TrajectoryEvaluator::complete() {
  FilterState st = states_[exact_];
  const estimation::StepLandmarks sl = observed({});
  for (int t = exact_ + 1; t <= T(); ++t) {
    double a_t = 0.0;
    estimation::decoupled_step(lin_, t, st, sl, nullptr, &a_t);
    states_[t] = st;
    a_[t] = bound(t, a_t, st);
  }
  exact_ = T();  // the first failure, at or before the old exact_, stays
}

template <class OnStep>
Outcome TrajectoryEvaluator::run(const Change& change, bool stop_at_failure, OnStep&& on_step) const {
  const int t_fail = t_max_ + 1;  // T + 1 when the stored set passes
  // The stored set's first failure that the trial has not passed: a trial that holds there has mended it, and
  // the stored steps after it may fail again.
  int ahead = t_fail;
  const auto stored = [&]() {
    return ahead > T() ? Outcome{T(), 0.0, 1.0, 0, need_} : failing_at(ahead, a_[ahead], states_[ahead].seen);
  };
  // A change outside the steps' box grown by the field of view is seen by no step: most trajectories of a
  // large site, for any one change.
  bool seen_here = change.added && in_area(*change.added);
  for (int j : change.removed) seen_here = seen_here || (j >= 0 && local_of(j) >= 0);
  if (!seen_here) return stored();
  // The steps that can see a changed landmark (p-visibility needs it within the field of view of x*_t).
  thread_local std::vector<int> near, more;
  near.clear();
  int lists = 0;  // one grid query's steps come ascending and once each: only a merge needs the sort
  for (int j : change.removed)
    if (const int k = j >= 0 ? local_of(j) : -1; k >= 0) {
      steps_.near(local_[k], more);
      near.insert(near.end(), more.begin(), more.end());
      ++lists;
    }
  if (change.added) {
    steps_.near(*change.added, more);
    near.insert(near.end(), more.begin(), more.end());
    ++lists;
  }
  if (lists > 1) {
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
  }
  if (!near.empty() && near.front() == 0) near.erase(near.begin());  // x*_0 observes nothing
  if (near.empty()) return stored();
  if (stop_at_failure && t_fail < near.front()) return stored();  // t_fail = 0 included

  // From entry k of `near` on, the first whose step has a changed landmark in view (or, removed, would have had
  // it), up to the stored failure ahead. Until then each step, entered on the stored state, is the stored one: only
  // the changed landmarks' view is tested (the first steps in reach of a long-range sensor's landmark, or those
  // behind a rack).
  const auto first_seen = [&](size_t k) {
    while (k < near.size() && !(stop_at_failure && near[k] > ahead) && !sees_change(near[k], change)) ++k;
    return k;
  };
  size_t k = first_seen(0);  // then: the first entry of `near` after the current step
  if (k == near.size() || (stop_at_failure && near[k] > t_fail)) return stored();  // nothing seen before it

  const estimation::StepLandmarks sl = observed(change);
  int t = near[k], last = t;
  FilterState st = states_[t - 1];
  while (t <= T()) {
    double a_t = 0.0;
    estimation::decoupled_step(lin_, t, st, sl, nullptr, &a_t);
    const double a = bound(t, a_t, st);
    while (k < near.size() && near[k] <= t) ++k;
    const bool in_sight = near[k - 1] == t;
    // From exact_ on the stored states may not be the stored set's (add_to_failure): every step is run.
    const bool back_on_stored = !in_sight && (t < exact_ || exact_ == T()) && agrees(st, states_[t]);
    on_step(t, st, a);
    last = t;
    if (stop_at_failure && !holds(t, a, st.seen)) return failing_at(t, a, st.seen);
    if (stop_at_failure && t == ahead) ahead = stored_failure_from(t + 1);
    if (!back_on_stored) {
      ++t;
      continue;
    }
    k = first_seen(k);
    if (k == near.size()) break;  // nothing later sees the change
    const int next = near[k];
    if (stop_at_failure && ahead > t && ahead < next) return stored();
    t = next;
    st = states_[t - 1];
  }
  if (ahead > last && ahead <= T()) return stored();
  return {T(), 0.0, 1.0, 0, need_};
}

int TrajectoryEvaluator::stored_failure_from(int s) const {
  while (s <= exact_ && s <= T() && holds(s, a_[s], states_[s].seen)) ++s;
  return s;  // after exact_ (add_to_failure) unknown: no trial comes back on a stored state there
}

bool TrajectoryEvaluator::sees_change(int t, const Change& change) const {
  const Eigen::Matrix3d S = estimation::predict(lin_, t, states_[t - 1]).S();
  const estimation::StepView view(lin_, t, S);
  if (change.added && view.sees(*change.added, lin_.dz, nullptr)) return true;
  for (int j : change.removed)
    if (const int k = j >= 0 ? local_of(j) : -1;
        k >= 0 && view.sees(local_[k], lin_.dz, sight_.empty() ? nullptr : sight_[k]))
      return true;
  return false;
}

Outcome TrajectoryEvaluator::with_change(const Change& change) const {
  return run(change, true, [](int, const FilterState&, double) {});
}

void TrajectoryEvaluator::commit(const Change& change) {
  if (exact_ < T()) complete();
  int first = T() + 1;
  run(change, false, [&](int t, const FilterState& st, double a) {
    first = std::min(first, t);
    states_[t] = st;
    a_[t] = a;
  });
  // Steps before `first` are unchanged: so is a failure there; otherwise scan from `first`.
  if (t_max_ + 1 < first) return;
  int s = first;
  while (s <= T() && holds(s, a_[s], states_[s].seen)) ++s;
  t_max_ = s - 1;
}

void TrajectoryEvaluator::add(const Eigen::Vector2d& l) {
  commit({{-1, -1}, &l});
  local_add(l);
}

void TrajectoryEvaluator::add_to_failure(const Eigen::Vector2d& l) {
  // A trial's states are the changed set's up to where it stops, at its first failure or on the stored outcome.
  const Outcome o = run({{-1, -1}, &l}, true, [&](int t, const FilterState& st, double a) {
    states_[t] = st;
    a_[t] = a;
  });
  t_max_ = o.t_max;
  exact_ = std::min(T(), o.t_max + 1);
  local_add(l);
}

void TrajectoryEvaluator::remove(int j) { apply({{j, -1}, nullptr}); }

void TrajectoryEvaluator::apply(const Change& change) {
  commit(change);
  store(change);
}

// No step sees the change, so the states stay: only the stored set follows it (a landmark outside box() is
// just counted).
void TrajectoryEvaluator::apply_far(const Change& change) { store(change); }

void TrajectoryEvaluator::store(const Change& change) {
  // changed_set's order: the removed go (the higher index first, so the other keeps its), the added comes last;
  // the clearances follow their landmarks.
  const auto [r0, r1] = std::minmax(change.removed[0], change.removed[1]);
  for (int j : {r1, r0 != r1 ? r0 : -1})
    if (j >= 0) local_erase(j);
  if (change.added) local_add(*change.added);
}

std::vector<Eigen::Vector2d> changed_set(std::span<const Eigen::Vector2d> set, const Change& change) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < static_cast<int>(set.size()); ++i)
    if (i != change.removed[0] && i != change.removed[1]) out.push_back(set[i]);
  if (change.added) out.push_back(*change.added);
  return out;
}

Outcome TrajectoryEvaluator::evaluate(std::span<const Eigen::Vector2d> set) const {
  FilterState st = FilterState::initial(lin_);
  const double a0 = estimation::deviation_bound(st.Sigma, lin_.c);
  if (!holds(0, a0, 0)) return failing_at(0, a0, 0);
  const estimation::PointGrid grid(set, reach_);
  const estimation::StepLandmarks sl{set, &grid};
  for (int t = 1; t <= T(); ++t) {
    double a_t = 0.0;
    estimation::decoupled_step(lin_, t, st, sl, nullptr, &a_t);
    const double a = bound(t, a_t, st);
    if (!holds(t, a, st.seen)) return failing_at(t, a, st.seen);
  }
  return {T(), 0.0, 1.0, 0, need_};
}

bool guarantee_holds(std::span<const TrajectoryEvaluator> trajectories, std::span<const Eigen::Vector2d> set) {
  for (const auto& tr : trajectories)
    if (tr.evaluate(set).t_max != tr.T()) return false;
  return true;
}

}  // namespace waymark::placement
