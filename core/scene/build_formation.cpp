// The formation layer (003): robots, their RPMG edges, the P_inf ellipses and the direction of travel.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/estimation/deviation.hpp"
#include "core/scene/build_detail.hpp"
#include "core/scene/geometry.hpp"

namespace waymark::scene::detail {

double formation_exaggeration(const FormationInput& f) {
  const double scale = estimation::confidence_scale(f.p);
  double a = 0.0;  // the largest semi-axis drawn at 1:1
  for (const auto& r : f.robots)
    if (!r.P.isZero())
      a = std::max(a, scale * std::sqrt(std::max(0.0, r.P.selfadjointView<Eigen::Lower>().eigenvalues().maxCoeff())));
  double spacing = f.d_min > 0.0 ? f.d_min : 0.0;
  if (spacing <= 0.0 && f.robots.size() > 1) spacing = (f.robots[1].position - f.robots[0].position).norm();
  if (!(a > 0.0) || !(spacing > 0.0) || a >= 0.25 * spacing) return 1.0;
  // A round factor that makes the largest ellipse a quarter of the spacing: a 2 cm ring under a robot dot
  // shows no change when the robot is dragged.
  for (double k = 1.0;; k *= 10.0)
    for (const double m : {1.0, 2.0, 5.0})
      if (k * m * a >= 0.25 * spacing || k * m >= 1e6) return k * m;
}

void build_formation(const Ctx& c, Layer& out) {
  if (!c.in.formation) return;
  const auto& f = *c.in.formation;
  const int n = static_cast<int>(f.robots.size());
  for (const auto& [i, j] : f.edges) {
    if (i < 0 || j < 0 || i >= n || j >= n) continue;
    Polyline e;
    e.points = {f.robots[i].position, f.robots[j].position};
    e.stroke = {rgb(140, 140, 140), 1.5f * c.px};
    put(out.items, std::move(e));
  }
  // During a drag the factor stays the one it began with: the old outline and the live ellipse compare.
  const double scale = estimation::confidence_scale(f.p) *
                       (f.before && f.before->exaggeration > 0.0 ? f.before->exaggeration : formation_exaggeration(f));
  if (f.before && !f.before->P.isZero()) {
    Ellipse e = covariance_ellipse(f.before->position, f.before->P, scale);
    e.outline = Stroke{with_alpha(robot_color, 110), 1.0f * c.px};
    put(out.items, e);
  }
  for (const auto& r : f.robots) {
    if (r.P.isZero()) continue;
    Ellipse e = covariance_ellipse(r.position, r.P, scale);
    e.outline = Stroke{with_alpha(robot_color, 220), 1.5f * c.px};
    e.fill = with_alpha(robot_color, 28);
    put(out.items, e);
  }
  Point mean = Point::Zero();
  for (const auto& r : f.robots) {
    Marker m;
    m.position = r.position;
    m.shape = MarkerShape::circle;
    m.size = 14.0f * c.px;
    m.fill = r.absolute_sensor ? absolute_robot_color : robot_color;
    m.outline = Stroke{rgb(255, 255, 255), 1.5f * c.px};
    put(out.items, m);
    if (r.absolute_sensor) {
      Marker ring = m;
      ring.size = 22.0f * c.px;
      ring.fill = none;
      ring.outline = Stroke{absolute_robot_color, 2.0f * c.px};
      put(out.items, ring);
    }
    Text t;
    t.position = r.position;
    t.text = r.id;
    t.size = 12.0f * c.px;
    t.color = ink;
    t.anchor = Anchor::bottom_left;
    t.offset = {9.0f * c.px, -7.0f * c.px};
    put(out.items, std::move(t));
    mean += r.position;
  }
  if (n > 0) {
    Marker arrow;
    arrow.position = mean / n;
    arrow.shape = MarkerShape::arrow;
    arrow.size = 18.0f * c.px;
    arrow.angle = f.heading;
    arrow.fill = rgb(90, 90, 90);
    put(out.items, arrow);
  }
}

}  // namespace waymark::scene::detail
