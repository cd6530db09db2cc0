#include "core/estimation/apriori.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

namespace waymark::estimation {

int t_max(const std::vector<double>& a, const std::vector<double>& d_max, const std::vector<int>& seen,
          int min_visible) {
  const int need = seen.empty() ? 0 : min_visible;
  for (size_t t = 0; t < a.size(); ++t)
    if (!step_holds(static_cast<int>(t), a[t], d_max[t], need > 0 ? seen[t] : 0, need)) return static_cast<int>(t) - 1;
  return static_cast<int>(a.size()) - 1;
}

AprioriResult apriori_covariances(const Linearization& lin, std::span<const Eigen::Vector2d> landmarks,
                                  bool record_visible, std::span<const double> dz) {
  const int T = lin.T();
  AprioriResult r;
  r.S.resize(T + 1);
  r.a.resize(T + 1);
  r.seen.assign(T + 1, 0);
  if (record_visible) r.visible.resize(T + 1);
  FilterState st = FilterState::initial(lin);
  r.S[0] = st.Sigma + st.M;
  r.a[0] = deviation_bound(r.S[0], lin.c);
  const PointGrid grid(landmarks, std::max(reach(lin, dz), 1e-3));
  const StepLandmarks set{landmarks, &grid, {-1, -1}, nullptr, dz};
  const bool lane = lin.area >= 0;
  if (lane) r.carry.assign(T + 1, 0.0);
  for (int t = 1; t <= T; ++t) {
    r.S[t] = decoupled_step(lin, t, st, set, record_visible ? &r.visible[t] : nullptr);
    r.a[t] = deviation_bound(r.S[t], lin.c);
    r.seen[t] = st.seen;
    if (lane) r.carry[t] = entry_carry(lin, t, st.Sigma);
  }
  if (lane) {
    std::vector<double> bound(T + 1);
    for (int t = 0; t <= T; ++t) bound[t] = guarantee_bound(lin, t, r.a[t], r.carry[t]);
    r.t_max = t_max(bound, lin.d_max, r.seen, lin.profile.min_visible);
  } else {
    r.t_max = t_max(r.a, lin.d_max, r.seen, lin.profile.min_visible);
  }
  return r;
}

AprioriResult apriori_covariances_joint(const Linearization& lin, std::span<const Eigen::Vector2d> landmarks,
                                        bool record_visible, std::span<const double> dz) {
  auto dz_of = [&](size_t i) { return dz.empty() ? lin.dz : dz[i]; };
  using Eigen::MatrixXd;
  const int T = lin.T();
  AprioriResult r;
  r.S.resize(T + 1);
  r.a.resize(T + 1);
  r.seen.assign(T + 1, 0);
  if (record_visible) r.visible.resize(T + 1);
  Eigen::Matrix<double, 6, 6> J = Eigen::Matrix<double, 6, 6>::Zero();
  J.topLeftCorner<3, 3>() = lin.Sigma0;
  Eigen::Matrix3d Sigma = lin.Sigma0;  // the filter's posterior, needed for K_t
  r.S[0] = J.topLeftCorner<3, 3>();
  r.a[0] = deviation_bound(r.S[0], lin.c);
  std::vector<int> vis;
  for (int t = 1; t <= T; ++t) {
    const Eigen::Matrix3d& A = lin.A[t];
    const Matrix32& B = lin.B[t];
    const Matrix32& V = B;
    const Eigen::Matrix3d BL = B * lin.L[t];
    // S_t: the upper-left block of the prediction, independent of K_t (docs/model.md pitfalls).
    Eigen::Matrix<double, 3, 6> top;
    top << A, BL;
    const Eigen::Matrix3d S = top * J * top.transpose() + V * lin.Q * V.transpose();
    vis.clear();
    const VisibilityTest p_visible(S.topLeftCorner<2, 2>(), lin.x[t].head<2>(), lin.c, lin.view);
    const std::optional<SightTest> sight = sight_test(lin, S, t);
    for (size_t i = 0; i < landmarks.size(); ++i)
      if (p_visible(landmarks[i], lin.view_at(dz_of(i))) &&
          !(sight && sight->blocked(landmarks[i], lin.profile.sensor_height + dz_of(i))))
        vis.push_back(static_cast<int>(i));
    r.seen[t] = static_cast<int>(vis.size());
    if (r.seen[t] < lin.profile.min_visible) vis.clear();  // no fix from fewer (docs/model.md, Line of sight)
    const int rows = model::measurement_rows(lin.sensor, lin.profile);
    const int m = rows * static_cast<int>(vis.size());
    MatrixXd H(m, 3);
    Eigen::VectorXd Rdiag(m);
    for (size_t k = 0; k < vis.size(); ++k) {
      const auto meas =
          model::measurement_jacobian(lin.sensor, lin.profile, lin.x[t], landmarks[vis[k]], dz_of(vis[k]));
      H.middleRows(rows * k, rows) = meas.H.topRows(rows);
      Rdiag.segment(rows * k, rows) = meas.r.head(rows);
    }
    const Eigen::Matrix3d Sbar = A * Sigma * A.transpose() + V * lin.Q * V.transpose();
    MatrixXd K = MatrixXd::Zero(3, m);
    if (m > 0) {
      const MatrixXd Sinn = H * Sbar * H.transpose() + MatrixXd(Rdiag.asDiagonal());
      K = Sinn.ldlt().solve(H * Sbar).transpose();  // K = Sbar H' Sinn^-1, Sinn symmetric
      Sigma = (Eigen::Matrix3d::Identity() - K * H) * Sbar;
      Sigma = 0.5 * (Sigma + Sigma.transpose()).eval();
    } else {
      Sigma = Sbar;
    }
    const Eigen::Matrix3d KHA = K * H * A;
    Eigen::Matrix<double, 6, 6> F;
    F << A, BL, KHA, A + BL - KHA;
    MatrixXd G = MatrixXd::Zero(6, 2 + m);
    G.topLeftCorner(3, 2) = V;
    G.bottomLeftCorner(3, 2) = K * H * V;
    G.bottomRightCorner(3, m) = K;  // K W_t, W_t = I
    Eigen::VectorXd noise(2 + m);
    noise << lin.Q.diagonal(), Rdiag;
    J = F * J * F.transpose() + G * noise.asDiagonal() * G.transpose();
    J = 0.5 * (J + J.transpose()).eval();
    r.S[t] = J.topLeftCorner<3, 3>();
    r.a[t] = deviation_bound(r.S[t], lin.c);
    if (record_visible) r.visible[t] = vis;
  }
  r.t_max = t_max(r.a, lin.d_max, r.seen, lin.profile.min_visible);
  return r;
}

}  // namespace waymark::estimation
