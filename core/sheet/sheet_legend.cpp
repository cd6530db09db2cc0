#include "core/sheet/sheet_parts.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <unordered_map>

#include "core/base/error.hpp"
#include "core/model/geometry.hpp"
#include "core/project/numbering.hpp"
#include "core/scene/build.hpp"
#include "core/scene/geometry.hpp"
#include "core/scene/input.hpp"
#include "core/sheet/cairo_sink.hpp"

namespace waymark::sheet::detail {

// ---- The page around the drawing.

// North: an arrow about `c`, turned by the project's north (0: up the sheet), in the column beside the
// scale bar, where it covers no marker.
void north_arrow(double north_deg, const Point& c, std::vector<scene::Item>& out) {
  const double a = north_deg * M_PI / 180.0;
  const Point dir{-std::sin(a), -std::cos(a)}, side{dir.y(), -dir.x()};
  scene::Polygon head;
  head.space = Space::screen;
  head.points = {c + 14.0 * dir, c - 8.0 * dir + 6.0 * side, c - 3.0 * dir, c - 8.0 * dir - 6.0 * side};
  head.triangles = {{0, 1, 2}, {0, 2, 3}};
  head.fill = ink;
  out.emplace_back(std::move(head));
  const Point n = c + 24.0 * dir;
  out.emplace_back(text(n.x(), n.y(), "N", 9.0f, Anchor::centre));
}

void axis_titles(const Eigen::Vector4d& box, std::vector<scene::Item>& out) {
  out.emplace_back(text(box[0] + 0.5 * box[2], box[1] + box[3] - 3.0, "x (m)", 7.5f, Anchor::bottom));
  out.emplace_back(text(box[0] + 4.0, box[1] + 3.0, "y (m)", 7.5f, Anchor::top_left));
}

void fails_banner(const Document& d, const Eigen::Vector4d& frame, std::vector<scene::Item>& out) {
  if (!d.apriori_fails && !d.montecarlo_fails) return;
  std::string why = d.apriori_fails && d.montecarlo_fails ? "the a-priori guarantee and the Monte Carlo check fail"
                    : d.apriori_fails                     ? "the a-priori guarantee fails"
                                                          : "the Monte Carlo check fails";
  const double w = std::min(frame[2] - 80.0, 420.0), x = frame[0] + 0.5 * (frame[2] - w), y = frame[1] + 8.0;
  out.emplace_back(box(x, y, w, 20.0, red, {red, 1.0f}));
  out.emplace_back(text(x + 0.5 * w, y + 10.0, "FAILS: " + why + "; do not install this plan", 10.0f, Anchor::centre,
                        scene::rgb(255, 255, 255)));
}

// The legend: each symbol of the drawing with what it means. Returns its height.
double legend(const Document& d, double x, double y, double w, std::vector<scene::Item>& out) {
  out.emplace_back(text(x, y, "Legend", 10.0f));
  double yy = y + 15.0;
  auto row = [&](auto&& draw_symbol, const std::string& what) {
    draw_symbol(Point{x + 10.0, yy + 4.5});
    const auto lines = wrap(*d.measure, what, 7.0f, w - 24.0);
    for (size_t i = 0; i < lines.size(); ++i) out.emplace_back(text(x + 24.0, yy + 8.5 * i, lines[i], 7.0f));
    yy += 11.0 + 8.5 * (lines.size() - 1);
  };
  if (d.list.family.empty()) {
    row(
        [&](Point c) {
          out.emplace_back(symbol(c, scene::MarkerShape::triangle, marker_pt, marker_ink, Space::screen));
        },
        "marker \"12\": number 12");
  } else {
    row(
        [&](Point c) {
          auto sym = symbol(c, scene::MarkerShape::tag, marker_pt, marker_ink, Space::screen);
          sym.angle = 0.5 * M_PI;
          out.emplace_back(sym);
        },
        "marker \"12 #48\": number 12, code 48 of " + d.list.family + " printed on it");
    bool down = false, up = false, vertical = false;
    for (const auto& r : d.list.rows)
      (r.facing == installation::Facing::down ? down : r.facing == installation::Facing::up ? up : vertical) = true;
    row([&](Point) {}, vertical && !down && !up ? "  its point: where its face looks (table: top deg)"
                                                : "  its point: the printed image's top edge (table: top deg)");
    row([&](Point) {}, vertical && !down && !up ? std::string("  mount it upright, its face toward the point")
                                                : std::string("  mount it face ") +
                                                      (down && up ? "down (up below the sensor)"
                                                       : down     ? "down"
                                                                  : "up") +
                                                      ", the top edge toward the point");
  }
  row([&](Point c) { out.emplace_back(line(c - Point(8, 0), c + Point(8, 0), 1.8f, scene::trajectory_color(0))); },
      "route the robot drives, with its p_min ellipses");
  row(
      [&](Point c) {
        out.emplace_back(box(c.x() - 8, c.y() - 4, 16, 8, scene::with_alpha(zone_ink, 48), {zone_ink, 1.0f}));
      },
      "zone with its own d_max (pick and place)");
  if (!d.p->areas.empty()) {
    row([&](Point c) { out.emplace_back(line(c - Point(8, 0), c + Point(8, 0), 1.5f, scene::rgb(40, 110, 160))); },
        "free-navigation area: robots drive any path inside");
    // The coverage band: the ratio colours from 0 to past 1, as the drawing fills the area's cells.
    row(
        [&](Point c) {
          for (int i = 0; i < 8; ++i)
            out.emplace_back(box(c.x() - 8 + 2.0 * i, c.y() - 4, 2.0, 8,
                                 scene::with_alpha(scene::ratio_color(1.5 * (i + 0.5) / 8), 150), {scene::none, 0.0f}));
        },
        "coverage: the worst a / d_max of the area's lanes in each cell, green 0 to orange 1, red beyond");
    if (d.p->robot.min_visible > 0)
      row(
          [&](Point c) {
            out.emplace_back(
                box(c.x() - 8, c.y() - 4, 16, 8, scene::with_alpha(scene::rgb(90, 40, 120), 170), {scene::none, 0.0f}));
          },
          "blind cell: fewer than " + std::to_string(d.p->robot.min_visible) + " landmarks in view");
  }
  row([&](Point c) { out.emplace_back(symbol(c, scene::MarkerShape::diamond, 8.0f, reference_ink, Space::screen)); },
      "reference points " + d.list.ref_a.name + ", " + d.list.ref_b.name + ": the table's distances start here");
  if (d.apriori_fails)
    row(
        [&](Point c) {
          scene::Marker m = symbol(c, scene::MarkerShape::cross, 8.0f, scene::none, Space::screen);
          m.outline = {red, 1.5f};
          out.emplace_back(m);
        },
        "where the guarantee first fails on a route");
  return yy - y;
}

// The scale bar, in the column beside the drawing (never over a marker): a round length in halves, black
// and white, with its ends numbered. Returns its height.
double scale_bar(int scale, double x, double y, double w, std::vector<scene::Item>& out) {
  const double ppm = 1000.0 * pt_per_mm / scale;
  double len = 1.0;
  for (double step : {1.0, 2.0, 5.0, 10.0, 20.0, 25.0, 50.0, 100.0, 200.0, 250.0, 500.0, 1000.0, 2000.0, 5000.0})
    if (step * ppm <= 0.6 * w) len = step;
  const double px = len * ppm, bar_y = y + 11.0, h = 5.0;
  out.emplace_back(text(x, y, "Scale 1:" + std::to_string(scale), 7.5f));
  for (int half = 0; half < 2; ++half)
    out.emplace_back(
        box(x + half * 0.5 * px, bar_y, 0.5 * px, h, half == 0 ? ink : scene::rgb(255, 255, 255), {ink, 0.6f}));
  auto tick = [&](double at, const std::string& s) {
    out.emplace_back(text(x + at, bar_y + h + 2, s, 6.5f, Anchor::top));
  };
  tick(0.0, "0");
  tick(0.5 * px, fmt("%g", 0.5 * len));
  tick(px, fmt("%g m", len));
  return 11.0 + h + 2 + 8.0;
}

// What the page draws over the drawing (north arrow, axis titles, banner, the overview's tile names), as
// boxes in the drawing's own coordinates, for its labels to keep clear of.
std::vector<Eigen::Vector4d> over_the_drawing(const Document& d, const std::vector<scene::Item>& items,
                                              const Eigen::Vector4d& box) {
  std::vector<Eigen::Vector4d> out;
  const scene::View page;
  const Eigen::Vector4d shift(box[0], box[1], box[0], box[1]);
  auto add = [&](const Eigen::Vector4d& b) {
    if (b[2] > box[0] && b[0] < box[0] + box[2] && b[3] > box[1] && b[1] < box[1] + box[3]) out.push_back(b - shift);
  };
  for (const auto& it : items) {
    if (const auto* t = std::get_if<scene::Text>(&it)) add(d.measure->box(*t, page));
    if (const auto* g = std::get_if<scene::Polygon>(&it); g && scene::visible(g->fill)) {
      Eigen::Vector4d b(1e300, 1e300, -1e300, -1e300);
      for (const auto& q : g->points)
        b << std::min(b[0], q.x()), std::min(b[1], q.y()), std::max(b[2], q.x()), std::max(b[3], q.y());
      if ((b[2] - b[0]) * (b[3] - b[1]) < 0.25 * box[2] * box[3]) add(b);
    }
  }
  return out;
}

}  // namespace waymark::sheet::detail
