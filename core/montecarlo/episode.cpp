#include "core/montecarlo/episode.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "core/model/angles.hpp"
#include "core/model/sensor.hpp"

namespace waymark::montecarlo {
namespace {

// A lower-triangular factor of a covariance that may be only semi-definite (a zero noise term).
template <int N>
Eigen::Matrix<double, N, N> chol_factor(const Eigen::Matrix<double, N, N>& S) {
  Eigen::LDLT<Eigen::Matrix<double, N, N>> ldlt(S);
  const Eigen::Matrix<double, N, 1> d = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt();
  Eigen::Matrix<double, N, N> Lf = ldlt.matrixL();
  Eigen::Matrix<double, N, N> out = ldlt.transpositionsP().transpose() * (Lf * d.asDiagonal());
  return out;
}

constexpr int cancel_poll_steps = 64;  // ~10 us of work between polls, far inside the 50 ms bound

// cos and sin of b from those of a, for |b - a| <= 0.25: the angle-sum formulas with cos and sin of the
// difference by their Taylor series to the 12th and 13th power (the next terms are below 1e-17), one libm
// call fewer where the estimate's heading is close to the true one.
inline void sincos_near(double b, double a, double ca, double sa, double& cb, double& sb) {
  const double d = b - a;
  if (!(std::abs(d) <= 0.25)) {
    cb = std::cos(b), sb = std::sin(b);
    return;
  }
  const double d2 = d * d;
  const double cd =
      1.0 + d2 * (-1.0 / 2 +
                  d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320 + d2 * (-1.0 / 3628800 + d2 / 479001600.0)))));
  const double sd =
      d * (1.0 + d2 * (-1.0 / 6 +
                       d2 * (1.0 / 120 +
                             d2 * (-1.0 / 5040 + d2 * (1.0 / 362880 + d2 * (-1.0 / 39916800 + d2 / 6227020800.0))))));
  cb = ca * cd - sa * sd;
  sb = sa * cd + ca * sd;
}

// atan2(y, x), by the series of atan(y / x) where the angle is below 0.1 rad (the usual case: the predicted
// and the true direction of a landmark differ little), the next term below 1e-20; else libm.
inline double small_atan2(double y, double x) {
  if (!(x > 0.0 && std::abs(y) <= 0.1 * x)) return std::atan2(y, x);
  const double z = y / x, z2 = z * z;
  double s = 1.0 / 17;
  for (double k : {15.0, 13.0, 11.0, 9.0, 7.0, 5.0, 3.0}) s = 1.0 / k - z2 * s;
  return z * (1.0 - z2 * s);
}

bool finite3(const Eigen::Vector3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// One scalar EKF update of (mu, Sigma) with the row h, innovation y and noise variance r > 0:
// Sigma - (Sigma h')(Sigma h')' / s, a symmetric rank-one downdate (the Joseph form with the optimal gain
// equals it; the step symmetrises Sigma once all its rows are in).
inline void scalar_update(const Eigen::Vector3d& h, double y, double r, Eigen::Vector3d& mu, Eigen::Matrix3d& Sigma) {
  const Eigen::Vector3d Sh = Sigma * h;
  const double s = std::max(h.dot(Sh), 0.0) + r;  // at least r even where rounding left Sigma indefinite
  const Eigen::Vector3d k = Sh / s;
  mu += k * y;
  Sigma.noalias() -= k * Sh.transpose();
}

// A standard normal the real loop drew for one row of one landmark at the current step.
struct Draw {
  int landmark = 0, row = 0;
  double xi = 0.0;
};

}  // namespace

EpisodeModel make_episode_model(const estimation::Linearization& lin, std::span<const Eigen::Vector2d> landmarks,
                                std::span<const double> dz, bool control_variate) {
  EpisodeModel m;
  m.lin = &lin;
  m.landmarks = landmarks;
  double widest = 0.0;
  for (size_t j = 0; j < landmarks.size(); ++j) {
    const double h = dz.empty() ? lin.dz : dz[j];
    const auto v = lin.view_at(h);
    m.views.push_back(v);
    widest = std::max(widest, v.r_max);
    // Whatever the visibility rule, a row undefined at r = 0 is never evaluated there.
    m.seen.push_back({landmarks[j].x(), landmarks[j].y(), v.r_min * v.r_min, v.r_max * v.r_max, h, v.r_max > 0.0,
                      model::singular_at_zero(lin.sensor, h)});
  }
  m.Q_chol = chol_factor<2>(lin.Q);
  m.Sigma0_chol = chol_factor<3>(lin.Sigma0);
  // The landmarks near each x*_t from a grid: O(steps) where a scan of every landmark is O(steps x landmarks).
  const estimation::PointGrid near_path(landmarks, std::max(widest + m.margin, 1e-3));
  m.grid = estimation::PointGrid(landmarks, std::max(widest, 1e-3));
  m.near_begin.reserve(lin.x.size() + 1);
  std::vector<int> near;
  for (const auto& xs : lin.x) {
    m.near_begin.push_back(static_cast<int>(m.near.size()));
    near_path.near(xs.head<2>(), near);
    m.near.insert(m.near.end(), near.begin(), near.end());
  }
  m.near_begin.push_back(static_cast<int>(m.near.size()));
  m.near_blocker.assign(m.near.size(), -1);
  if (lin.occluders && !lin.occluders->empty())
    for (size_t t = 0; t < lin.x.size(); ++t)
      for (int i = m.near_begin[t]; i < m.near_begin[t + 1]; ++i) {
        const int j = m.near[static_cast<size_t>(i)];
        m.near_blocker[static_cast<size_t>(i)] = lin.occluders->blocking_edge(
            lin.x[t].head<2>(), lin.profile.sensor_height, landmarks[j], lin.profile.sensor_height + m.seen[j].dz);
      }
  if (control_variate) {
    m.linear = make_linear_loop(lin, landmarks, dz);
    m.motion.assign(lin.x.size(), Eigen::Vector3d::Zero());
    for (int t = 1; t <= lin.T(); ++t) {
      const double dt = lin.profile.dt, c = std::cos(lin.x[t - 1][2]), s = std::sin(lin.x[t - 1][2]);
      const double v = lin.u[t][0];
      m.motion[t] = Eigen::Vector3d(dt * c, dt * s, v);
      Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
      A(0, 2) = -dt * v * s, A(1, 2) = dt * v * c;
      estimation::Matrix32 B = estimation::Matrix32::Zero();
      B(0, 0) = dt * c, B(1, 0) = dt * s, B(2, 1) = dt;
      if (!((A - lin.A[t]).cwiseAbs().maxCoeff() <= 1e-12 && (B - lin.B[t]).cwiseAbs().maxCoeff() <= 1e-12)) {
        m.motion.clear();
        break;
      }
    }
  }
  return m;
}

namespace {

// One episode in its stages (docs/model.md, Monte Carlo validation), each step in this order: the control (LQR on
// the EKF mean), the true motion with sampled noise, the EKF's prediction, the detections from where the robot
// truly is and their updates, and the score; beside it, on the same draws, the linearized loop (the control
// variate). The random numbers are drawn in that order, so an episode's seed gives its whole run.
class Episode {
 public:
  Episode(const EpisodeModel& model, Rng& rng, std::span<std::uint32_t> misses, EpisodeProbe* probe, Rng* fresh)
      : model_(model), lin_(*model.lin), prof_(lin_.profile), rng_(rng), misses_(misses), probe_(probe),
        fresh_(fresh), T_(lin_.T()),
        occluders_(lin_.occluders && !lin_.occluders->empty() ? lin_.occluders.get() : nullptr),
        cv_(fresh && !model.linear.row_begin.empty()),
        planar_rows_(lin_.sensor == model::SensorType::range || lin_.sensor == model::SensorType::bearing ||
                     lin_.sensor == model::SensorType::range_bearing),
        has_range_(lin_.sensor != model::SensorType::bearing), has_bearing_(lin_.sensor != model::SensorType::range),
        var_r_(prof_.sigma_r * prof_.sigma_r), var_b_(prof_.sigma_b * prof_.sigma_b) {}

  EpisodeOutcome run(const base::CancelToken* cancel) {
    start();
    for (int t = 1; t <= T_; ++t) {
      if (t % cancel_poll_steps == 0) base::check(cancel);
      draws_.clear();
      const Eigen::Vector2d mnoise = model_.Q_chol * Eigen::Vector2d(rng_.normal(), rng_.normal());
      if (alive_) {
        const model::Control u = control(t);
        // Both the true motion and the prediction turn from the estimate's heading: one cos and sin.
        const double c_mu = std::cos(mu_[2]), s_mu = std::sin(mu_[2]);
        move(u, mnoise, c_mu, s_mu);
        predict(u, c_mu, s_mu);
        measure(t);
        score(t);
      }
      if (cv_) linear_step(t, mnoise);
      if (!alive_ && !cv_) break;
    }
    if (alive_) out_.max_deviation = std::sqrt(max_dev2_);
    return out_;
  }

 private:
  // t = 0: x_0 ~ N(x*_0, Sigma_0), the filter starts at mu_0 = x*_0 with Sigma_0 (so M_0 = 0, docs/model.md); the
  // linearized loop at e_0 = x_0 - x*_0, f_0 = 0 (docs/model.md, Control variate).
  void start() {
    const Eigen::Vector3d n3(rng_.normal(), rng_.normal(), rng_.normal());
    x_ = lin_.x[0] + model_.Sigma0_chol * n3;
    mu_ = lin_.x[0];
    Sigma_ = lin_.Sigma0;
    e_lin_ = model_.Sigma0_chol * n3;
    f_lin_ = Eigen::Vector3d::Zero();
    if (cv_) count_linear(0);
    if (probe_) {
      probe_->deviation.assign(T_ + 1, 0.0f);
      probe_->nees.assign(T_ + 1, 0.0f);
      probe_->heading_error.assign(T_ + 1, 0.0f);
      probe_->in_view.assign(T_ + 1, 0);
      probe_->steps = 0;
      probe_->updates.clear();
    }
    count(0);
  }

  // LQR on the EKF mean: u_t = u*_t + L_t (mu_{t-1} - x*_{t-1}), heading difference wrapped (docs/model.md, LQR).
  model::Control control(int t) const {
    Eigen::Vector3d e = mu_ - lin_.x[t - 1];
    e[2] = model::wrap_angle(e[2]);
    return lin_.u[t] + lin_.L[t] * e;
  }

  // The true state through the non-linear model with sampled noise m ~ N(0, Q) (docs/model.md, reference robot).
  void move(const model::Control& u, const Eigen::Vector2d& mnoise, double c_mu, double s_mu) {
    const double dt = prof_.dt, v = u[0] + mnoise[0];
    double c, s;
    sincos_near(x_[2], mu_[2], c_mu, s_mu, c, s);
    x_ = Eigen::Vector3d(x_[0] + dt * v * c, x_[1] + dt * v * s, x_[2] + dt * (u[1] + mnoise[1]));
  }

  // EKF prediction, linearized at its own estimate mu_{t-1} with the applied control: f, A = df/dx and B = V =
  // df/dm of model/motion.hpp written out with one cos/sin (the compiler cannot share libm calls).
  void predict(const model::Control& u, double c, double s) {
    const double dt = prof_.dt;
    // A = I + a e_3' with a = (-dt v s, dt v c, 0): A Sigma A' by two rank-one row/column updates.
    const double a0 = -dt * u[0] * s, a1 = dt * u[0] * c;
    Eigen::Matrix3d AS = Sigma_;
    AS.row(0) += a0 * Sigma_.row(2);
    AS.row(1) += a1 * Sigma_.row(2);
    Sigma_ = AS;
    Sigma_.col(0) += a0 * AS.col(2);
    Sigma_.col(1) += a1 * AS.col(2);
    // + B Q B' with B = [dt c, 0; dt s, 0; 0, dt].
    const Eigen::Vector3d b0(dt * c, dt * s, 0.0), b1(0.0, 0.0, dt);
    Sigma_.noalias() += (lin_.Q(0, 0) * b0) * b0.transpose() + (lin_.Q(1, 1) * b1) * b1.transpose();
    Sigma_.noalias() += (lin_.Q(0, 1) * b0) * b1.transpose() + (lin_.Q(1, 0) * b1) * b0.transpose();
    mu_ = Eigen::Vector3d(mu_[0] + dt * u[0] * c, mu_[1] + dt * u[0] * s, mu_[2] + dt * u[1]);
  }

  // The landmarks truly in view of the true position. Stacked EKF update, linearized once at the prediction
  // mu_bar and applied row by row (R diagonal): each row's innovation is taken against the linearized prediction
  // h(mu_bar) + H (mu - mu_bar), which equals the stacked update exactly. A sensor that needs min_visible
  // landmarks for a fix gives none from fewer (docs/model.md, Line of sight): the detections are gathered first.
  // Otherwise each is applied as it is found.
  void measure(int t) {
    mu_bar_ = mu_;
    nees_now_ = std::numeric_limits<double>::quiet_NaN();  // the prediction moved the state
    const int need = prof_.min_visible;
    detected_.clear();
    seen_ = 0;
    auto observe = [&](int j, int blocker) {
      if (!detect(j, blocker)) return;
      ++seen_;
      if (need > 1)
        detected_.push_back(j);
      else
        update(j);
    };
    const double dev2 = (x_.head<2>() - lin_.x[t].head<2>()).squaredNorm();
    if (dev2 <= model_.margin * model_.margin) {
      for (int i = model_.near_begin[t]; i < model_.near_begin[t + 1]; ++i)
        observe(model_.near[i], model_.near_blocker[i]);
    } else {
      model_.grid.near(x_.head<2>(), off_path_);  // off its path: the landmarks near where it truly is
      for (int j : off_path_) observe(j, -1);
    }
    if (need > 1 && seen_ >= need)
      for (int j : detected_) update(j);
    Sigma_ = 0.5 * (Sigma_ + Sigma_.transpose()).eval();
  }

  // Whether landmark j is detected from where the robot truly is; blocker: the edge to try first (-1: none).
  bool detect(int j, int blocker) {
    const EpisodeModel::Seen& lm = model_.seen[j];
    // True visibility: the landmark's horizontal distance from the true position (docs/model.md, Monte Carlo).
    const double dx = lm.x - x_[0], dy = lm.y - x_[1], d2 = dx * dx + dy * dy;
    if (!lm.visible || d2 > lm.r_max2 || d2 < lm.r_min2) return false;
    // The sight line from where the robot truly is (docs/model.md, Line of sight), then the detector, which
    // misses a landmark in view with probability 1 - p_detect (no draw when it never misses).
    const double h_s = prof_.sensor_height;
    if (occluders_ && occluders_->blocks(x_.head<2>(), h_s, model_.landmarks[j], h_s + lm.dz, blocker)) return false;
    if (prof_.p_detect < 1.0 && !(rng_.uniform() < prof_.p_detect)) return false;
    const double px = lm.x - mu_bar_[0], py = lm.y - mu_bar_[1], q = px * px + py * py;
    return !(lm.singular && (d2 == 0.0 || q == 0.0));
  }

  // The EKF update of landmark j's rows, the draws kept for the linearized loop.
  void update(int j) {
    const EpisodeModel::Seen& lm = model_.seen[j];
    const double dx = lm.x - x_[0], dy = lm.y - x_[1], d2 = dx * dx + dy * dy;
    const double px = lm.x - mu_bar_[0], py = lm.y - mu_bar_[1], q = px * px + py * py;
    // The NEES after one update of a step is the next one's before: the same state, the same number.
    const double nees_before = !probe_ ? 0.0 : std::isnan(nees_now_) ? nees() : nees_now_;
    if (planar_rows_)
      update_planar(j, lm, dx, dy, d2, px, py, q);
    else
      update_rows(j, lm);
    if (!probe_) return;
    nees_now_ = nees();
    probe_->updates.push_back(
        {static_cast<float>(std::sqrt(d2)), nees_before <= nees_q999_3dof && !(nees_now_ <= nees_q999_3dof)});
  }

  // Range and bearing written out: z - h(mu_bar) needs one atan2, the angle from the predicted to the true
  // direction of the landmark, where two bearings would need two.
  void update_planar(int j, const EpisodeModel::Seen& lm, double dx, double dy, double d2, double px, double py,
                     double q) {
    const double dz2 = lm.dz * lm.dz;
    int row = 0;
    if (has_range_) {
      const double xi = rng_.normal();
      if (cv_) draws_.push_back({j, row, xi});
      ++row;
      const double r_true = std::sqrt(d2 + dz2), r_pred = std::sqrt(q + dz2);
      const Eigen::Vector3d h(-px / r_pred, -py / r_pred, 0.0);
      scalar_update(h, r_true + std::sqrt(var_r_) * xi - r_pred - h.dot(mu_ - mu_bar_), var_r_, mu_, Sigma_);
    }
    if (has_bearing_) {
      const double xi = rng_.normal();
      if (cv_) draws_.push_back({j, row, xi});
      const Eigen::Vector3d h(py / q, -px / q, -1.0);
      const double turn = small_atan2(px * dy - py * dx, px * dx + py * dy);  // from (px, py) to (dx, dy)
      double y = model::wrap_angle(turn - (x_[2] - mu_bar_[2]) + std::sqrt(var_b_) * xi);
      y = model::wrap_angle(y - h.dot(mu_ - mu_bar_));
      scalar_update(h, y, var_b_, mu_, Sigma_);
    }
  }

  // Any other sensor through its measurement model.
  void update_rows(int j, const EpisodeModel::Seen& lm) {
    const Eigen::Vector2d& l = model_.landmarks[j];
    const auto truth = model::measure(lin_.sensor, prof_, x_, l, lm.dz);
    const auto pred = model::measure(lin_.sensor, prof_, mu_bar_, l, lm.dz);
    for (int row = 0; row < truth.rows; ++row) {
      const bool angle = model::row_is_angle(lin_.sensor, row);
      const double xi = rng_.normal();
      if (cv_) draws_.push_back({j, row, xi});
      double z = truth.z[row] + std::sqrt(truth.r[row]) * xi;
      if (angle) z = model::wrap_angle(z);
      const Eigen::Vector3d h = pred.H.row(row).transpose();
      double y = z - pred.z[row];
      if (angle) y = model::wrap_angle(y);
      y -= h.dot(mu_ - mu_bar_);
      if (angle) y = model::wrap_angle(y);
      scalar_update(h, y, pred.r[row], mu_, Sigma_);
    }
  }

  // The step's score: inside d_max or a miss; a loop gone non-finite or beyond divergence_deviation misses every
  // step from here on.
  void score(int t) {
    const double dev2 = (x_.head<2>() - lin_.x[t].head<2>()).squaredNorm();
    if (!finite3(x_) || !finite3(mu_) || !Sigma_.allFinite() || !(dev2 <= divergence_deviation * divergence_deviation))
      diverge(t);
    else
      count(t);
  }

  void count(int t) {
    if (probe_) record(t);
    const double dev2 = (x_.head<2>() - lin_.x[t].head<2>()).squaredNorm();
    max_dev2_ = std::max(max_dev2_, dev2);
    if (dev2 <= lin_.d_max[t] * lin_.d_max[t])
      ++out_.inside;  // a NaN deviation is a miss
    else
      ++misses_[t];
  }

  void diverge(int t) {
    out_.diverged_at = t;
    out_.max_deviation = std::numeric_limits<double>::infinity();
    alive_ = false;
    for (int s = t; s <= T_; ++s) ++misses_[s];
  }

  double nees() const {
    Eigen::Vector3d err = x_ - mu_;
    err[2] = model::wrap_angle(err[2]);
    return err.dot(Sigma_.ldlt().solve(err));
  }

  void record(int t) {
    probe_->deviation[t] = static_cast<float>((x_.head<2>() - lin_.x[t].head<2>()).norm());
    probe_->nees[t] = static_cast<float>(nees());
    probe_->heading_error[t] = static_cast<float>(model::wrap_angle(x_[2] - lin_.x[t][2]));
    probe_->in_view[t] = static_cast<std::uint16_t>(std::min(seen_, 65535));
    probe_->steps = t + 1;
  }

  // e_t = A e + B L f + V m, f_t- = (A + B L) f, f_t = f_t- + K (H e + n - H f_t-) with the a-priori gains; n's
  // entries are the real loop's draws where it measured the same (landmark, row).
  void linear_step(int t, const Eigen::Vector2d& mnoise) {
    const Eigen::Vector2d Lf = lin_.L[t] * f_lin_;
    Eigen::Vector3d f_pred;
    if (!model_.motion.empty()) {
      // A = I + (-dt v s, dt v c, 0) e_3', B = [dt c, 0; dt s, 0; 0, dt] (model/motion.hpp).
      const Eigen::Vector3d& mo = model_.motion[t];
      const double dtc = mo[0], dts = mo[1], v = mo[2], w0 = Lf[0] + mnoise[0], w1 = Lf[1] + mnoise[1];
      const double dt = prof_.dt;
      e_lin_ = Eigen::Vector3d(e_lin_[0] - dts * v * e_lin_[2] + dtc * w0, e_lin_[1] + dtc * v * e_lin_[2] + dts * w0,
                               e_lin_[2] + dt * w1);
      f_pred = Eigen::Vector3d(f_lin_[0] - dts * v * f_lin_[2] + dtc * Lf[0],
                               f_lin_[1] + dtc * v * f_lin_[2] + dts * Lf[0], f_lin_[2] + dt * Lf[1]);
    } else {
      const Eigen::Matrix3d& A = lin_.A[t];
      const estimation::Matrix32& B = lin_.B[t];
      e_lin_ = A * e_lin_ + B * (Lf + mnoise);
      f_pred = A * f_lin_ + B * Lf;
    }
    const Eigen::Vector3d gap = e_lin_ - f_pred;
    f_lin_ = f_pred;
    const auto& rows = model_.linear.rows;
    for (int i = model_.linear.row_begin[t]; i < model_.linear.row_begin[t + 1]; ++i) {
      const LinearLoop::Row& r = rows[i];
      double xi = 0.0;
      bool shared = false;
      for (const Draw& d : draws_)
        if (d.landmark == r.landmark && d.row == r.row) {
          xi = d.xi, shared = true;
          break;
        }
      if (!shared) xi = fresh_->normal();
      f_lin_ += r.k * (r.h.dot(gap) + r.sqrt_r * xi);
    }
    count_linear(t);
  }

  void count_linear(int t) {
    if (e_lin_.head<2>().squaredNorm() <= lin_.d_max[t] * lin_.d_max[t]) ++out_.inside_linear;
  }

  const EpisodeModel& model_;
  const estimation::Linearization& lin_;
  const model::RobotProfile& prof_;
  Rng& rng_;
  std::span<std::uint32_t> misses_;
  EpisodeProbe* probe_;
  Rng* fresh_;
  const int T_;
  const model::Occluders* occluders_;
  const bool cv_, planar_rows_, has_range_, has_bearing_;
  const double var_r_, var_b_;
  EpisodeOutcome out_;
  Eigen::Vector3d x_, mu_, mu_bar_, e_lin_, f_lin_;
  Eigen::Matrix3d Sigma_;
  bool alive_ = true;      // the real loop has not diverged
  double max_dev2_ = 0.0;  // the largest squared deviation so far
  int seen_ = 0;           // landmarks truly in view at the current step
  double nees_now_ = 0.0;  // with a probe: the NEES after this step's last update (NaN before its first)
  // Scratch kept across episodes of a thread: the step's draws (for the linearized loop), the landmarks near an
  // off-path robot, and the detections waiting for min_visible.
  static thread_local std::vector<Draw> draws_;
  static thread_local std::vector<int> off_path_, detected_;
};

thread_local std::vector<Draw> Episode::draws_;
thread_local std::vector<int> Episode::off_path_, Episode::detected_;

}  // namespace

EpisodeOutcome run_episode(const EpisodeModel& model, Rng& rng, std::span<std::uint32_t> misses,
                           const base::CancelToken* cancel, EpisodeProbe* probe, Rng* fresh) {
  return Episode(model, rng, misses, probe, fresh).run(cancel);
}

}  // namespace waymark::montecarlo
