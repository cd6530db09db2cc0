// The panel: the title block (project, guarantee, p_MC) and the legend of the layers shown.
// Placed in a strip right of the drawing when there is room, else over the top-right corner.
#include <functional>

#include "core/scene/build_detail.hpp"

namespace waymark::scene {
namespace detail {
namespace {

using Symbol = std::function<void(const Point& centre_px, float px, std::vector<Item>& out)>;

struct Entry {
  std::string text;
  float size = 13.0f;  // px before scaling
  Color color = ink;
  Symbol symbol = {};   // drawn in the symbol column; none for title lines
  bool legend = false;  // false: title block
};

constexpr float pad = 12.0f, symbol_w = 30.0f, line_gap = 5.0f;

Symbol line_symbol(Color c, float width) {
  return [=](const Point& p, float px, std::vector<Item>& out) {
    Polyline pl;
    pl.space = Space::screen;
    pl.points = {p - Point(12.0 * px, 0), p + Point(12.0 * px, 0)};
    pl.stroke = {c, width * px};
    put(out, std::move(pl));
  };
}

Symbol marker_symbol(MarkerShape shape, Color fill, Color outline, float size) {
  return [=](const Point& p, float px, std::vector<Item>& out) {
    Marker m;
    m.space = Space::screen;
    m.position = p;
    m.shape = shape;
    m.size = size * px;
    m.fill = fill;
    m.outline = Stroke{outline, 2.0f * px};
    put(out, m);
  };
}

Symbol box_symbol(Color fill, Color outline) {
  return [=](const Point& p, float px, std::vector<Item>& out) {
    Polygon b;
    b.space = Space::screen;
    const double w = 11.0 * px, h = 7.0 * px;
    b.points = {p + Point(-w, h), p + Point(w, h), p + Point(w, -h), p + Point(-w, -h)};
    b.triangles = {{0, 1, 2}, {0, 2, 3}};
    b.fill = fill;
    b.outline = Stroke{outline, 1.5f * px};
    put(out, std::move(b));
  };
}

// The a_t / d_max colour scale as a row of small boxes.
Symbol ratio_symbol() {
  return [](const Point& p, float px, std::vector<Item>& out) {
    const int n = 8;
    const double w = 26.0 * px / n, h = 6.0 * px;
    for (int i = 0; i < n; ++i) {
      Polygon b;
      b.space = Space::screen;
      const double x = p.x() - 13.0 * px + i * w;
      b.points = {{x, p.y() + h}, {x + w, p.y() + h}, {x + w, p.y() - h}, {x, p.y() - h}};
      b.triangles = {{0, 1, 2}, {0, 2, 3}};
      b.fill = ratio_color(1.1 * (i + 0.5) / n);
      put(out, std::move(b));
    }
  };
}

// The title block: the project, its sensor and guarantee, the real loop's verdict and each route's or area's.
void title_entries(const SceneInput& in, std::vector<Entry>& e) {
  const auto& p = *in.project;
  e.push_back({p.name.empty() ? std::string("(unnamed project)") : p.name, 18.0f});
  e.push_back({"sensor " + std::string(model::to_string(p.sensor)) + ", fov " +
               (p.robot.r_min > 0.0 ? format("%.2g", p.robot.r_min) + "-" : std::string()) +
               format("%.2g m", p.view().r_max)});
  std::string guarantee = "p_min " + format("%.4g", p.p_min) + ", d_max " + format("%.2f m", p.d_max);
  if (!p.regions.empty()) guarantee += " (regions own)";
  e.push_back({guarantee});
  e.push_back({std::to_string(p.landmarks.size()) + (p.landmarks.size() == 1 ? " landmark" : " landmarks")});
  if (in.montecarlo) {
    const auto& v = in.montecarlo->verdict;
    const Color c = !v                              ? ink
                    : *v == project::Verdict::meets ? rgb(26, 120, 60)
                    : *v == project::Verdict::fails ? failure_color
                                                    : rgb(190, 110, 0);
    e.push_back({project::montecarlo_verdict_line(*in.montecarlo), 13.0f, c});
    e.push_back({project::montecarlo_numbers_line(*in.montecarlo)});
  } else {
    e.push_back({"p_MC not run", 13.0f, rgb(120, 120, 120)});
  }
  if (!in.analysis) return;
  for (const auto& area : in.analysis->areas) {
    const bool ok = area.holds();
    char buf[64];
    std::snprintf(buf, sizeof buf, " hold, %.0f m  ", area.length);
    e.push_back({area.name + " (area): " + area.holding_text() + buf + project::apriori_word(ok), 13.0f,
                 ok ? rgb(26, 120, 60) : failure_color});
  }
  for (const auto& ta : in.analysis->trajectories) {
    if (ta.lin.area >= 0) continue;
    const bool ok = ta.guarantee_holds();
    e.push_back({ta.trajectory.name + ": t_max " + std::to_string(ta.apriori.t_max) + " / " +
                     std::to_string(ta.trajectory.T()) + "  " + project::apriori_word(ok),
                 13.0f, ok ? rgb(26, 120, 60) : failure_color});
  }
}

using AddEntry = std::function<void(std::string, Symbol)>;

// The legend of the plan itself: routes, markers, areas, regions, ellipses, failures and the field of view.
void plan_legend(const SceneInput& in, const LayerSet& layers, const BuildOptions& o, const AddEntry& add) {
  const auto& p = *in.project;
  if (layers.has(LayerId::trajectories)) {
    const auto names = trajectory_names(in);
    for (size_t i = 0; i < names.size() && i < 6; ++i)
      add(names[i].empty() ? "trajectory" : names[i], line_symbol(trajectory_color(static_cast<int>(i)), 2.5f));
    if (!names.empty()) add("direction of travel", marker_symbol(MarkerShape::arrow, ink, none, 12.0f));
  }
  if (layers.has(LayerId::landmarks)) {
    add("marker (number)", marker_symbol(MarkerShape::triangle, landmark_color, none, 14.0f));
    bool any_fixed = false;
    for (const auto& l : p.landmarks) any_fixed |= l.fixed;
    if (any_fixed) add("installed landmark", marker_symbol(MarkerShape::triangle, fixed_landmark_color, none, 14.0f));
  }
  if (layers.has(LayerId::coverage) && !p.areas.empty()) {
    add("free-navigation area", line_symbol(rgb(40, 110, 160), 2.0f));
    add("coverage: worst a / d_max over the lanes per cell", ratio_symbol());
    if (p.robot.min_visible > 0)
      add("blind cell: fewer than " + std::to_string(p.robot.min_visible) + " in view",
          box_symbol(with_alpha(rgb(90, 40, 120), 170), rgb(90, 40, 120)));
  }
  if (layers.has(LayerId::regions) && !p.regions.empty())
    add("region with own d_max", box_symbol(with_alpha(region_color, 48), region_color));
  if (layers.has(LayerId::regions) && !p.mounting.forbidden.empty())
    add("no mounting", box_symbol(with_alpha(forbidden_color, 60), forbidden_color));
  if (layers.has(LayerId::ellipses) && in.analysis) {
    const int k = std::max(1, o.ellipse_every);
    add(format("%.4g", p.p_min) + " ellipse" + (k == 1 ? ", every step" : ", every " + std::to_string(k) + " steps"),
        marker_symbol(MarkerShape::circle, none, ratio_color(0.3), 14.0f));
    add("colour: a_t / d_max, 0 .. 1+", ratio_symbol());
  }
  if (layers.has(LayerId::failures) && in.analysis && !in.analysis->guarantee_holds()) {
    add("a_t > d_max (fails)", line_symbol(with_alpha(failure_color, 110), 8.0f));
    if (layers.has(LayerId::ellipses))
      add(format("no ellipse past %gx d_max: the stretch shows it", ellipse_cap_ratio), {});
  }
  if (layers.has(LayerId::fov) && !p.landmarks.empty())
    add("field of view " + format("%.2g m", p.view().r_max),
        marker_symbol(MarkerShape::circle, with_alpha(fov_color, 14), with_alpha(fov_color, 130), 18.0f));
}

// The legend of a formation (003): robots, relative measurements and P_inf's ellipses.
void formation_legend(const FormationInput& f, const AddEntry& add) {
  add("robot", marker_symbol(MarkerShape::circle, robot_color, none, 14.0f));
  add("robot with absolute sensor", marker_symbol(MarkerShape::circle, absolute_robot_color, none, 14.0f));
  add("relative measurement (RPMG)", line_symbol(rgb(140, 140, 140), 1.5f));
  const double k = formation_exaggeration(f);
  if (f.trace_P >= 0) {
    add(format("%.4g", f.p) + " ellipse of P_inf" + (k > 1.0 ? format(", drawn %gx", k) : ""),
        marker_symbol(MarkerShape::circle, with_alpha(robot_color, 28), with_alpha(robot_color, 220), 14.0f));
    add("trace(P_inf) " + format("%.4g m^2", f.trace_P), {});
  }
  if (f.d_min > 0) add("d_min " + format("%.3g m", f.d_min) + " between robots", {});
}

std::vector<Entry> entries(const SceneInput& in, const LayerSet& layers, const BuildOptions& o) {
  std::vector<Entry> e;
  if (layers.has(LayerId::title)) title_entries(in, e);
  if (!layers.has(LayerId::legend)) return e;
  const AddEntry add = [&e](std::string text, Symbol s) { e.push_back({std::move(text), 13.0f, ink, std::move(s), true}); };
  plan_legend(in, layers, o, add);
  if (layers.has(LayerId::formation) && in.formation) formation_legend(*in.formation, add);
  return e;
}

double entries_width(const std::vector<Entry>& e, float px) {
  double w = 200.0 * px;
  for (const auto& x : e) w = std::max(w, text_width(x.text, x.size * px) + (x.legend ? symbol_w * px : 0.0));
  return w + 2.0 * pad * px;
}

}  // namespace

void build_panel(const Ctx& c, Layer* out_title, Layer* out_legend) {
  const auto e = entries(c.in, c.layers, c.o);
  if (e.empty()) return;
  const float px = c.px;
  const double w = entries_width(e, px);
  double h = 2.0 * pad * px;
  for (const auto& x : e) h += (x.size + line_gap) * px;
  if (out_legend && out_title) h += 10.0 * px;  // a gap between title block and legend
  // Right of the drawing when there is room, else over the top-right corner.
  const double margin = 16.0 * px;
  const double x0 = c.view.width - w - margin;
  const double y0 = margin;
  Layer* first = out_title ? out_title : out_legend;
  Polygon box;
  box.space = Space::screen;
  box.points = {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}};
  box.triangles = {{0, 1, 2}, {0, 2, 3}};
  box.fill = rgb(255, 255, 255);  // opaque: over the drawing, nothing shows through the legend
  box.outline = Stroke{rgb(170, 170, 170), 1.0f * px};
  put(first->items, std::move(box));
  double y = y0 + pad * px;
  bool in_legend = false;
  for (const auto& x : e) {
    Layer* out = x.legend ? (out_legend ? out_legend : first) : (out_title ? out_title : first);
    if (x.legend && !in_legend && out_title) {
      y += 10.0 * px;
      Polyline rule;
      rule.space = Space::screen;
      rule.points = {{x0 + pad * px, y - 7.0 * px}, {x0 + w - pad * px, y - 7.0 * px}};
      rule.stroke = {rgb(210, 210, 210), 1.0f * px};
      put(out->items, std::move(rule));
    }
    in_legend = x.legend;
    const double line_h = x.size * px;
    double tx = x0 + pad * px;
    if (x.legend) {
      if (x.symbol) x.symbol(Point(tx + 13.0 * px, y + 0.5 * line_h), px, out->items);
      tx += symbol_w * px;
    }
    Text t;
    t.space = Space::screen;
    t.position = {tx, y};
    t.text = x.text;
    t.size = static_cast<float>(line_h);
    t.color = x.color;
    t.anchor = Anchor::top_left;
    put(out->items, std::move(t));
    y += (x.size + line_gap) * px;
  }
}

}  // namespace detail

double panel_width(const SceneInput& in, const LayerSet& layers, const BuildOptions& o) {
  if (!layers.has(LayerId::legend) && !layers.has(LayerId::title)) return 0.0;
  return detail::entries_width(detail::entries(in, layers, o), o.px);
}

}  // namespace waymark::scene
