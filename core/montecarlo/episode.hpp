#pragma once
// One episode of the true non-linear closed loop (000 V-B; docs/model.md, Monte Carlo validation):
// the true state under sampled motion noise, measurements of the landmarks truly in view, an EKF
// linearized at its own estimate, and the LQR feedback on the EKF mean.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "core/base/cancel.hpp"
#include "core/estimation/linearization.hpp"
#include "core/estimation/point_grid.hpp"
#include "core/montecarlo/linear_loop.hpp"
#include "core/montecarlo/rng.hpp"

namespace waymark::montecarlo {

// What one trajectory needs for its episodes, computed once per run: the noise factors and, per step,
// the landmarks near x*_t (a superset of those in view while the robot stays within `margin` of x*_t).
struct EpisodeModel {
  const estimation::Linearization* lin = nullptr;
  std::span<const Eigen::Vector2d> landmarks;
  std::vector<model::Annulus> views;                      // per landmark, its field of view
  Eigen::Matrix2d Q_chol = Eigen::Matrix2d::Zero();       // Q = Q_chol Q_chol'
  Eigen::Matrix3d Sigma0_chol = Eigen::Matrix3d::Zero();  // Sigma_0 likewise
  double margin = 0.5;                                    // m
  std::vector<int> near_begin;                            // CSR over t = 0..T
  std::vector<int> near;
  // Beside `near`: the occluder edge that blocks the landmark from x*_t by the plain rule (-1: none), tried
  // first from the true position nearby, where the same edge mostly blocks it too.
  std::vector<int> near_blocker;
  // What the loop reads of landmark j at every step, side by side: position, squared view radii, height
  // above the sensor, and whether a row is undefined straight overhead.
  struct Seen {
    double x = 0.0, y = 0.0, r_min2 = 0.0, r_max2 = 0.0, dz = 0.0;
    bool visible = false;  // r_max > 0
    bool singular = false;
  };
  std::vector<Seen> seen;
  estimation::PointGrid grid;  // all landmarks, radius the widest view: for a robot off its path
  LinearLoop linear;           // the control variate's loop; empty: none is run
  // Per step t, (dt cos theta*_{t-1}, dt sin theta*_{t-1}, v*_t): A_t and B_t of the differential drive in
  // three numbers (checked against the linearization's own matrices when the model is made; where they
  // differ, `motion` is empty and the loop reads A_t and B_t).
  std::vector<Eigen::Vector3d> motion;
};

// `dz`: each landmark's height above the sensor; empty: all at lin.dz. `control_variate`: also prepare
// the linearized loop that runs beside every episode (docs/model.md, Control variate).
EpisodeModel make_episode_model(const estimation::Linearization& lin, std::span<const Eigen::Vector2d> landmarks,
                                std::span<const double> dz = {}, bool control_variate = false);

// A deviation beyond this (m), or any non-finite number, ends the episode as diverged.
inline constexpr double divergence_deviation = 1e6;

struct EpisodeOutcome {
  int inside = 0;              // steps t in 0..T with ||x_t^pos - x*_t^pos|| <= d_max(x*_t)
  int diverged_at = -1;        // the step where the loop diverged, -1 if it did not
  int inside_linear = 0;       // the same count of the linearized loop on the same draws (0 when none ran)
  double max_deviation = 0.0;  // the largest ||x_t^pos - x*_t^pos|| of the episode (infinite when it diverged)
};

// chi-square with 3 degrees of freedom, its 99.9% quantile: a NEES above it is an inconsistent filter.
inline constexpr double nees_q999_3dof = 16.266236196238;

// What one episode did at each step t = 0..T, recorded only when asked for (validate --diagnose): the
// quantities that tell a filter gone inconsistent from a robot gone blind.
struct EpisodeProbe {
  std::vector<float> deviation;        // ||x_t^pos - x*_t^pos||
  std::vector<float> nees;             // (x_t - mu_t)' Sigma_t^-1 (x_t - mu_t), heading wrapped
  std::vector<float> heading_error;    // wrap(theta_t - theta*_t)
  std::vector<std::uint16_t> in_view;  // landmarks truly in view of the true position at t
  int steps = 0;                       // steps recorded (fewer than T + 1 when the episode diverged)
  // Every landmark update: the landmark's true horizontal distance and whether the update turned a
  // consistent filter (NEES at most the 99.9% quantile) into an inconsistent one.
  struct Update {
    float range = 0.0f;
    bool broke = false;
  };
  std::vector<Update> updates;
};

// Runs one episode; adds 1 to misses[t] for every step outside d_max (a diverged episode misses every
// step from its divergence on). Polls `cancel` every few dozen steps and throws base::Cancelled. With
// `fresh` and a model with its linear loop, the linearized loop runs beside it on the same draws, and
// `fresh` gives the draws the real loop did not make (landmarks the plan counts but the robot missed).
EpisodeOutcome run_episode(const EpisodeModel& model, Rng& rng, std::span<std::uint32_t> misses,
                           const base::CancelToken* cancel, EpisodeProbe* probe = nullptr, Rng* fresh = nullptr);

}  // namespace waymark::montecarlo
