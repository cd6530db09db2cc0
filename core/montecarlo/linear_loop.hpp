#pragma once
// The control variate's linearized closed loop (001; docs/model.md, Control variate), run beside every
// episode on the same draws: with e the true and f the estimated deviation from x*,
//   e_t  = A_t e_{t-1} + B_t L_t f_{t-1} + V_t m_t
//   f_t- = (A_t + B_t L_t) f_{t-1}
//   f_t  = f_t- + K_t (H_t e_t + n_t - H_t f_t-)
// with the a-priori gains K_t, H_t of the p-visible set, so that Cov(e_t) = S_t exactly and the share of
// steps with ||e_t^pos|| <= d_max(t) has the known mean gamma.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/estimation/linearization.hpp"

namespace waymark::montecarlo {

struct LinearLoop {
  // One measurement row of one p-visible landmark at one step: n_t's entry is sqrt_r times a standard normal,
  // the episode's own draw for (landmark, row) when the real loop measured it at that step.
  struct Row {
    Eigen::Vector3d h = Eigen::Vector3d::Zero();  // the row of H_t
    Eigen::Vector3d k = Eigen::Vector3d::Zero();  // the column of K_t
    double sqrt_r = 0.0;
    int landmark = 0;
    int row = 0;
  };
  std::vector<int> row_begin;  // CSR over t = 0..T (t = 0 has none)
  std::vector<Row> rows;
  double gamma = 1.0;           // (1 / (T + 1)) sum_t P(||N(0, S_t^pos)|| <= d_max(t))
  double widest_ellipse = 0.0;  // max_t a_t: the gains depend on no landmark farther than this plus the view
};

// `dz`: each landmark's height above the sensor; empty: all at lin.dz.
LinearLoop make_linear_loop(const estimation::Linearization& lin, std::span<const Eigen::Vector2d> landmarks,
                            std::span<const double> dz = {});

}  // namespace waymark::montecarlo
