#include "core/montecarlo/linear_loop.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>

#include "core/estimation/apriori.hpp"
#include "core/montecarlo/inside_probability.hpp"

namespace waymark::montecarlo {

LinearLoop make_linear_loop(const estimation::Linearization& lin, std::span<const Eigen::Vector2d> landmarks,
                            std::span<const double> dz) {
  using Eigen::MatrixXd;
  LinearLoop out;
  const int T = lin.T();
  const auto apriori = estimation::apriori_covariances(lin, landmarks, true, dz);
  const int per = model::measurement_rows(lin.sensor, lin.profile);
  double gamma = inside_probability(apriori.S[0].topLeftCorner<2, 2>(), lin.d_max[0]);
  out.row_begin.assign(1, 0);
  out.row_begin.push_back(0);  // t = 0: no measurement
  Eigen::Matrix3d Sigma = lin.Sigma0;
  for (int t = 1; t <= T; ++t) {
    gamma += inside_probability(apriori.S[t].topLeftCorner<2, 2>(), lin.d_max[t]);
    const Eigen::Matrix3d& A = lin.A[t];
    const estimation::Matrix32& B = lin.B[t];
    const Eigen::Matrix3d Sbar = A * Sigma * A.transpose() + B * lin.Q * B.transpose();  // 001 Alg. 1 line 3
    const auto& vis = apriori.visible[t];
    const int m = per * static_cast<int>(vis.size());
    if (m == 0) {
      Sigma = Sbar;
      out.row_begin.push_back(static_cast<int>(out.rows.size()));
      continue;
    }
    MatrixXd H(m, 3);
    Eigen::VectorXd Rdiag(m);
    for (size_t i = 0; i < vis.size(); ++i) {
      const int j = vis[i];
      const auto meas =
          model::measurement_jacobian(lin.sensor, lin.profile, lin.x[t], landmarks[j], dz.empty() ? lin.dz : dz[j]);
      H.middleRows(per * static_cast<int>(i), per) = meas.H.topRows(per);
      Rdiag.segment(per * static_cast<int>(i), per) = meas.r.head(per);
    }
    const MatrixXd Sinn = H * Sbar * H.transpose() + MatrixXd(Rdiag.asDiagonal());
    const MatrixXd K = Sinn.ldlt().solve(H * Sbar).transpose();  // K = Sbar H' Sinn^-1 (001 Alg. 1)
    Sigma = (Eigen::Matrix3d::Identity() - K * H) * Sbar;
    Sigma = 0.5 * (Sigma + Sigma.transpose()).eval();
    for (int r = 0; r < m; ++r) {
      LinearLoop::Row row;
      row.h = H.row(r).transpose();
      row.k = K.col(r);
      row.sqrt_r = std::sqrt(Rdiag[r]);
      row.landmark = vis[r / per];
      row.row = r % per;
      out.rows.push_back(row);
    }
    out.row_begin.push_back(static_cast<int>(out.rows.size()));
  }
  out.gamma = gamma / (T + 1.0);
  for (double a : apriori.a) out.widest_ellipse = std::max(out.widest_ellipse, a);
  return out;
}

}  // namespace waymark::montecarlo
