#include "core/formation/optimizer.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <numbers>
#include <random>

#include "core/base/error.hpp"
#include "core/base/format.hpp"
#include "core/base/progress.hpp"
#include "core/formation/rpmg.hpp"
#include "core/formation/trace_gradient.hpp"

namespace waymark::formation {

double min_pair_distance(const Eigen::VectorXd& X) {
  const int n = static_cast<int>(X.size() / 2);
  double d = std::numeric_limits<double>::infinity();
  for (int p = 0; p < n; ++p)
    for (int q = p + 1; q < n; ++q) d = std::min(d, (X.segment<2>(2 * p) - X.segment<2>(2 * q)).norm());
  return d;
}

namespace {

using Clock = std::chrono::steady_clock;

// Optimization variables: the positions of all robots but the anchor, in units of d_min, relative to it.
struct Problem {
  const Team& team;
  int anchor = 0;
  Eigen::Vector2d anchor_position;
  const base::CancelToken* cancel = nullptr;
  double f_scale = 1.0;
  int evaluations = 0;

  int n() const { return team.size(); }
  Eigen::VectorXd positions(const std::vector<double>& v) const {
    Eigen::VectorXd X(2 * n());
    for (int r = 0, k = 0; r < n(); ++r) {
      if (r == anchor) {
        X.segment<2>(2 * r) = anchor_position;
        continue;
      }
      X.segment<2>(2 * r) = anchor_position + team.d_min * Eigen::Vector2d(v[2 * k], v[2 * k + 1]);
      ++k;
    }
    return X;
  }
  std::vector<double> variables(const Eigen::VectorXd& X) const {
    std::vector<double> v;
    for (int r = 0; r < n(); ++r)
      if (r != anchor)
        for (int c = 0; c < 2; ++c) v.push_back((X[2 * r + c] - X[2 * anchor + c]) / team.d_min);
    return v;
  }
};

double objective(const std::vector<double>& v, std::vector<double>& grad, void* data) {
  auto& pb = *static_cast<Problem*>(data);
  if (pb.cancel && pb.cancel->cancelled()) throw nlopt::forced_stop();
  ++pb.evaluations;
  Eigen::VectorXd g;
  const auto f = trace_objective(pb.team, pb.positions(v), grad.empty() ? nullptr : &g);
  if (!f) {  // not localizable here (a sensing range or nearest-k graph fell apart): a wall
    std::fill(grad.begin(), grad.end(), 0.0);
    return 1e6;
  }
  for (int r = 0, k = 0; r < pb.n() && !grad.empty(); ++r) {
    if (r == pb.anchor) continue;
    grad[2 * k] = g[2 * r] * pb.team.d_min / pb.f_scale;
    grad[2 * k + 1] = g[2 * r + 1] * pb.team.d_min / pb.f_scale;
    ++k;
  }
  return *f / pb.f_scale;
}

// c_pq = 1 - |x_p - x_q|^2 <= 0 for every pair (distances in units of d_min).
void pair_constraints(unsigned m, double* result, unsigned nv, const double* v, double* grad, void* data) {
  auto& pb = *static_cast<Problem*>(data);
  const int n = pb.n();
  auto at = [&](int r) -> Eigen::Vector2d {
    if (r == pb.anchor) return Eigen::Vector2d::Zero();
    const int k = r < pb.anchor ? r : r - 1;
    return {v[2 * k], v[2 * k + 1]};
  };
  auto var = [&](int r) { return r < pb.anchor ? r : r - 1; };
  if (grad) std::fill(grad, grad + static_cast<size_t>(m) * nv, 0.0);
  unsigned row = 0;
  for (int p = 0; p < n; ++p)
    for (int q = p + 1; q < n; ++q, ++row) {
      const Eigen::Vector2d d = at(p) - at(q);
      result[row] = 1.0 - d.squaredNorm();
      if (!grad) continue;
      double* g = grad + static_cast<size_t>(row) * nv;
      if (p != pb.anchor) g[2 * var(p)] = -2.0 * d.x(), g[2 * var(p) + 1] = -2.0 * d.y();
      if (q != pb.anchor) g[2 * var(q)] = 2.0 * d.x(), g[2 * var(q) + 1] = 2.0 * d.y();
    }
}

struct Candidate {
  Eigen::VectorXd X;
  double trace = std::numeric_limits<double>::infinity();
};

// Expands the formation about the anchor so that the closest pair is exactly d_min (SLSQP ends within
// its tolerance of the constraints, possibly a hair inside).
Eigen::VectorXd make_feasible(const Problem& pb, Eigen::VectorXd X) {
  const double d = min_pair_distance(X);
  if (d < pb.team.d_min && d > 0.0) {
    const double s = pb.team.d_min / d;
    for (int r = 0; r < pb.n(); ++r)
      X.segment<2>(2 * r) = pb.anchor_position + s * (X.segment<2>(2 * r) - pb.anchor_position);
  }
  return X;
}

// max_time_s: 0 none, else NLopt stops the polish after this long with its best point.
Candidate polish(Problem& pb, const Eigen::VectorXd& X0, int max_evaluations, double max_time_s = 0.0) {
  const int nv = 2 * (pb.n() - 1);
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(nv));
  opt.set_min_objective(objective, &pb);
  const int pairs = pb.n() * (pb.n() - 1) / 2;
  opt.add_inequality_mconstraint(pair_constraints, &pb, std::vector<double>(static_cast<size_t>(pairs), 1e-10));
  opt.set_ftol_rel(1e-12);
  opt.set_xtol_rel(1e-9);
  opt.set_maxeval(max_evaluations);
  if (max_time_s > 0.0) opt.set_maxtime(max_time_s);
  std::vector<double> v = pb.variables(X0);
  double f = 0.0;
  try {
    opt.optimize(v, f);
  } catch (const nlopt::forced_stop&) {
    base::check(pb.cancel);
  } catch (const std::exception&) {
    // roundoff-limited or a failed line search: v holds the best point found, judged below
  }
  Candidate c;
  if (min_pair_distance(pb.positions(v)) < 0.99 * pb.team.d_min) return c;  // ended infeasible: discard
  c.X = make_feasible(pb, pb.positions(v));
  if (const auto t = trace_objective(pb.team, c.X, nullptr)) c.trace = *t;
  return c;
}

// N sites of the triangular lattice of side d_min nearest a random point, turned by a random angle.
std::vector<Eigen::Vector2d> lattice_patch(int n, double d_min, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector2d a1(1.0, 0.0), a2(0.5, std::sqrt(3.0) / 2.0);
  const Eigen::Vector2d centre = u(rng) * a1 + u(rng) * a2;
  const int R = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))) + 2;
  std::vector<Eigen::Vector2d> sites;
  for (int i = -R; i <= R; ++i)
    for (int j = -R; j <= R; ++j) sites.push_back(i * a1 + j * a2);
  std::stable_sort(sites.begin(), sites.end(), [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return (p - centre).squaredNorm() < (q - centre).squaredNorm();
  });
  sites.resize(n);
  const double angle = u(rng) * std::numbers::pi / 3.0;
  const Eigen::Rotation2Dd rot(angle);
  for (auto& s : sites) s = d_min * (rot * s);
  return sites;
}

std::vector<int> shuffled(int n, std::mt19937_64& rng) {
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[std::uniform_int_distribution<int>(0, i)(rng)]);
  return order;
}

// Seed s: even starts put the anchor on the lattice site with the least sum of distances (003 V's
// observation), odd ones assign at random; every third start is a random scatter instead.
Eigen::VectorXd seed_positions(const Problem& pb, int s, std::mt19937_64& rng) {
  const int n = pb.n();
  const double d_min = pb.team.d_min;
  std::vector<Eigen::Vector2d> sites;
  if (s % 3 == 2) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double radius = 0.75 * d_min * std::sqrt(static_cast<double>(n));
    for (int r = 0; r < n; ++r) {
      const double rad = radius * std::sqrt(u(rng)), ang = 2.0 * std::numbers::pi * u(rng);
      sites.emplace_back(rad * std::cos(ang), rad * std::sin(ang));
    }
  } else {
    sites = lattice_patch(n, d_min, rng);
  }
  std::vector<int> order = shuffled(n, rng);  // robot r stands on sites[order[r]]
  if (s % 2 == 0) {
    int best = 0;
    double best_sum = std::numeric_limits<double>::infinity();
    for (int a = 0; a < n; ++a) {
      double sum = 0.0;
      for (int b = 0; b < n; ++b) sum += (sites[a] - sites[b]).norm();
      if (sum < best_sum - 1e-12) best_sum = sum, best = a;
    }
    const int holder = static_cast<int>(std::find(order.begin(), order.end(), best) - order.begin());
    std::swap(order[holder], order[pb.anchor]);
  }
  Eigen::VectorXd X(2 * n);
  const Eigen::Vector2d shift = pb.anchor_position - sites[order[pb.anchor]];
  for (int r = 0; r < n; ++r) X.segment<2>(2 * r) = sites[order[r]] + shift;
  return X;
}

Eigen::VectorXd swapped(const Problem& pb, const Eigen::VectorXd& X, int p, int q) {
  Eigen::VectorXd Y = X;
  Y.segment<2>(2 * p) = X.segment<2>(2 * q);
  Y.segment<2>(2 * q) = X.segment<2>(2 * p);
  const Eigen::Vector2d shift = pb.anchor_position - Y.segment<2>(2 * pb.anchor);
  for (int r = 0; r < pb.n(); ++r) Y.segment<2>(2 * r) += shift;
  return Y;
}

}  // namespace

double optimize_work(int robots, const OptimizerOptions& options) {
  const double starts = options.starts > 0 ? options.starts : 16 + 8 * robots;
  const double state = 2.0 * robots;
  return starts * options.max_evaluations * state * state * state;  // each evaluation solves a 2N x 2N DARE
}

double slsqp_step_seconds(int robots) {
  // SLSQP's least-squares step over 2(N-1) variables and N(N-1)/2 pair constraints: about pairs x variables^2
  // operations, at 5e8 a second (150 robots measured at about 1 s a step on this 2-core machine idle, 2 s
  // loaded: the loaded figure).
  const double vars = 2.0 * (robots - 1), pairs = 0.5 * robots * (robots - 1);
  return pairs * vars * vars / 5e8;
}

void check_optimize_work(int robots, const OptimizerOptions& options) {
  if (options.time_limit_s > 0.0) {
    // The limit is checked between steps, so it is kept to within one step: a step longer than a second, or
    // than half the limit, cannot keep it (issue 45).
    const double step = slsqp_step_seconds(robots);
    if (step > 1.0)
      throw Error(base::format(
          "/formation/optimizer/time_limit_s: no time limit can be kept with %d robots: one step of the search "
          "takes about %.2g s and is not interrupted (at most about 120 robots keep a limit to within a second)",
          robots, step));
    if (step > 0.5 * options.time_limit_s)
      throw Error(base::format(
          "/formation/optimizer/time_limit_s: %g s cannot be kept with %d robots: one step of the search takes "
          "about %.2g s and is not interrupted; give at least %.2g s",
          options.time_limit_s, robots, step, 2.0 * step));
    return;
  }
  const double work = optimize_work(robots, options);
  if (work <= max_optimize_work) return;
  const double per_start = work / (options.starts > 0 ? options.starts : 16 + 8 * robots);
  throw Error(base::format(
      "/formation/optimizer: optimizing %d robots from %d starts is about %.2g operations, more than the %.2g it "
      "may take without a time limit (about a minute): set formation.optimizer.time_limit_s (the best formation "
      "found by then is the result) or starts to %d or fewer",
      robots, options.starts > 0 ? options.starts : 16 + 8 * robots, work, max_optimize_work,
      std::max(1, static_cast<int>(max_optimize_work / per_start))));
}

namespace {

// The robot whose absolute sensor anchors the search (the first with sigma_alpha).
int anchor_robot(const Team& team) {
  for (int r = 0; r < team.size(); ++r)
    if (team.robots[r].sigma_alpha) return r;
  throw Error("/formation/robots: no robot has an absolute position sensor (sigma_alpha): the team cannot be localized");
}

// A free graph does not depend on the positions (up to the sensing range): a structural failure is final.
void require_structurally_localizable(const Team& team) {
  if (team.rpmg.preset != GraphPreset::free) return;
  Team probe = team;
  Eigen::VectorXd X = team.stacked_positions();
  for (int r = 0; r < team.size(); ++r) X.segment<2>(2 * r) = team.d_min * Eigen::Vector2d(r, 0.0);
  probe.rpmg.sensing_range.reset();
  require_localizable(probe, X, rpmg_edges(probe, X));
}

// The search: polished multistarts, then pairwise swaps of who stands where. With a time limit every polish stops
// at it (at least a short one for the first start), and so does the search: the best formation so far is the
// result.
struct Search {
  const Team& team;
  const OptimizerOptions& options;
  const base::ProgressFn& progress;
  const base::CancelToken* cancel;
  Problem pb;
  Clock::time_point t0 = Clock::now();
  Candidate best;

  void report(double fraction, const std::string& detail) const {
    if (progress) progress({"optimizing formation", fraction, detail});
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }
  bool limited() const { return options.time_limit_s > 0.0; }
  double time_left() const { return limited() ? std::max(options.time_limit_s - elapsed(), 0.05) : 0.0; }
  bool out_of_time() const { return limited() && elapsed() > options.time_limit_s; }

  // Returns the starts made.
  int multistart(int starts) {
    std::mt19937_64 rng(options.seed);
    int made = 0;
    for (int s = 0; s < starts; ++s) {
      base::check(cancel);
      if (s > 0 && out_of_time()) break;
      const Eigen::VectorXd X0 = seed_positions(pb, s, rng);
      if (s == 0 || !std::isfinite(best.trace)) {
        const auto f0 = trace_objective(team, X0, nullptr);
        if (f0) pb.f_scale = *f0;
      }
      Candidate c = polish(pb, X0, options.max_evaluations, time_left());
      if (c.trace < best.trace) best = std::move(c);
      ++made;
      report(0.9 * (s + 1) / starts, "start " + std::to_string(s + 1) + "/" + std::to_string(starts) +
                                         ", best trace(P_inf) " + std::to_string(best.trace));
    }
    return made;
  }

  // A swap polished where it comes close (it may only pay off once polished).
  bool try_move(const Eigen::VectorXd& Xm) {
    base::check(cancel);
    if (out_of_time()) return false;
    const auto t = trace_objective(team, Xm, nullptr);
    if (!t || *t >= best.trace * 1.003) return false;
    Candidate c = polish(pb, Xm, options.max_evaluations, time_left());
    if (!(c.trace < best.trace * (1.0 - 1e-12))) return false;
    best = std::move(c);
    return true;
  }

  void swap_robots() {
    const int n = team.size();
    for (int pass = 0, improved = 1; improved && pass < 4 && !out_of_time(); ++pass) {
      improved = 0;
      for (int p = 0; p < n; ++p)
        for (int q = p + 1; q < n; ++q) improved |= try_move(swapped(pb, best.X, p, q));
      report(0.9 + 0.025 * (pass + 1), "swapping robots, best trace(P_inf) " + std::to_string(best.trace));
    }
  }
};

}  // namespace

OptimizationResult optimize_formation(const Team& team, const OptimizerOptions& options,
                                      const base::ProgressFn& progress, const base::CancelToken* cancel) {
  validate(team);
  check_optimize_work(team.size(), options);
  const auto t0 = Clock::now();
  const int anchor = anchor_robot(team);
  require_structurally_localizable(team);

  OptimizationResult out;
  out.team = team;
  out.initial_trace = trace_objective(team, team.stacked_positions(), nullptr);
  Search search{team, options, progress, cancel, Problem{team, anchor, team.robots[anchor].position, cancel}, t0, {}};
  out.starts = search.multistart(options.starts > 0 ? options.starts : 16 + 8 * team.size());
  if (!std::isfinite(search.best.trace))
    throw Error("/formation: the formation search found no formation that can be localized");
  search.swap_robots();

  const Candidate& best = search.best;
  out.team.set_positions(best.X);
  out.trace = best.trace;
  out.evaluations = search.pb.evaluations;
  out.min_distance = min_pair_distance(best.X);
  out.seconds = search.elapsed();
  search.report(1.0, "done");
  return out;
}

}  // namespace waymark::formation
