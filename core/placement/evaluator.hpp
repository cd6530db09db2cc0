#pragma once
// Incremental evaluation of the guarantee for landmark sets (000 Algorithm 1's inner loop). The
// recursion state of the current set is kept at every step. A change (a candidate added, a landmark
// removed or moved) alters S_t only from the first step that can see it: the recursion restarts there
// from the stored state, and once the changed point is out of sight and the state has come back to the
// stored one (the filter forgets), it jumps to the next step that can see the point again. So the cost
// of a change follows the stretch of route near it, not the length of the route.
#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "core/estimation/apriori.hpp"
#include "core/estimation/point_grid.hpp"

namespace waymark::placement {

// The outcome of a landmark set on one trajectory.
struct Outcome {
  int t_max = -1;
  double a_fail = 0.0;  // a_{t_max+1} (0 when t_max = T)
  double d_fail = 1.0;  // d_max(x*_{t_max+1})
  int seen_fail = 0;    // landmarks p-visible at t_max+1
  int need = 0;         // the profile's min_visible
  // Larger is better: t_max first, then a smaller a at the first failing step (000 V-A); with a
  // min_visible, also more landmarks in view there (each half of the fraction).
  double score() const {
    if (!(a_fail > 0.0)) return t_max + 1.0;
    if (need <= 0) return t_max + d_fail / a_fail;
    return t_max + 0.5 * std::min(1.0, d_fail / a_fail) + 0.5 * std::min(seen_fail, need) / need;
  }
};

// A change to the stored set: the landmarks at the indices `removed` (-1: none) taken out, `added`
// (may be null) put in. A move is one removal and one addition.
struct Change {
  std::array<int, 2> removed{-1, -1};
  const Eigen::Vector2d* added = nullptr;
};

// One trajectory with the recursion states of the current landmark set.
class TrajectoryEvaluator {
 public:
  explicit TrajectoryEvaluator(estimation::Linearization lin);

  const estimation::Linearization& lin() const { return lin_; }
  int T() const { return lin_.T(); }
  int t_max() const { return t_max_; }
  double a(int t) const { return a_[t]; }
  // The stored set's outcome.
  Outcome outcome() const;
  // The steps' box grown by the field of view, (x0, y0, x1, y1): a landmark outside it changes nothing here.
  const Eigen::Vector4d& box() const { return area_; }

  // Recomputes the stored states for the set (from scratch).
  void reset(std::span<const Eigen::Vector2d> set);
  // The stored set plus one landmark, updated in place from the first step that can see it.
  void add(const Eigen::Vector2d& l);
  // The same with the states updated only up to the new first failure: the greedy's next trials read no
  // further, and on the frontier a change never comes back on the stored states, so a full update would run to
  // the route's end at every landmark. The steps after it are recomputed when a full change needs them.
  void add_to_failure(const Eigen::Vector2d& l);
  // The stored set with one change, from the stored states, stopping at the first failure.
  Outcome with_change(const Change& change) const;
  Outcome with_candidate(const Eigen::Vector2d& l) const { return with_change({{-1, -1}, &l}); }
  // The stored set less landmark j, updated in place (later indices move down by one).
  void remove(int j);
  // The stored set with `change` made, updated in place: the removed landmarks go (later indices move down),
  // the added one comes last.
  void apply(const Change& change);
  // The same where no changed landmark is in box(): no step sees it, so only the set's indices move.
  void apply_far(const Change& change);
  // A set evaluated from scratch, stopping at the first failure (no stored state used or changed).
  Outcome evaluate(std::span<const Eigen::Vector2d> set) const;

 private:
  // Runs the recursion with `change` over the steps it can affect, calling on_step(t, state, a_t) for
  // each step it computes; stops at the first failure when `stop_at_failure`. Returns the outcome
  // (meaningful when it stops at failures).
  template <class OnStep>
  Outcome run(const Change& change, bool stop_at_failure, OnStep&& on_step) const;
  void commit(const Change& change);
  // A landmark's clearances from this trajectory's steps, computed the first time it stands there; null
  // without occluders.
  const estimation::LandmarkSight* sight_of(const Eigen::Vector2d& l);
  // `points` as the stored set, with their clearances (the states are the caller's).
  void adopt(std::span<const Eigen::Vector2d> points);
  estimation::StepLandmarks observed(const Change& change) const;
  // The stored set's first failing step from s on, known up to exact_ (exact_ + 1 where it is not).
  int stored_failure_from(int s) const;
  // Whether step t, predicted from the stored state before it, has a changed landmark in view.
  bool sees_change(int t, const Change& change) const;

  estimation::Linearization lin_;
  double reach_ = 0.0;           // the radius of the grids: the field of view's outer radius
  estimation::PointGrid steps_;  // x*_0..x*_T, radius fov
  Eigen::Vector4d area_;         // the steps' box grown by the field of view
  // Whether q is in area_: a landmark outside is within reach of no step.
  bool in_area(const Eigen::Vector2d& q) const {
    return q.x() >= area_[0] && q.y() >= area_[1] && q.x() <= area_[2] && q.y() <= area_[3];
  }
  // The stored set is kept only where a step can see it: its landmarks in area_ ("local"), in the set's order,
  // each with its index in the whole set (ascending), so that a change far away costs this trajectory nothing
  // beyond a search (an area's lanes are thousands, each near few of the landmarks).
  int set_size_ = 0;
  std::vector<int> set_index_;
  std::vector<Eigen::Vector2d> local_;
  // The local landmark at index j of the set, or -1 where j is not local.
  int local_of(int j) const {
    const auto it = std::lower_bound(set_index_.begin(), set_index_.end(), j);
    return it != set_index_.end() && *it == j ? static_cast<int>(it - set_index_.begin()) : -1;
  }
  void local_add(const Eigen::Vector2d& l);
  void store(const Change& change);  // the stored set after `change`, the states as they are
  void local_erase(int j);
  // Per step, the local landmarks within reach as slots: a landmark's slot is given when it joins and never
  // changes, so a removal renumbers only index_of_slot_ and the steps that could see it, and slots ascend with
  // the set's order (a change adds last). Every trial step reads its landmarks here, with no grid query.
  std::vector<std::vector<int>> near_slots_;
  std::vector<int> index_of_slot_, slot_of_local_;
  // Per local landmark, its clearances (empty without occluders), owned by the cache: kept by position
  // across resets and changes, since a landmark that stays in the set keeps its sight lines.
  std::vector<const estimation::LandmarkSight*> sight_;
  std::map<std::pair<double, double>, std::unique_ptr<const estimation::LandmarkSight>> sight_cache_;
  double sight_cap_ = 0.0;                       // m, the largest clearance worth knowing: beyond any deviation ellipse
  std::vector<estimation::FilterState> states_;  // after step t
  std::vector<double> a_;
  // The last step whose stored state is the stored set's (T but after add_to_failure; never below the first
  // failure, which is all a trial stopping there reads).
  int exact_ = 0;
  // The stored states from exact_ on, so that all are the stored set's.
  void complete();
  int need_ = 0;  // min_visible
  int t_max_ = -1;
  // a_t, or on a lane where the filter covariance leaves the entry covariance, the bound that says so.
  double bound(int t, double a_t, const estimation::FilterState& st) const {
    return estimation::guarantee_bound(lin_, t, a_t, estimation::entry_carry_above_one(lin_, t, st.Sigma));
  }
  bool holds(int t, double a, int seen) const { return estimation::step_holds(t, a, lin_.d_max[t], seen, need_); }
  Outcome failing_at(int t, double a, int seen) const { return {t - 1, a, lin_.d_max[t], seen, need_}; }
};

// The set after `change`: the removed landmarks go (later indices move down), the added one comes last.
std::vector<Eigen::Vector2d> changed_set(std::span<const Eigen::Vector2d> set, const Change& change);

// Whether a set keeps the guarantee on every trajectory (each evaluated from scratch).
bool guarantee_holds(std::span<const TrajectoryEvaluator> trajectories, std::span<const Eigen::Vector2d> set);

}  // namespace waymark::placement
