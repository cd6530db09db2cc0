#include "core/estimation/p_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/estimation/deviation.hpp"

namespace waymark::estimation {
namespace {

// Real roots of x^3 + a x^2 + b x + c (Cardano / trigonometric form).
int solve_monic_cubic(double a, double b, double c, double out[3]) {
  const double a3 = a / 3.0;
  const double p = b - a * a3;
  const double q = 2.0 * a3 * a3 * a3 - a3 * b + c;
  const double disc = q * q / 4.0 + p * p * p / 27.0;
  if (disc > 0.0) {
    const double sq = std::sqrt(disc);
    out[0] = std::cbrt(-q / 2.0 + sq) + std::cbrt(-q / 2.0 - sq) - a3;
    return 1;
  }
  if (p == 0.0) {
    out[0] = -a3;
    return 1;
  }
  const double r = std::sqrt(-p / 3.0);
  const double phi = std::acos(std::clamp(-q / (2.0 * r * r * r), -1.0, 1.0));
  for (int k = 0; k < 3; ++k) out[k] = 2.0 * r * std::cos((phi - 2.0 * std::numbers::pi * k) / 3.0) - a3;
  return 3;
}

int solve_quadratic(double a, double b, double c, double out[2]) {
  if (a == 0.0) {
    if (b == 0.0) return 0;
    out[0] = -c / b;
    return 1;
  }
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return 0;
  const double sq = std::sqrt(disc);
  const double q = -0.5 * (b + std::copysign(sq, b));
  if (q == 0.0) {
    out[0] = 0.0;
    return 1;
  }
  out[0] = q / a;
  out[1] = c / q;
  return 2;
}

double polish(double x, double c4, double c3, double c2, double c1, double c0) {
  for (int k = 0; k < 3; ++k) {
    const double f = (((c4 * x + c3) * x + c2) * x + c1) * x + c0;
    const double df = ((4.0 * c4 * x + 3.0 * c3) * x + 2.0 * c2) * x + c1;
    if (df == 0.0) break;
    const double nx = x - f / df;
    if (!std::isfinite(nx)) break;
    x = nx;
  }
  return x;
}

}  // namespace

int solve_quartic(double c4, double c3, double c2, double c1, double c0, double out[4]) {
  const double scale = std::max({std::abs(c4), std::abs(c3), std::abs(c2), std::abs(c1), std::abs(c0)});
  if (scale == 0.0) return 0;
  const double eps = 1e-14 * scale;
  int n = 0;
  if (std::abs(c4) <= eps) {
    if (std::abs(c3) <= eps) return solve_quadratic(std::abs(c2) <= eps ? 0.0 : c2, c1, c0, out);
    n = solve_monic_cubic(c2 / c3, c1 / c3, c0 / c3, out);
  } else {
    // Ferrari: depress x = y - a/4, y^4 + p y^2 + q y + r = 0.
    const double a = c3 / c4, b = c2 / c4, c = c1 / c4, d = c0 / c4;
    const double a2 = a * a;
    const double p = b - 3.0 * a2 / 8.0;
    const double q = c - a * b / 2.0 + a2 * a / 8.0;
    const double r = d - a * c / 4.0 + a2 * b / 16.0 - 3.0 * a2 * a2 / 256.0;
    double y[4];
    int m = 0;
    if (std::abs(q) < 1e-14 * std::max({1.0, std::abs(p), std::abs(r)})) {
      double z[2];  // biquadratic in y^2
      const int k = solve_quadratic(1.0, p, r, z);
      for (int i = 0; i < k; ++i)
        if (z[i] >= 0.0) y[m++] = std::sqrt(z[i]), y[m++] = -std::sqrt(z[i]);
    } else {
      // Resolvent cubic: m^3 + p m^2 + (p^2/4 - r) m - q^2/8 = 0 has a root m > 0.
      double res[3];
      const int k = solve_monic_cubic(p, p * p / 4.0 - r, -q * q / 8.0, res);
      double mm = res[0];
      for (int i = 1; i < k; ++i) mm = std::max(mm, res[i]);
      if (mm > 0.0) {
        const double s = std::sqrt(2.0 * mm);
        double z[2];
        int kk = solve_quadratic(1.0, s, p / 2.0 + mm - q / (2.0 * s), z);
        for (int i = 0; i < kk; ++i) y[m++] = z[i];
        kk = solve_quadratic(1.0, -s, p / 2.0 + mm + q / (2.0 * s), z);
        for (int i = 0; i < kk; ++i) y[m++] = z[i];
      }
    }
    for (int i = 0; i < m; ++i) out[n++] = y[i] - a / 4.0;
  }
  for (int i = 0; i < n; ++i) out[i] = polish(out[i], c4, c3, c2, c1, c0);
  return n;
}

double farthest_ellipse_distance(double a, double b, double l1, double l2) {
  // Points (a cos phi, b sin phi). With t = tan(phi/2) the stationarity condition
  // (b^2 - a^2) sin cos + a l1 sin - b l2 cos = 0 becomes a quartic in t (000 IV-C);
  // phi = pi (t = infinity) and the axis points are checked directly.
  auto dist2 = [&](double cs, double sn) {
    const double dx = a * cs - l1, dy = b * sn - l2;
    return dx * dx + dy * dy;
  };
  double best = std::max({dist2(1, 0), dist2(-1, 0), dist2(0, 1), dist2(0, -1)});
  const double k = b * b - a * a;
  double t[4];
  const int n = solve_quartic(b * l2, 2.0 * a * l1 - 2.0 * k, 0.0, 2.0 * a * l1 + 2.0 * k, -b * l2, t);
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(t[i])) continue;
    const double t2 = t[i] * t[i];
    best = std::max(best, dist2((1.0 - t2) / (1.0 + t2), 2.0 * t[i] / (1.0 + t2)));
  }
  return std::sqrt(best);
}

double nearest_ellipse_distance(double a, double b, double l1, double l2) {
  const double y0 = std::abs(l1), y1 = std::abs(l2);           // the first quadrant, by symmetry
  if (b <= 0.0) return std::hypot(std::max(0.0, y0 - a), y1);  // a segment (or a point)
  if ((y0 / a) * (y0 / a) + (y1 / b) * (y1 / b) <= 1.0) return 0.0;
  // The nearest point x = (a^2 y0 / (t + a^2), b^2 y1 / (t + b^2)) for the root t > 0 of
  // F(t) = (a y0 / (t + a^2))^2 + (b y1 / (t + b^2))^2 - 1, decreasing from F(0) > 0 (Eberly 2013).
  const double a2 = a * a, b2 = b * b;
  auto F = [&](double t) {
    const double u = a * y0 / (t + a2), v = b * y1 / (t + b2);
    return u * u + v * v - 1.0;
  };
  double lo = 0.0, hi = std::hypot(a * y0, b * y1);
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (F(mid) > 0.0 ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  return std::hypot(y0 - a2 * y0 / (t + a2), y1 - b2 * y1 / (t + b2));
}

namespace {

// Whether nearest_ellipse_distance(a, b, l1, l2) < r, by the same bisection stopped as soon as its bracket
// decides: along the bracket the distance t sqrt((y0 / (t + a^2))^2 + (y1 / (t + b^2))^2) grows with t, so the
// bracket's ends bound the distance at the root.
bool nearest_ellipse_distance_below(double a, double b, double l1, double l2, double r) {
  const double y0 = std::abs(l1), y1 = std::abs(l2);
  if (b <= 0.0 || (y0 / a) * (y0 / a) + (y1 / b) * (y1 / b) <= 1.0) return nearest_ellipse_distance(a, b, l1, l2) < r;
  const double a2 = a * a, b2 = b * b;
  auto F = [&](double t) {
    const double u = a * y0 / (t + a2), v = b * y1 / (t + b2);
    return u * u + v * v - 1.0;
  };
  auto distance = [&](double t) { return std::hypot(y0 * t / (t + a2), y1 * t / (t + b2)); };
  double lo = 0.0, hi = std::hypot(a * y0, b * y1);
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    if (distance(hi) < r) return true;
    if (distance(lo) >= r) return false;
    const double mid = 0.5 * (lo + hi);
    (F(mid) > 0.0 ? lo : hi) = mid;
  }
  return nearest_ellipse_distance(a, b, l1, l2) < r;
}

}  // namespace

VisibilityTest::VisibilityTest(const Eigen::Matrix2d& S_pos, const Eigen::Vector2d& centre, double c,
                               const model::Annulus& view)
    : S_(S_pos), centre_(centre), c_(c), view_(view) {}

double VisibilityTest::major() const {
  if (major_ < 0.0) major_ = c_ * std::sqrt(eigenvalues_sym2(S_)[0]);
  return major_;
}

void VisibilityTest::principal_axes() const {
  const double a = S_(0, 0), b = 0.5 * (S_(0, 1) + S_(1, 0)), d = S_(1, 1);
  const Eigen::Vector2d lam = eigenvalues_sym2(S_);
  minor_ = c_ * std::sqrt(lam[1]);
  // Eigenvector of the larger eigenvalue; the better conditioned of the two standard forms.
  Eigen::Vector2d v = (a >= d) ? Eigen::Vector2d(lam[0] - d, b) : Eigen::Vector2d(b, lam[0] - a);
  const double n = v.norm();
  if (n > 0.0)
    v /= n;
  else
    v = Eigen::Vector2d(1.0, 0.0);  // a circle: any axes
  cs_ = v.x();
  sn_ = v.y();
  axes_ = true;
}

bool VisibilityTest::operator()(const Eigen::Vector2d& landmark, const model::Annulus& view) const {
  const double fov = view.r_max - view.margin;
  if (!(fov > 0.0)) return false;
  const Eigen::Vector2d rel = landmark - centre_;
  const double d2 = rel.squaredNorm();
  if (d2 > fov * fov) return false;  // the centre itself does not see it
  const double d = std::sqrt(d2);
  const double r_min = view.r_min > 0.0 ? view.r_min + view.margin : 0.0;
  const double major = this->major();
  const bool near = d <= major + view.margin;  // may lie inside the ellipse (or within the margin of it)
  const bool inner = r_min > 0.0 && d - major < r_min;
  const bool far = d + major > fov;
  if (!near && !inner && !far) return true;  // the whole ellipse lies within `major` of the centre
  if (!axes_) principal_axes();
  // 000 IV-C: the principal-axis transform of the landmark, then the nearest and farthest ellipse points.
  const double l1 = cs_ * rel.x() + sn_ * rel.y();
  const double l2 = -sn_ * rel.x() + cs_ * rel.y();
  // The ellipse's radius towards the landmark: the nearest ellipse point is no farther than d less it (and no
  // nearer than d less the major semi-axis), which decides most nearest-distance tests without the bisection.
  const double towards =
      d > 0.0 && minor_ > 0.0
          ? 1.0 / std::sqrt((l1 / d) * (l1 / d) / (major * major) + (l2 / d) * (l2 / d) / (minor_ * minor_))
          : 0.0;
  auto nearer_than = [&](double r) {
    return d - towards < r || (d - major < r && nearest_ellipse_distance_below(major, minor_, l1, l2, r));
  };
  if (near && view.exclude_inside) {
    // docs/model.md: inside or on the ellipse, a bearing or planar range row is undefined somewhere.
    const bool inside = view.margin > 0.0 ? nearer_than(view.margin)
                        : minor_ > 0.0    ? (l1 / major) * (l1 / major) + (l2 / minor_) * (l2 / minor_) <= 1.0
                                          : l2 == 0.0 && std::abs(l1) <= major;
    if (inside) return false;
  }
  if (inner && nearer_than(r_min)) return false;
  if (!far) return true;
  // The ellipse point straight behind the centre (seen from the landmark) is at least as far as d plus
  // the ellipse's radius in that direction: a cheap rejection before the quartic.
  if (towards > 0.0 && d + towards > fov) return false;
  // And no point is farther than sqrt(d^2 + 2 |(a l1, b l2)| + a^2) (Cauchy-Schwarz on the cross term of
  // |(a cos phi, b sin phi) - l|^2), which accepts most of the rest before the quartic.
  const double cross = std::hypot(major * l1, minor_ * l2);
  if (d2 + 2.0 * cross + major * major <= fov * fov) return true;
  return farthest_ellipse_distance(major, minor_, l1, l2) <= fov;
}

bool p_visible(const Eigen::Matrix2d& S_pos, const Eigen::Vector2d& centre, const Eigen::Vector2d& landmark, double c,
               const model::Annulus& view) {
  return VisibilityTest(S_pos, centre, c, view)(landmark);
}

}  // namespace waymark::estimation
