#pragma once
// The a-priori (expected) distributions Delta x_t ~ N(0, S_t): the decoupled recursion (001 Alg. 1)
// and the joint recursion of van den Berg et al. (000 eq. 14-15) as its cross-check.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Eigenvalues>
#include "core/estimation/deviation.hpp"
#include "core/estimation/linearization.hpp"
#include "core/estimation/p_visibility.hpp"
#include "core/estimation/point_grid.hpp"
#include "core/estimation/sight.hpp"
#include "core/estimation/sight_clearance.hpp"
#include "core/model/sensor.hpp"

namespace waymark::estimation {

// The filter state of the decoupled recursion after step t.
struct FilterState {
  Eigen::Matrix3d Sigma = Eigen::Matrix3d::Zero();  // posterior covariance of the estimate
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();      // covariance of the estimate's deviation mu_t - x*_t
  int seen = 0;                                     // landmarks p-visible at t (observed when min_visible are)
  static FilterState initial(const Linearization& lin) { return {lin.Sigma0, Eigen::Matrix3d::Zero()}; }
};

// Observes one landmark at x*_t into the posterior Sigma (sequential scalar updates, which equal the
// stacked update of 001 Alg. 1 because R is diagonal and W = I).
inline void observe(const Linearization& lin, int t, const Eigen::Vector2d& l, double dz, Eigen::Matrix3d& Sigma) {
  const auto m = model::measurement_jacobian(lin.sensor, lin.profile, lin.x[t], l, dz,
                                             t < static_cast<int>(lin.heading.size()) ? &lin.heading[t] : nullptr);
  for (int row = 0; row < m.rows; ++row) {
    const Eigen::RowVector3d h = m.H.row(row);
    const Eigen::Vector3d Sh = Sigma * h.transpose();
    const double s = h.dot(Sh) + m.r[row];
    Sigma.noalias() -= (Sh / s) * Sh.transpose();
  }
}

// Which landmarks a step of the decoupled recursion observes: `landmarks` (through `grid` when given, a
// PointGrid of the same points whose radius is the reach), less those at the indices `skip` (-1: none),
// plus `extra` (may be null, at the default height lin.dz), which is observed last. `dz`: each landmark's
// height above the sensor; empty: all at lin.dz. `sight` (empty, or one per landmark): the landmarks'
// clearances, from which most sight tests are decided without the exact test. `near` (may be null): per
// step, the landmarks within the reach as slots, ascending, and `index_of_slot` each slot's index: what `grid`
// would find, kept by a caller that evaluates one set at the same steps again and again (placement's trials).
struct StepLandmarks {
  std::span<const Eigen::Vector2d> landmarks;
  const PointGrid* grid = nullptr;
  std::array<int, 2> skip{-1, -1};
  const Eigen::Vector2d* extra = nullptr;
  std::span<const double> dz = {};
  std::span<const LandmarkSight* const> sight = {};
  const std::vector<std::vector<int>>* near = nullptr;
  std::span<const int> index_of_slot = {};
};

// The largest horizontal distance at which any of the landmarks (heights dz; empty: all at lin.dz) can be
// seen: the radius of their PointGrid.
inline double reach(const Linearization& lin, std::span<const double> dz = {}) {
  double r = lin.view.r_max;
  for (double h : dz) r = std::max(r, lin.view_at(h).r_max);
  return std::max(r, 0.0);
}

// The line-of-sight test of step t from S_t, when the trajectory has occluders.
inline std::optional<SightTest> sight_test(const Linearization& lin, const Eigen::Matrix3d& S, int t) {
  if (!lin.occluders || lin.occluders->empty()) return std::nullopt;
  return SightTest(*lin.occluders, S.topLeftCorner<2, 2>(), lin.x[t].head<2>(), lin.c, lin.profile.sensor_height);
}

// The prediction of step t from the state after t - 1 (001 Alg. 1, lines 2-3): S_t = Sbar_t + Mbar_t.
struct Prediction {
  Eigen::Matrix3d Mbar, Sbar;
  Eigen::Matrix3d S() const { return Sbar + Mbar; }
};
// A S A' for the unicycle's A_t, the identity but for A(0, 2) and A(1, 2) (model::motion_jacobian_state): the
// same doubles as the dense product, whose other terms are exact products by 0 and 1, in 12 multiplications
// instead of 54 (the placement trials spend a tenth of their time predicting).
inline Eigen::Matrix3d unicycle_congruence(const Eigen::Matrix3d& A, const Eigen::Matrix3d& S) {
  const double a = A(0, 2), b = A(1, 2);
  Eigen::Matrix3d X;  // A S
  X.row(0) = S.row(0) + a * S.row(2);
  X.row(1) = S.row(1) + b * S.row(2);
  X.row(2) = S.row(2);
  Eigen::Matrix3d P;  // (A S) A'
  P.col(0) = X.col(0) + a * X.col(2);
  P.col(1) = X.col(1) + b * X.col(2);
  P.col(2) = X.col(2);
  return P;
}

inline Prediction predict(const Linearization& lin, int t, const FilterState& st) {
  const Eigen::Matrix3d& ABL = lin.ABL[t];
  return {ABL * st.M * ABL.transpose(), unicycle_congruence(lin.A[t], st.Sigma) + lin.BQB[t]};
}

// What step t sees from S_t: a landmark is in view where it is p-visible (000 IV-C) and, with occluders, not
// hidden (docs/model.md, Line of sight). The sight test is built at the first landmark whose clearance does not
// decide. `S` must outlive it.
class StepView {
 public:
  StepView(const Linearization& lin, int t, const Eigen::Matrix3d& S)
      : lin_(lin),
        t_(t),
        S_(S),
        p_visible_(S.topLeftCorner<2, 2>(), lin.x[t].head<2>(), lin.c, lin.view),
        occluded_(lin.occluders && !lin.occluders->empty()) {}
  // A landmark `dz` above the sensor; `known`: its clearances from this trajectory's steps (may be null).
  // a_t = c sqrt(lambda_max(S_t^pos)) (000 eq. 16): the ellipse's major semi-axis, computed once for the
  // view's tests and the guarantee (the same doubles as deviation_bound).
  double a() const { return p_visible_.major(); }
  bool sees(const Eigen::Vector2d& l, double dz, const LandmarkSight* known) const {
    if (!(dz != lin_.dz ? p_visible_(l, lin_.view_at(dz)) : p_visible_(l))) return false;
    return !hidden(l, dz, known);
  }

 private:
  // docs/model.md, Line of sight: a clearance below 0 blocks every ellipse, one above its major semi-axis none.
  bool hidden(const Eigen::Vector2d& l, double dz, const LandmarkSight* known) const {
    if (!occluded_) return false;
    const float clearance = known ? known->at(t_) : std::numeric_limits<float>::quiet_NaN();
    if (clearance < 0.0f) return true;
    if (p_visible_.major() < clearance) return false;
    const double h_s = lin_.profile.sensor_height;
    if (!sight_) sight_.emplace(*lin_.occluders, S_.topLeftCorner<2, 2>(), lin_.x[t_].head<2>(), lin_.c, h_s);
    return sight_->blocked(l, h_s + dz);
  }
  const Linearization& lin_;
  int t_;
  const Eigen::Matrix3d& S_;
  VisibilityTest p_visible_;
  bool occluded_;
  mutable std::optional<SightTest> sight_;
};

// One step t >= 1 of 001 Alg. 1. Returns S_t (known before z_t) and advances `st` to t.
// The landmarks are observed where in view from S_t (StepView), in ascending index order;
// the indices of the visible ones (extra: -1) go to `visible` when it is given, and a_t of S_t to `a`.
inline Eigen::Matrix3d decoupled_step(const Linearization& lin, int t, FilterState& st, const StepLandmarks& set,
                                      std::vector<int>* visible, double* a = nullptr) {
  const Prediction pred = predict(lin, t, st);
  const Eigen::Matrix3d& Mbar = pred.Mbar;
  const Eigen::Matrix3d& Sbar = pred.Sbar;
  const Eigen::Matrix3d S = pred.S();
  const StepView view(lin, t, S);
  const bool own_heights = !set.dz.empty();
  // The landmarks in view first: a sensor that needs min_visible of them for a fix observes none when
  // fewer are in view (docs/model.md, Line of sight).
  thread_local std::vector<std::pair<int, double>> in_view;  // index (-1: extra), height above the sensor
  in_view.clear();
  auto consider = [&](int i) {
    if (i == set.skip[0] || i == set.skip[1]) return;
    const double dz = own_heights ? set.dz[i] : lin.dz;
    if (view.sees(set.landmarks[i], dz, set.sight.empty() ? nullptr : set.sight[i])) in_view.emplace_back(i, dz);
  };
  if (set.near) {
    for (int slot : (*set.near)[t]) consider(set.index_of_slot[slot]);
  } else if (set.grid) {
    thread_local std::vector<int> near;
    set.grid->near(lin.x[t].head<2>(), near);
    for (int i : near) consider(i);
  } else {
    for (int i = 0; i < static_cast<int>(set.landmarks.size()); ++i) consider(i);
  }
  if (set.extra && view.sees(*set.extra, lin.dz, nullptr)) in_view.emplace_back(-1, lin.dz);
  if (a) *a = view.a();
  st.seen = static_cast<int>(in_view.size());
  Eigen::Matrix3d Sigma = Sbar;
  if (st.seen >= lin.profile.min_visible)
    for (const auto& [i, dz] : in_view) {
      observe(lin, t, i < 0 ? *set.extra : set.landmarks[i], dz, Sigma);
      if (visible) visible->push_back(i);
    }
  Sigma = 0.5 * (Sigma + Sigma.transpose()).eval();
  st.M = Mbar + (Sbar - Sigma);  // M_t = Mbar_t + K_t H_t Sbar_t
  st.M = 0.5 * (st.M + st.M.transpose()).eval();
  st.Sigma = Sigma;
  return S;
}

struct AprioriResult {
  std::vector<Eigen::Matrix3d> S;         // S_0..S_T
  std::vector<double> a;                  // a_t = c sqrt(lambda_max(S_t^pos))
  std::vector<std::vector<int>> visible;  // observed landmark indices per step (when recorded)
  std::vector<int> seen;                  // landmarks p-visible per step (observed when min_visible are)
  int t_max = -1;                         // 000 eq. 17
  // A lane: entry_carry per step (docs/model.md, Free navigation); empty for a drawn route.
  std::vector<double> carry;
};

// How far a lane's filter covariance after step t leaves its entry covariance: lambda_max(W Sigma W) / mu,
// W = diag(entry_sd)^-1 (above 1: it leaves it). 0 for a drawn route and at t = 0, where it starts.
inline double entry_carry(const Linearization& lin, int t, const Eigen::Matrix3d& Sigma) {
  if (lin.area < 0 || t == 0) return 0.0;
  const Eigen::Vector3d w = lin.entry_sd.cwiseInverse();
  const Eigen::Matrix3d white = w.asDiagonal() * Sigma * w.asDiagonal();
  // A whitened covariance is well scaled: the closed form is as exact as the iteration here, and cheaper.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(white, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()[2] / lin.entry_scale;
}

// entry_carry where it may exceed 1, else 0 (the same guarantee_bound): the whitened covariance's trace bounds
// its largest eigenvalue, so most steps of a placement's trials need no eigenvalues.
inline double entry_carry_above_one(const Linearization& lin, int t, const Eigen::Matrix3d& Sigma) {
  if (lin.area < 0 || t == 0) return 0.0;
  const Eigen::Vector3d w = lin.entry_sd.cwiseInverse();
  const double trace = Sigma(0, 0) * w[0] * w[0] + Sigma(1, 1) * w[1] * w[1] + Sigma(2, 2) * w[2] * w[2];
  return trace <= lin.entry_scale ? 0.0 : entry_carry(lin, t, Sigma);
}

// What the guarantee compares with d_max at step t: a_t, and on a lane d_max sqrt(carry) where larger, so
// that one comparison says both (a lane whose filter covariance leaves the entry covariance fails there).
inline double guarantee_bound(const Linearization& lin, int t, double a, double carry) {
  return carry > 1.0 ? std::max(a, lin.d_max[t] * std::sqrt(carry)) : a;
}

// Whether the guarantee holds at step t: a_t <= d_max(x*_t) (000 eq. 16), and from t = 1 at least
// min_visible landmarks p-visible (x*_0 observes nothing).
inline bool step_holds(int t, double a, double d_max, int seen, int min_visible) {
  return a <= d_max && (t == 0 || seen >= min_visible);
}

// t_max: the largest t at which the guarantee holds at every s <= t (000 eq. 17); -1 if it fails at t = 0.
// `seen` (may be empty: no count required) and min_visible as in step_holds.
int t_max(const std::vector<double>& a, const std::vector<double>& d_max, const std::vector<int>& seen = {},
          int min_visible = 0);

// 001 Alg. 1 over the whole trajectory; `dz` as in StepLandmarks.
AprioriResult apriori_covariances(const Linearization& lin, std::span<const Eigen::Vector2d> landmarks,
                                  bool record_visible = false, std::span<const double> dz = {});

// The joint recursion J_t = F_t J_{t-1} F_t' + G_t blockdiag(Q, R_t) G_t' (000 eq. 14-15, 001 eq. 20-23).
AprioriResult apriori_covariances_joint(const Linearization& lin, std::span<const Eigen::Vector2d> landmarks,
                                        bool record_visible = false, std::span<const double> dz = {});

}  // namespace waymark::estimation
