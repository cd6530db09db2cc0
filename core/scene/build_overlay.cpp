// The view-dependent layers: metric grid with labels, scale bar.
#include <cmath>

#include "core/scene/build_detail.hpp"

namespace waymark::scene::detail {

void build_grid(const Ctx& c, Layer& out) {
  const View& v = c.view;
  Eigen::Vector4d r = v.world_rect();
  if (!c.o.grid_everywhere) {
    const Eigen::Vector4d& b = c.content;
    r = {std::max(r[0], b[0]), std::max(r[1], b[1]), std::min(r[2], b[2]), std::min(r[3], b[3])};
    if (r[2] <= r[0] || r[3] <= r[1]) return;
  }
  // At least 40 px between lines; every fifth line darker and labelled.
  const double step = nice_step(40.0 * c.px / v.px_per_m);
  const Color minor = rgb(228, 228, 228), major = rgb(200, 200, 200);
  const float label_size = 11.0f * c.px;
  const double max_lines = 4000;  // a guard against absurd zoom levels
  auto lines = [&](int axis) {
    const double lo = r[axis], hi = r[axis + 2];
    const long long i0 = static_cast<long long>(std::ceil(lo / step));
    const long long i1 = static_cast<long long>(std::floor(hi / step));
    if (i1 - i0 > max_lines) return;
    for (long long i = i0; i <= i1; ++i) {
      const double w = static_cast<double>(i) * step;
      const bool is_major = i % 5 == 0;
      Polyline pl;
      pl.stroke = {is_major ? major : minor, 1.0f * c.px};
      if (axis == 0)
        pl.points = {{w, r[1]}, {w, r[3]}};
      else
        pl.points = {{r[0], w}, {r[2], w}};
      put(out.items, std::move(pl));
      if (!is_major && step * v.px_per_m < 70.0 * c.px) continue;
      // Labels in screen space along the hall's lower and left edges, kept inside the viewport.
      const auto& b = c.in.project->bounds;
      Text t;
      t.space = Space::screen;
      t.text = format(step < 1.0 ? "%.1f" : "%.0f", w);
      t.size = label_size;
      t.color = rgb(110, 110, 110);
      if (axis == 0) {
        const Eigen::Vector2d p = v.to_pixel({w, b[1]});
        t.position = {p.x(), std::clamp(p.y() + 4.0 * c.px, 0.0, v.height - 1.5 * label_size)};
        t.anchor = Anchor::top;
      } else {
        const Eigen::Vector2d p = v.to_pixel({b[0], w});
        t.position = {std::clamp(p.x() - 5.0 * c.px, 2.5 * label_size, static_cast<double>(v.width)), p.y()};
        t.anchor = Anchor::right;
      }
      put(out.items, std::move(t));
    }
  };
  lines(0);
  lines(1);
}

void build_scale_bar(const Ctx& c, Layer& out) {
  const View& v = c.view;
  // A round length of 80 to 200 px, drawn in halves (black, white) like a surveyor's bar.
  const double len_m = nice_step(80.0 * c.px / v.px_per_m);
  const double len_px = len_m * v.px_per_m;
  const double pad = 10.0 * c.px, h = 7.0 * c.px, label = 12.0f * c.px;
  const double x0 = 16.0 * c.px, y1 = v.height - 16.0 * c.px;  // bar's bottom-left
  Polygon box;
  box.space = Space::screen;
  box.points = {{x0 - pad, y1 + pad},
                {x0 + len_px + pad, y1 + pad},
                {x0 + len_px + pad, y1 - h - label - 2 * pad},
                {x0 - pad, y1 - h - label - 2 * pad}};
  box.triangles = {{0, 1, 2}, {0, 2, 3}};
  box.fill = rgb(255, 255, 255, 230);
  box.outline = Stroke{rgb(180, 180, 180), 1.0f * c.px};
  put(out.items, std::move(box));
  for (int half = 0; half < 2; ++half) {
    Polygon seg;
    seg.space = Space::screen;
    const double a = x0 + half * 0.5 * len_px, b = a + 0.5 * len_px;
    seg.points = {{a, y1}, {b, y1}, {b, y1 - h}, {a, y1 - h}};
    seg.triangles = {{0, 1, 2}, {0, 2, 3}};
    seg.fill = half == 0 ? ink : rgb(255, 255, 255);
    seg.outline = Stroke{ink, 1.0f * c.px};
    put(out.items, std::move(seg));
  }
  Text t;
  t.space = Space::screen;
  t.position = {x0 + 0.5 * len_px, y1 - h - 3.0 * c.px};
  t.text = len_m < 1.0 ? format("%.0f cm", len_m * 100.0) : format("%g m", len_m);
  t.size = static_cast<float>(label);
  t.color = ink;
  t.anchor = Anchor::bottom;
  put(out.items, std::move(t));
}

}  // namespace waymark::scene::detail
