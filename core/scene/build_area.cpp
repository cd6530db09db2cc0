// Free-navigation areas (docs/model.md, Free navigation): the outline, the coverage map under it and, on
// request, the lanes.
#include <cmath>

#include "core/estimation/coverage.hpp"
#include "core/scene/build_detail.hpp"

namespace waymark::scene::detail {
namespace {

inline constexpr Color area_color = rgb(40, 110, 160);
inline constexpr Color blind_color = rgb(90, 40, 120);

// The colour a cell is drawn in: the ratio's, quantized to 1/20 so that a row of like cells is one band.
Color cell_color(float ratio, bool blind) {
  if (blind) return with_alpha(blind_color, 170);
  const double q = std::round(std::min(ratio, 1.5f) * 20.0) / 20.0;
  return with_alpha(ratio_color(q), 120);
}

}  // namespace

void build_coverage(const Ctx& c, Layer& out) {
  const auto& p = *c.in.project;
  if (p.areas.empty()) return;
  if (c.in.analysis && !c.in.analysis->areas.empty())
    for (const auto& m : estimation::coverage_maps(p, *c.in.analysis)) {
      for (int iy = 0; iy < m.ny; ++iy)
        for (int ix = 0; ix < m.nx;) {
          if (std::isnan(m.at(ix, iy))) {
            ++ix;
            continue;
          }
          const Color col = cell_color(m.at(ix, iy), m.blind_at(ix, iy));
          int end = ix + 1;
          while (end < m.nx && !std::isnan(m.at(end, iy)) && cell_color(m.at(end, iy), m.blind_at(end, iy)) == col)
            ++end;
          const Point a = m.corner(ix, iy), b = m.corner(end, iy + 1);
          put(out.items, shaded({a, {b.x(), a.y()}, b, {a.x(), b.y()}}, col, {none, 0.0f}));
          ix = end;
        }
    }
  for (size_t i = 0; i < p.areas.size(); ++i) {
    const auto& area = p.areas[i];
    Polyline outline;
    outline.points = area.outline;
    outline.closed = true;
    outline.stroke = {area_color, 2.0f * c.px};
    put(out.items, std::move(outline));
    for (const auto& h : area.holes) {
      Polyline hole;
      hole.points = h;
      hole.closed = true;
      hole.stroke = {area_color, 1.5f * c.px};
      put(out.items, std::move(hole));
    }
    Point top = area.outline.front();
    for (const auto& q : area.outline)
      if (q.y() > top.y() || (q.y() == top.y() && q.x() < top.x())) top = q;
    Text t = label(top, area.name + " (free navigation), d_max " + format("%.2f m", p.area_d_max(i)), 12.0f * c.px,
                   area_color, Anchor::bottom_left);
    t.offset = {4.0f * c.px, -4.0f * c.px};
    t.background = rgb(255, 255, 255, 200);
    put(out.items, std::move(t));
  }
}

void build_lanes(const Ctx& c, Layer& out) {
  if (!c.in.analysis) return;
  for (const auto& ta : c.in.analysis->trajectories) {
    if (ta.lin.area < 0 || ta.trajectory.x.empty()) continue;
    Polyline pl;
    if (ta.lin.turn)  // its corner as driven
      for (const auto& x : ta.trajectory.x) pl.points.push_back(x.head<2>());
    else
      pl.points = {ta.trajectory.x.front().head<2>(), ta.trajectory.x.back().head<2>()};
    pl.stroke = {with_alpha(area_color, 90), 1.0f * c.px};
    put(out.items, std::move(pl));
  }
}

}  // namespace waymark::scene::detail
