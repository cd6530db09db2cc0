#include "core/estimation/sight.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace waymark::estimation {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double dd = d.squaredNorm();
  const double u = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + u * d - p).norm();
}

bool segments_meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r, double orient) {
    return orient == 0.0 && std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

// A convex polygon given in order (either orientation).
bool segment_meets_convex(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::array<Eigen::Vector2d, 4>& q) {
  double area = 0.0;
  for (int i = 0; i < 4; ++i) area += cross(q[i], q[(i + 1) % 4]);
  if (std::abs(area) < 1e-300) return false;  // degenerate: the discs cover it
  const double sign = area > 0 ? 1.0 : -1.0;
  auto inside = [&](const Eigen::Vector2d& p) {
    for (int i = 0; i < 4; ++i)
      if (sign * cross(q[(i + 1) % 4] - q[i], p - q[i]) < 0.0) return false;
    return true;
  };
  if (inside(a) || inside(b)) return true;
  for (int i = 0; i < 4; ++i)
    if (segments_meet(a, b, q[i], q[(i + 1) % 4])) return true;
  return false;
}

// The edge less its part within face_tolerance of l (a landmark on that face), as up to two pieces of the
// fraction u along it; an empty piece has u_b <= u_a.
std::array<std::pair<double, double>, 2> pieces_off_face(const model::OccluderEdge& e, const Eigen::Vector2d& l) {
  const Eigen::Vector2d d = e.b - e.a, f = e.a - l;
  const double A = d.squaredNorm(), B = 2.0 * f.dot(d),
               C = f.squaredNorm() - model::face_tolerance * model::face_tolerance;
  const double disc = B * B - 4.0 * A * C;
  std::array<std::pair<double, double>, 2> pieces{{{0.0, 1.0}, {1.0, 1.0}}};
  if (disc > 0.0) {
    const double u0 = (-B - std::sqrt(disc)) / (2.0 * A), u1 = (-B + std::sqrt(disc)) / (2.0 * A);
    if (u1 > 0.0 && u0 < 1.0) pieces = {{{0.0, std::max(0.0, u0)}, {std::min(1.0, u1), 1.0}}};
  }
  return pieces;
}

// Whether the segment a -> b is certainly farther than r from the segment p -> q (its midpoint's distance less
// its half length): a few operations that spare the exact test most of a cluttered plan's edges.
bool surely_farther(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p,
                    const Eigen::Vector2d& q, double r) {
  return distance_to_segment(0.5 * (a + b), p, q) - 0.5 * (b - a).norm() > r;
}

// Whether the sensor standing at `centre` is in the material of footprint `occluder`, whose edges then block
// nothing (a route through a rack is a modelling error, warned about elsewhere). `inside`: the footprints
// that contain the centre, looked up once.
bool stands_in(const model::Occluders& occ, std::optional<std::vector<int>>& inside, const Eigen::Vector2d& centre,
               int occluder) {
  if (!occ.list()[static_cast<size_t>(occluder)].solid) return false;
  if (!inside) inside = occ.footprints_containing(centre);
  return occ.in_material_of(*inside, occluder);
}

// Whether the segments a -> b and c -> d cross at a point inside both (no touching, no collinear overlap).
bool cross_properly(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

}  // namespace

std::optional<std::pair<double, double>> below_range(double h_s, double l_z, double h_o) {
  if (std::isinf(h_o)) return std::pair{0.0, 1.0};
  if (l_z > h_s) {  // rising: below h_o up to s_o
    if (h_s >= h_o) return std::nullopt;
    return std::pair{0.0, std::min(1.0, (h_o - h_s) / (l_z - h_s))};
  }
  if (l_z < h_s) {  // falling: below h_o from s_o on
    if (l_z >= h_o) return std::nullopt;
    return std::pair{std::max(0.0, (h_s - h_o) / (h_s - l_z)), 1.0};
  }
  if (h_s < h_o) return std::pair{0.0, 1.0};
  return std::nullopt;
}

bool segment_meets_disc_hull(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c1, double r1,
                             const Eigen::Vector2d& c2, double r2) {
  if (distance_to_segment(c1, a, b) <= r1 || distance_to_segment(c2, a, b) <= r2) return true;
  const Eigen::Vector2d d = c2 - c1;
  const double len = d.norm();
  if (len <= std::abs(r1 - r2)) return false;  // one disc holds the other: the hull is the larger
  const Eigen::Vector2d e = d / len, perp(-e.y(), e.x());
  const double cs = (r1 - r2) / len, sn = std::sqrt(std::max(0.0, 1.0 - cs * cs));
  const Eigen::Vector2d n1 = cs * e + sn * perp, n2 = cs * e - sn * perp;
  return segment_meets_convex(a, b, {c1 + r1 * n1, c2 + r2 * n1, c2 + r2 * n2, c1 + r1 * n2});
}

SightTest::SightTest(const model::Occluders& occluders, const Eigen::Matrix2d& S_pos, const Eigen::Vector2d& centre,
                     double c, double h_s)
    : occ_(occluders), centre_(centre), h_s_(h_s) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig;
  eig.computeDirect(0.5 * (S_pos + S_pos.transpose()));
  // E = {centre + c R diag(sqrt(lambda)) w : |w| <= 1}; an eigenvalue at 0 (a degenerate ellipse) is kept off
  // zero so that the frame exists.
  const Eigen::Vector2d lambda = eig.eigenvalues().cwiseMax(1e-24);
  const Eigen::Matrix2d R = eig.eigenvectors();
  T_ = lambda.cwiseSqrt().cwiseInverse().asDiagonal() * R.transpose() / c;
  major_ = c * std::sqrt(lambda.maxCoeff());
}

bool SightTest::blocked(const Eigen::Vector2d& l, double l_z) const {
  if (occ_.empty()) return false;
  const Eigen::Vector2d l_disc = to_disc(l);
  // The hull lies within `major` of the segment from the centre to l.
  return occ_.for_edges_along(centre_, l, major_ + 1e-9, [&](const model::OccluderEdge& e) {
    const auto range = below_range(h_s_, l_z, e.height);
    if (!range || stands_in(occ_, inside_, centre_, e.occluder)) return false;
    const auto [s1, s2] = *range;
    // The hull lies within `major` of the line's part below the edge.
    if (surely_farther(e.a, e.b, centre_ + s1 * (l - centre_), centre_ + s2 * (l - centre_), major_)) return false;
    const Eigen::Vector2d d = e.b - e.a;
    for (const auto& [u_a, u_b] : pieces_off_face(e, l)) {
      if (!(u_b > u_a)) continue;
      if (segment_meets_disc_hull(to_disc(e.a + u_a * d), to_disc(e.a + u_b * d), s1 * l_disc, 1.0 - s1, s2 * l_disc,
                                  1.0 - s2))
        return true;
    }
    return false;
  });
}

namespace {
constexpr double clearance_tolerance = 1e-2;  // relative
}  // namespace

double sight_clearance(const model::Occluders& occluders, const Eigen::Vector2d& centre, double h_s,
                       const Eigen::Vector2d& l, double l_z, double cap) {
  if (occluders.empty()) return cap;
  std::optional<std::vector<int>> inside;
  double clearance = cap;
  const bool crossed = occluders.for_edges_along(centre, l, cap, [&](const model::OccluderEdge& e) {
    const auto range = below_range(h_s, l_z, e.height);
    if (!range || stands_in(occluders, inside, centre, e.occluder)) return false;
    const double s1 = range->first, s2 = range->second;  // plain names: clang 14 captures no structured binding
    const Eigen::Vector2d p = centre + s1 * (l - centre), q = centre + s2 * (l - centre);
    if (surely_farther(e.a, e.b, p, q, clearance)) return false;  // no hull up to the clearance reaches it
    const Eigen::Vector2d d = e.b - e.a;
    for (const auto& [u_a, u_b] : pieces_off_face(e, l)) {
      if (!(u_b > u_a)) continue;
      const Eigen::Vector2d a = e.a + u_a * d, b = e.a + u_b * d;
      if (cross_properly(p, q, a, b)) return true;
      // The hull for a disc of radius r about the centre: conv(D(p, (1 - s1) r) u D(q, (1 - s2) r)).
      auto meets = [&](double r) { return segment_meets_disc_hull(a, b, p, (1.0 - s1) * r, q, (1.0 - s2) * r); };
      if (!meets(clearance)) continue;
      // lo never meets (a piece that touches at 0 is crossed or on the line). The clearance is a lower bound
      // that spares the exact test where the ellipse stays inside it, so 1% of it is close enough: an ellipse
      // between lo and the true clearance is tested exactly, with the same answer.
      double lo = 0.0, hi = clearance;
      for (int i = 0; i < 30 && hi - lo > clearance_tolerance * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (meets(mid) ? hi : lo) = mid;
      }
      clearance = lo;
    }
    return false;
  });
  return crossed ? -1.0 : clearance;
}

float clearance_as_float(double clearance) {
  const float f = static_cast<float>(clearance);
  return f > clearance ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

}  // namespace waymark::estimation
