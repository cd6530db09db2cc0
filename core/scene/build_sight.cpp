// What a landmark is seen from and what a point sees (docs/model.md, Line of sight): the plain rule of the
// real loop, from a robot whose sensor is at the profile's height.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/estimation/analysis.hpp"
#include "core/model/geometry.hpp"
#include "core/scene/build_detail.hpp"

namespace waymark::scene::detail {
namespace {

constexpr Color sight_color = rgb(40, 160, 70);
constexpr Color hidden_color = rgb(200, 60, 40);

// A piece of the annulus about l between two angles and two radii, as a polygon.
Polygon sector(const Point& l, double a0, double a1, double r0, double r1, Color fill) {
  Polygon poly;
  const int n = std::max(2, static_cast<int>(std::ceil((a1 - a0) / 0.05)));  // an arc point every 3 deg
  for (int k = 0; k <= n; ++k) {
    const double a = a0 + (a1 - a0) * k / n;
    poly.points.push_back(l + r1 * Point(std::cos(a), std::sin(a)));
  }
  for (int k = n; k >= 0; --k) {
    const double a = a0 + (a1 - a0) * k / n;
    poly.points.push_back(l + r0 * Point(std::cos(a), std::sin(a)));
  }
  return shaded(poly.points, fill, {});
}

// Whether a robot of the given radius can stand with its centre at p: outside every rack, and that far from every
// edge of a rack or a wall (docs/model.md, Free navigation: the drivable part's clearance).
bool room_for_robot(const model::Occluders& occluders, const Point& p, double radius) {
  if (occluders.in_material(p)) return false;
  const Point r(radius, radius);
  return !occluders.for_edges_near(p - r, p + r, [&](const model::OccluderEdge& e) {
    return model::distance_to_segment(p, e.a, e.b) < radius;
  });
}

// The nearest point to q where a robot can stand (rings 5 cm apart, 64 directions a ring, out to 10 m).
std::optional<Point> nearest_free_point(const model::Occluders& occluders, const Point& q, double radius) {
  for (int ring = 1; ring <= 200; ++ring) {
    const double r = 0.05 * ring;
    for (int k = 0; k < 64; ++k) {
      const double a = 2.0 * M_PI * k / 64.0;
      const Point p = q + r * Point(std::cos(a), std::sin(a));
      if (room_for_robot(occluders, p, radius)) return p;
    }
  }
  return std::nullopt;
}

// The plain rule from a robot's sensor to landmark i, for every point a robot may stand on.
struct SightRule {
  const project::Project& p;
  std::shared_ptr<const model::Occluders> occluders;
  double h_s;
  std::vector<double> dz;

  bool blocked(const Point& from, int i) const {
    return occluders && occluders->blocks(from, h_s, p.landmarks[i].position(), h_s + dz[i]);
  }
  bool in_material(const Point& q) const { return occluders && occluders->in_material(q); }
};

// Where a robot sees landmark i from: its annulus less the shadows, ray by ray.
void seen_from(const Ctx& c, const SightRule& rule, int i, Layer& out) {
  const Point l = rule.p.landmarks[i].position();
  const auto view = model::field_of_view(rule.p.sensor, rule.p.robot, rule.dz[i]);
  const double r0 = std::max(view.r_min, 1e-3), r1 = view.r_max;
  if (r1 <= r0) return;
  const int rays = 180, steps = 60;
  const double da = 2.0 * M_PI / rays, dr = (r1 - r0) / steps;
  // Each ray's visible runs of radial steps; neighbouring rays with the same runs become one sector.
  auto runs_of = [&](int k) {
    const double a = (k + 0.5) * da;
    const Point dir(std::cos(a), std::sin(a));
    std::vector<std::pair<int, int>> runs;
    int run = -1;  // the first step of the visible run under way
    for (int j = 0; j <= steps; ++j) {
      const Point q = l + (r0 + (j + 0.5) * dr) * dir;
      // Inside a rack no robot stands (the rule lets such a point see everything).
      const bool seen = j < steps && !rule.blocked(q, i) && !rule.in_material(q);
      if (seen && run < 0) run = j;
      if (!seen && run >= 0) runs.emplace_back(run, j), run = -1;
    }
    return runs;
  };
  int from = 0;
  auto runs = runs_of(0);
  for (int k = 1; k <= rays; ++k) {
    const auto next = k < rays ? runs_of(k) : decltype(runs){};
    if (k < rays && next == runs) continue;
    for (const auto& [j0, j1] : runs)
      put(out.items, sector(l, from * da, k * da, r0 + j0 * dr, r0 + j1 * dr, with_alpha(sight_color, 60)));
    from = k;
    runs = next;
  }
  Circle ring;
  ring.centre = l;
  ring.radius = r1;
  ring.outline = Stroke{with_alpha(sight_color, 200), 1.2f * c.px};
  put(out.items, ring);
}

// A point in a rack or a wall is no place for a robot (its lines would pass through the rack): what a robot
// sees from the nearest point it can stand on (robot.radius clear of racks and walls: at the rack's face its sight
// lines would graze the rack) is drawn instead, with a warning (issue 47). Returns that point, if any.
std::optional<Point> warn_in_material(const Ctx& c, const SightRule& rule, const Point& clicked, Layer& out) {
  const std::optional<Point> q = nearest_free_point(*rule.occluders, clicked, rule.p.robot.radius);
  Text warn;
  warn.position = clicked;
  warn.text = q ? "inside a rack or wall: seen from where the robot fits"
                 : "inside a rack or wall: no room for the robot within 10 m";
  warn.size = 12.0f * c.px;
  warn.color = hidden_color;
  warn.anchor = Anchor::top_left;
  warn.offset = {8.0f * c.px, 6.0f * c.px};
  warn.background = rgb(255, 255, 255, 210);
  warn.keep = true;
  put(out.items, std::move(warn));
  Marker x;
  x.position = clicked;
  x.shape = MarkerShape::cross;
  x.size = 9.0f * c.px;
  x.outline = Stroke{hidden_color, 1.5f * c.px};
  put(out.items, x);
  if (!q) return q;
  Polyline to;
  to.points = {clicked, *q};
  to.stroke = Stroke{with_alpha(hidden_color, 160), 1.0f * c.px};
  put(out.items, std::move(to));
  return q;
}

// The landmarks a robot at q sees (green) and those in range that walls or racks hide (red).
void lines_of_sight(const Ctx& c, const SightRule& rule, const Point& q, Layer& out) {
  const auto& p = rule.p;
  int seen = 0, hidden = 0;
  for (int i = 0; i < static_cast<int>(p.landmarks.size()); ++i) {
    const auto view = model::field_of_view(p.sensor, p.robot, rule.dz[i]);
    const double d = (p.landmarks[i].position() - q).norm();
    if (d < view.r_min || d > view.r_max) continue;
    const bool through = rule.blocked(q, i);
    Polyline line;
    line.points = {q, p.landmarks[i].position()};
    line.stroke = through ? Stroke{with_alpha(hidden_color, 120), 1.0f * c.px}
                          : Stroke{with_alpha(sight_color, 220), 1.6f * c.px};
    put(out.items, std::move(line));
    (through ? hidden : seen) += 1;
  }
  Marker m;
  m.position = q;
  m.shape = MarkerShape::circle;
  m.size = 9.0f * c.px;
  m.fill = sight_color;
  m.outline = Stroke{rgb(255, 255, 255), 1.5f * c.px};
  put(out.items, m);
  Text t;
  t.position = q;
  t.text = "sees " + std::to_string(seen) + (hidden ? ", " + std::to_string(hidden) + " hidden" : std::string());
  t.size = 12.0f * c.px;
  t.color = ink;
  t.anchor = Anchor::bottom_left;
  t.offset = {8.0f * c.px, -6.0f * c.px};
  t.background = rgb(255, 255, 255, 210);
  t.keep = true;
  put(out.items, std::move(t));
}

}  // namespace

void build_sight(const Ctx& c, Layer& out) {
  const auto& p = *c.in.project;
  if (!c.in.sight_landmark && !c.in.sight_point) return;
  const SightRule rule{p, c.in.occluders ? c.in.occluders : estimation::project_occluders(p), p.robot.sensor_height,
                       p.landmark_dz()};
  if (const auto i = c.in.sight_landmark; i && *i >= 0 && *i < static_cast<int>(p.landmarks.size()))
    seen_from(c, rule, *i, out);
  if (const auto clicked = c.in.sight_point) {
    std::optional<Point> q = clicked;
    if (rule.in_material(*clicked)) q = warn_in_material(c, rule, *clicked, out);
    if (q) lines_of_sight(c, rule, *q, out);
  }
}

}  // namespace waymark::scene::detail
