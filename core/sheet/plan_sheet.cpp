#include "core/sheet/plan_sheet.hpp"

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

namespace waymark::sheet {
namespace {

using scene::Anchor;
using scene::Point;
using scene::Space;

constexpr double pt_per_mm = 72.0 / 25.4;
constexpr scene::Color ink = scene::rgb(30, 30, 30), rule = scene::rgb(150, 150, 150);
constexpr scene::Color red = scene::rgb(215, 25, 28), marker_ink = scene::rgb(20, 20, 20);
constexpr scene::Color code_ink = scene::rgb(170, 20, 20), zone_ink = scene::rgb(230, 140, 20);
constexpr scene::Color reference_ink = scene::rgb(20, 90, 170);
constexpr float label_pt = 6.5f, marker_pt = 7.0f;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

scene::Text text(double x, double y, std::string s, float size, Anchor a = Anchor::top_left, scene::Color c = ink,
                 Space space = Space::screen) {
  scene::Text t;
  t.space = space;
  t.position = {x, y};
  t.text = std::move(s);
  t.size = size;
  t.anchor = a;
  t.color = c;
  return t;
}

scene::Polyline line(Point a, Point b, float w, scene::Color c = rule) {
  scene::Polyline l;
  l.space = Space::screen;
  l.points = {a, b};
  l.stroke = {c, w};
  return l;
}

scene::Polygon box(double x, double y, double w, double h, scene::Color fill, scene::Stroke s) {
  scene::Polygon g;
  g.space = Space::screen;
  g.points = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
  g.triangles = {{0, 1, 2}, {0, 2, 3}};
  g.fill = fill;
  g.outline = s;
  return g;
}

scene::Marker symbol(Point at, scene::MarkerShape shape, float size, scene::Color fill, Space space) {
  scene::Marker m;
  m.position = at;
  m.shape = shape;
  m.size = size;
  m.fill = fill;
  m.outline = {scene::rgb(255, 255, 255), 0.8f};
  m.space = space;
  return m;
}

struct Document {
  const project::Project* p = nullptr;
  const estimation::ProjectAnalysis* analysis = nullptr;
  installation::InstallationList list;
  std::string author, revision, date;
  Paper paper = Paper::a4;
  std::optional<project::MonteCarloSummary> montecarlo;
  bool apriori_fails = false, montecarlo_fails = false;
  const TextMeasure* measure = nullptr;
  std::vector<double> column_widths;  // pt, the widest cell of each of the table's columns
};

// `s` broken at spaces into lines no wider than `width` as printed (a word wider than that alone on its line).
std::vector<std::string> wrap(const TextMeasure& m, const std::string& s, float size, double width) {
  std::vector<std::string> lines;
  std::string line;
  size_t i = 0;
  while (i <= s.size()) {
    const size_t j = std::min(s.find(' ', i), s.size());
    const std::string word = s.substr(i, j - i);
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && m.width(longer, size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
    i = j + 1;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

// ---- Labels that cover nothing: a grid of occupied boxes (pt) on the drawing.
class Occupancy {
 public:
  void add(const Eigen::Vector4d& b) {
    for_cells(b, [&](std::int64_t k) { cells_[k].push_back(b); });
  }
  // The area of `b` that placed boxes cover (counted once per box and cell); the count stops once it passes
  // `enough`, so that a place already worse than the best found costs little (10,000 markers at one spot).
  double overlap(const Eigen::Vector4d& b, double enough = std::numeric_limits<double>::infinity()) const {
    double area = 0.0;
    for_cells(b, [&](std::int64_t k) {
      if (area > enough) return;
      if (auto it = cells_.find(k); it != cells_.end())
        for (const auto& o : it->second) {
          const double w = std::min(b[2], o[2]) - std::max(b[0], o[0]), h = std::min(b[3], o[3]) - std::max(b[1], o[1]);
          if (w > 0 && h > 0) area += w * h;
          if (area > enough) return;
        }
    });
    return area;
  }

 private:
  static constexpr double cell = 24.0;
  template <class F>
  static void for_cells(const Eigen::Vector4d& b, F f) {
    const long i0 = static_cast<long>(std::floor(b[0] / cell)), i1 = static_cast<long>(std::floor(b[2] / cell));
    const long j0 = static_cast<long>(std::floor(b[1] / cell)), j1 = static_cast<long>(std::floor(b[3] / cell));
    if (i1 - i0 > 64 || j1 - j0 > 64) return;
    for (long i = i0; i <= i1; ++i)
      for (long j = j0; j <= j1; ++j)
        f(static_cast<std::int64_t>((std::uint64_t{static_cast<std::uint32_t>(i)} << 32) |
                                    static_cast<std::uint32_t>(j)));
  }
  std::unordered_map<std::int64_t, std::vector<Eigen::Vector4d>> cells_;
};

// Each marker symbol's box on the drawing (pt), for the scene's own labels to keep clear of.
std::vector<Eigen::Vector4d> symbol_boxes(const Document& d, const scene::View& v) {
  std::vector<Eigen::Vector4d> out;
  const double half = 0.5 * marker_pt;
  for (const auto& r : d.list.rows) {
    const Point q = v.to_pixel({r.x, r.y});
    if (q.x() > -50 && q.y() > -50 && q.x() < v.width + 50 && q.y() < v.height + 50)
      out.push_back({q.x() - half, q.y() - half, q.x() + half, q.y() + half});
  }
  return out;
}

// What marker labels keep clear of. Hard: every text of the scene, every marker symbol, the reference
// points and what the page draws over the drawing (`reserved`); a label there is a collision. Soft: the
// routes (sampled every 3 pt) and the zones' outlines, covered only where nothing else is free.
struct Obstacles {
  Occupancy hard, soft;
};

Obstacles obstacles(const Document& d, const scene::View& v, const scene::Scene& s,
                    const std::vector<Eigen::Vector4d>& reserved) {
  Obstacles occ;
  const double w = v.width, h = v.height;
  auto inside = [&](const Point& q) { return q.x() > -50 && q.y() > -50 && q.x() < w + 50 && q.y() < h + 50; };
  auto sample = [&](const std::vector<Point>& pts, bool closed, double half) {
    const size_t n = pts.size();
    for (size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
      const Point a = v.to_pixel(pts[i]), b = v.to_pixel(pts[(i + 1) % n]);
      const int steps = std::min(100000, static_cast<int>((b - a).norm() / 3.0) + 1);
      for (int k = 0; k <= steps; ++k) {
        const Point q = a + (b - a) * (static_cast<double>(k) / steps);
        if (inside(q)) occ.soft.add({q.x() - half, q.y() - half, q.x() + half, q.y() + half});
      }
    }
  };
  for (const auto& t : d.p->trajectories) {
    std::vector<Point> pts;
    for (const auto& wp : t.waypoints) pts.push_back(wp.p);
    sample(pts, t.closed, 2.0);
  }
  for (const auto& r : d.p->regions) sample(r.polygon, true, 1.0);
  for (const auto& layer : s.layers)
    for (const auto& it : layer.items)
      if (const auto* t = std::get_if<scene::Text>(&it); t && !t->text.empty()) occ.hard.add(d.measure->box(*t, v));
  for (const auto& b : reserved) occ.hard.add(b);
  for (const auto& b : symbol_boxes(d, v)) occ.hard.add(b);
  for (const auto* ref : {&d.list.ref_a, &d.list.ref_b}) {
    const Point q = v.to_pixel(ref->p);
    occ.hard.add({q.x() - 5, q.y() - 5, q.x() + 5, q.y() + 5});
  }
  return occ;
}

// A reference point's name: below right of its diamond, else the first corner around it that is free.
scene::Text reference_label(const Document& d, const installation::ReferencePoint& ref, const scene::View& v,
                            const Occupancy& taken) {
  scene::Text t = text(ref.p.x(), ref.p.y(), ref.name, 8.0f, Anchor::top_left, reference_ink, Space::world);
  const std::pair<Anchor, Eigen::Vector2f> corners[] = {{Anchor::top_left, {5.0f, 4.0f}},
                                                        {Anchor::top_right, {-5.0f, 4.0f}},
                                                        {Anchor::bottom_left, {5.0f, -4.0f}},
                                                        {Anchor::bottom_right, {-5.0f, -4.0f}}};
  for (const auto& [anchor, offset] : corners) {
    t.anchor = anchor;
    t.offset = offset;
    if (taken.overlap(d.measure->box(t, v)) == 0.0) return t;
  }
  t.anchor = corners[0].first;
  t.offset = corners[0].second;
  return t;
}

// Each marker's group: its symbol and "number #code" beside it, at the first of eight places around it that
// collides with nothing (no text, symbol or reserved box), covers no route and stays on the drawing; else
// the place that collides least. `all_labels` false (an overview): a label that would collide is left out;
// the tiles and the table carry it. `collisions`: the labels on the drawing that collide.
std::vector<SheetGroup> marker_groups(const Document& d, const scene::View& v, const scene::Scene& s,
                                      const std::vector<Eigen::Vector4d>& reserved, bool all_labels,
                                      int* collisions = nullptr,
                                      std::vector<Eigen::Vector4d>* collided_boxes = nullptr) {
  Obstacles occ = obstacles(d, v, s, reserved);
  std::vector<scene::Text> ref_labels;
  for (const auto* ref : {&d.list.ref_a, &d.list.ref_b}) {
    ref_labels.push_back(reference_label(d, *ref, v, occ.hard));
    occ.hard.add(d.measure->box(ref_labels.back(), v));
  }
  std::vector<SheetGroup> out;
  const double gap = 0.5 * marker_pt + 1.0, air = 0.6;  // pt kept free around a label
  struct Place {
    Anchor anchor;
    float dx, dy;
  };
  const Place places[] = {{Anchor::bottom_left, 1, -1}, {Anchor::top_left, 1, 1}, {Anchor::bottom_right, -1, -1},
                          {Anchor::top_right, -1, 1},   {Anchor::left, 1.4f, 0},  {Anchor::right, -1.4f, 0},
                          {Anchor::bottom, 0, -1.4f},   {Anchor::top, 0, 1.4f}};
  auto outside = [&](const Eigen::Vector4d& b) {
    const double area = (b[2] - b[0]) * (b[3] - b[1]);
    const double in_w = std::max(0.0, std::min(b[2], double(v.width)) - std::max(b[0], 0.0)),
                 in_h = std::max(0.0, std::min(b[3], double(v.height)) - std::max(b[1], 0.0));
    return area - in_w * in_h;
  };
  int collided = 0;
  for (const auto& r : d.list.rows) {
    SheetGroup g;
    g.id = "marker-" + std::to_string(r.number);
    const Point at{r.x, r.y};
    auto sym = symbol(at, r.code >= 0 ? scene::MarkerShape::tag : scene::MarkerShape::triangle, marker_pt, marker_ink,
                      Space::world);
    sym.angle = installation::top_edge(r);
    g.items.emplace_back(sym);
    const Point q = v.to_pixel(at);
    const bool on_sheet = q.x() >= 0 && q.y() >= 0 && q.x() <= v.width && q.y() <= v.height;
    std::string label = std::to_string(r.number);
    if (r.code >= 0) label += " #" + std::to_string(r.code);
    std::optional<scene::Text> best;
    double best_hard = 0.0, best_cost = 1e300;
    Eigen::Vector4d best_box;
    // Beside the marker first; where a cluster leaves no room there, three times as far with a leader line.
    int best_ring = 0;
    for (int ring = 1; ring <= 2 && best_cost > 0.0; ++ring)
      for (const auto& pl : places) {
        const double reach = ring == 1 ? gap : 3.0 * gap;
        scene::Text t = text(r.x, r.y, label, label_pt, pl.anchor, code_ink, Space::world);
        t.offset = {static_cast<float>(pl.dx * reach), static_cast<float>(pl.dy * reach)};
        t.background = scene::rgb(255, 255, 255, 215);
        const Eigen::Vector4d tight = d.measure->box(t, v), b = tight + Eigen::Vector4d(-air, -air, air, air);
        // A far label costs a little more than a near one that covers a route over a fifth of its box. The
        // air around it is kept where it can be: touching another's air is no collision.
        // Covered four times over is buried: counting further tells places apart no better.
        const double buried = 4.0 * (b[2] - b[0]) * (b[3] - b[1]);
        // What would stand outside the drawing is cut off by its frame: as bad as covering a marker.
        const double hard = occ.hard.overlap(tight, std::min(buried, best_cost / 1e3)) + outside(tight);
        if (1e3 * hard >= best_cost) continue;
        const double cost = 1e3 * hard + 10.0 * occ.hard.overlap(b, std::min(buried, best_cost / 10.0)) +
                            occ.soft.overlap(b, std::min(buried, best_cost)) + 10.0 * outside(b) +
                            (ring == 2 ? 0.2 * (b[2] - b[0]) * (b[3] - b[1]) : 0.0);
        if (!best || cost < best_cost) best = t, best_hard = hard, best_cost = cost, best_box = tight, best_ring = ring;
        if (cost == 0.0) break;
      }
    if (on_sheet && best && (all_labels || best_hard == 0.0)) {
      collided += best_hard > 0.0;
      if (best_hard > 0.0 && collided_boxes) collided_boxes->push_back(best_box);
      occ.hard.add(best_box);
      if (best_ring == 2) {
        // The leader: from the symbol's edge to the label box's nearest point.
        const Point c = q,
                    near{std::clamp(c.x(), best_box[0], best_box[2]), std::clamp(c.y(), best_box[1], best_box[3])};
        const Point from = c + (near - c).normalized() * (0.5 * marker_pt);
        scene::Polyline lead;
        lead.space = Space::world;
        lead.points = {v.to_world(from), v.to_world(near)};
        lead.stroke = {code_ink, 0.4f};
        g.items.emplace_back(std::move(lead));
      }
      g.items.emplace_back(*best);
    }
    out.push_back(std::move(g));
  }
  for (int k = 0; k < 2; ++k) {
    const auto& ref = k == 0 ? d.list.ref_a : d.list.ref_b;
    SheetGroup g;
    g.id = "reference-" + ref.name;
    g.items.emplace_back(symbol(ref.p, scene::MarkerShape::diamond, 8.0f, reference_ink, Space::world));
    g.items.emplace_back(ref_labels[k]);
    out.push_back(std::move(g));
  }
  if (collisions) *collisions = collided;
  return out;
}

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

// The title block: what the plan is, the guarantee it was made for, and the document's fields.
// `scale`: this sheet's own (the overview's where tiled); `tile_scale`: the tiles' (0: not tiled).
double title_block(const Document& d, int scale, int tile_scale, int page, int pages, double x, double y_bottom,
                   double w, std::vector<scene::Item>& out) {
  const auto& p = *d.p;
  struct Line {
    std::string text;
    float size;
    bool fails = false;  // a verdict that fails: drawn red
  };
  std::vector<Line> lines;
  lines.push_back({p.name.empty() ? std::string("Waymark project") : p.name, 12.0f});
  lines.push_back({"Marker installation plan", 9.0f});
  lines.push_back({"Scale 1:" + std::to_string(scale) +
                       (tile_scale > 0 ? " (overview; the tiles 1:" + std::to_string(tile_scale) + ")" : "") + " on " +
                       (d.paper == Paper::a3 ? "A3" : "A4") + " landscape; metres; north " +
                       (p.sheet.north_deg == 0.0 ? "up the sheet" : fmt("%.1f deg", p.sheet.north_deg) + " from up"),
                   8.0f});
  lines.push_back({"Guarantee: p_min " + fmt("%.3g", p.p_min) + ", d_max " + fmt("%.2f m", p.d_max) +
                       (p.regions.empty() ? "" : " (zones: their own d_max)"),
                   8.0f});
  if (const auto& mc = d.montecarlo) {
    lines.push_back({project::montecarlo_verdict_line(*mc) + ": " + project::montecarlo_numbers_line(*mc), 8.0f,
                     mc->verdict == project::Verdict::fails});
  } else {
    lines.push_back({"p_MC: not computed (waymark validate)", 8.0f});
  }
  if (d.analysis) {
    // The count that goes with the word: the routes (and areas) it holds on, or those it fails on, of all.
    const bool holds = d.analysis->guarantee_holds();
    int ok = 0, all = 0, lanes = 0;
    for (const auto& t : d.analysis->trajectories)
      if (t.lin.area < 0) ok += t.guarantee_holds(), ++all;
    auto count = [&](int good, int n, const char* one, const char* many) {
      return std::to_string(holds ? good : n - good) + " of " + std::to_string(n) + (n == 1 ? one : many);
    };
    std::string what = all > 0 || d.analysis->areas.empty() ? count(ok, all, " route", " routes") : "";
    if (!d.analysis->areas.empty()) {
      int good = 0;
      for (const auto& e : d.analysis->areas) good += e.holds(), lanes += e.lanes;
      what += (what.empty() ? "" : " and ") +
              count(good, static_cast<int>(d.analysis->areas.size()), " area", " areas") + " (" +
              std::to_string(lanes) + " lanes)";
    }
    lines.push_back(
        {"A-priori check: guarantee " + std::string(project::apriori_word(holds)) + " on " + what, 8.0f, !holds});
  }
  lines.push_back({std::to_string(d.list.rows.size()) + " markers" +
                       (d.list.family.empty() ? "" : ", family " + d.list.family) +
                       (d.list.marker_size ? ", " + fmt("%.0f mm", 1000.0 * *d.list.marker_size) + " side" : "") +
                       (d.list.codes.reused ? ", codes reused (never two seen together)" : ""),
                   8.0f});
  lines.push_back({"Reference points: " + d.list.ref_a.name + " (" + fmt("%.2f", d.list.ref_a.p.x()) + ", " +
                       fmt("%.2f", d.list.ref_a.p.y()) + "), " + d.list.ref_b.name + " (" +
                       fmt("%.2f", d.list.ref_b.p.x()) + ", " + fmt("%.2f", d.list.ref_b.p.y()) + ")",
                   8.0f});
  auto or_dash = [](const std::string& s) { return s.empty() ? std::string("-") : s; };
  lines.push_back(
      {"Drawn by " + or_dash(d.author) + "   Revision " + or_dash(d.revision) + "   Date " + or_dash(d.date), 8.0f});
  lines.push_back({"Sheet " + std::to_string(page) + " of " + std::to_string(pages), 9.0f});
  // Each line broken to the block's width, so nothing runs past its frame.
  std::vector<Line> printed;
  for (const auto& l : lines)
    for (auto& part : wrap(*d.measure, l.text, l.size, w - 12.0)) printed.push_back({std::move(part), l.size, l.fails});
  lines = std::move(printed);
  double h = 8.0;
  for (const auto& l : lines) h += l.size + 3.0;
  const double y = y_bottom - h;
  out.emplace_back(box(x, y, w, h, scene::rgb(255, 255, 255), {ink, 1.0f}));
  double yy = y + 5.0;
  for (const auto& l : lines) {
    out.emplace_back(text(x + 6.0, yy, l.text, l.size, Anchor::top_left, l.fails ? red : ink));
    yy += l.size + 3.0;
  }
  return h;
}

// A title strip for the sheets after the first: name, sheet number, revision and date, in the bottom right.
void title_strip(const Document& d, const std::string& what, int page, int pages, double right, double bottom, double w,
                 std::vector<scene::Item>& out) {
  const double h = 42.0, x = right - w, y = bottom - h;
  out.emplace_back(box(x, y, w, h, scene::rgb(255, 255, 255), {ink, 1.0f}));
  out.emplace_back(text(x + 6.0, y + 4.0, d.p->name.empty() ? std::string("Waymark project") : d.p->name, 9.0f));
  out.emplace_back(text(x + 6.0, y + 16.0, what, 7.5f));
  out.emplace_back(text(x + 6.0, y + 28.0,
                        "Sheet " + std::to_string(page) + " of " + std::to_string(pages) + "   Revision " +
                            (d.revision.empty() ? "-" : d.revision) + "   Date " + (d.date.empty() ? "-" : d.date),
                        7.5f));
}

constexpr float row_h = 9.5f, cell = 7.0f;

// The table's cells for a row, and what every row of the table says.
std::vector<std::string> table_cells(const installation::InstallationRow& r) {
  return {std::to_string(r.number),
          r.code >= 0 ? std::to_string(r.code) : "-",
          r.id,
          fmt("%.3f", r.x),
          fmt("%.3f", r.y),
          r.height ? fmt("%.2f", *r.height) : std::string("-"),
          r.code >= 0 ? fmt("%.1f", installation::degrees(installation::top_edge(r))) : std::string("-"),
          fmt("%.3f", r.dist_a),
          fmt("%.3f", r.dist_b)};
}

// The marker table's rows from `first` on, as many as fit in `height`; returns the next row. Each column
// is as wide as its widest cell; what is left goes to the id column.
size_t table(const Document& d, size_t first, double x, double y, double w, double height,
             std::vector<scene::Item>& out) {
  const auto& list = d.list;
  std::vector<std::string> heads{"#",
                                 "code",
                                 "id",
                                 "x m",
                                 "y m",
                                 "h m",
                                 "top deg",
                                 "to " + list.ref_a.name + " m",
                                 "to " + list.ref_b.name + " m"};
  std::vector<double> widths;
  for (const auto& h : heads) widths.push_back(d.measure->width(h, cell + 0.5f) + 6.0);
  for (size_t i = 0; i < widths.size(); ++i) widths[i] = std::max(widths[i], d.column_widths[i]);
  double sum = 0;
  for (double cw : widths) sum += cw;
  if (sum < w) widths[2] += w - sum;
  std::vector<double> xs{x};
  for (double cw : widths) xs.push_back(xs.back() + cw);
  std::vector<Anchor> align{Anchor::right, Anchor::right, Anchor::left,  Anchor::right, Anchor::right,
                            Anchor::right, Anchor::right, Anchor::right, Anchor::right};
  auto row = [&](double yy, const std::vector<std::string>& cells, bool head) {
    for (size_t i = 0; i < cells.size(); ++i) {
      const bool right = align[i] == Anchor::right;
      const double cx = right ? xs[i + 1] - 3.0 : xs[i] + 3.0;
      out.emplace_back(text(cx, yy + 0.5 * row_h, cells[i], head ? cell + 0.5f : cell,
                            right ? Anchor::right : Anchor::left, head ? ink : scene::rgb(20, 20, 20)));
    }
  };
  out.emplace_back(box(x, y, w, row_h + 2, scene::rgb(230, 230, 225), {scene::none, 0}));
  row(y + 1, heads, true);
  double yy = y + row_h + 2;
  size_t i = first;
  for (; i < list.rows.size() && yy + row_h <= y + height; ++i, yy += row_h) {
    if ((i - first) % 2 == 1) out.emplace_back(box(x, yy, w, row_h, scene::rgb(246, 246, 243), {scene::none, 0}));
    row(yy, table_cells(list.rows[i]), false);
  }
  out.emplace_back(line({x, yy}, {x + w, yy}, 0.8f));
  return i;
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

constexpr long max_tiles = 400;
const int standard_scales[] = {20,  25,  50,   75,   100,  125,  150,  200,  250,   300,  400,
                               500, 750, 1000, 1250, 1500, 2000, 2500, 5000, 10000, 20000};

}  // namespace

Paper parse_paper(const std::string& s) {
  std::string l = s;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (l == "a4") return Paper::a4;
  if (l == "a3") return Paper::a3;
  throw Error("unknown paper \"" + s + "\": use A4 or A3");
}

Sheet build_sheet(const project::Project& p_in, const estimation::ProjectAnalysis* analysis, const SheetOptions& o) {
  // Markers the project has not numbered yet carry the numbers the list gives them.
  project::Project p = p_in;
  project::number_landmarks(p);
  Document d;
  d.p = &p;
  d.analysis = analysis;
  d.list = installation::installation_list(p, o.installation);
  d.author = o.author.empty() ? p.sheet.author : o.author;
  d.revision = o.revision.empty() ? p.sheet.revision : o.revision;
  d.date = o.date.empty() ? p.sheet.date : o.date;
  d.paper = o.paper;
  d.apriori_fails = analysis && !analysis->guarantee_holds();
  d.montecarlo = o.montecarlo ? o.montecarlo : p.recorded_montecarlo();
  d.montecarlo_fails = d.montecarlo && d.montecarlo->verdict == project::Verdict::fails;

  const TextMeasure measure;
  d.measure = &measure;
  d.column_widths.assign(9, 0.0);
  for (const auto& r : d.list.rows) {
    const auto cells = table_cells(r);
    for (size_t i = 0; i < cells.size(); ++i)
      d.column_widths[i] = std::max(d.column_widths[i], measure.width(cells[i], cell) + 6.0);
  }

  Sheet s;
  s.fails = d.apriori_fails || d.montecarlo_fails;
  const bool a3 = o.paper == Paper::a3;
  s.width = (a3 ? 420.0 : 297.0) * pt_per_mm;
  s.height = (a3 ? 297.0 : 210.0) * pt_per_mm;
  const double margin = 10.0 * pt_per_mm, column = a3 ? 300.0 : 250.0, gap = 10.0;
  const Eigen::Vector4d drawing_box{margin, margin, s.width - 2 * margin - column - gap, s.height - 2 * margin};

  scene::SceneInput in = scene::input_from_project(p, analysis);
  in.montecarlo = d.montecarlo;
  in.floorplan_picture = o.floorplan_picture;
  Eigen::Vector4d content = scene::content_bounds(in);
  for (const auto* r : {&d.list.ref_a, &d.list.ref_b})
    content << std::min(content[0], r->p.x()), std::min(content[1], r->p.y()), std::max(content[2], r->p.x()),
        std::max(content[3], r->p.y());
  const double cw = content[2] - content[0], ch = content[3] - content[1];
  const double inner = 16.0;  // pt kept free inside the drawing box
  auto ppm_of = [](int n) { return 1000.0 * pt_per_mm / n; };
  auto fits = [&](int n) {
    return cw * ppm_of(n) <= drawing_box[2] - 2 * inner && ch * ppm_of(n) <= drawing_box[3] - 2 * inner;
  };
  if (o.scale < 0) throw Error("plan: the scale must be positive (1:N)");
  int fit_scale = standard_scales[std::size(standard_scales) - 1];
  for (int n : standard_scales)
    if (fits(n)) {
      fit_scale = n;
      break;
    }

  scene::LayerSet layers = scene::LayerSet::none();
  for (auto id :
       {scene::LayerId::floorplan, scene::LayerId::grid, scene::LayerId::regions, scene::LayerId::trajectories})
    layers.set(id);
  if (!p.areas.empty()) layers.set(scene::LayerId::coverage);
  if (o.fov) layers.set(scene::LayerId::fov);
  scene::BuildOptions bo;
  bo.px = 0.6f;  // scene pixels -> pt: 12 px labels print at about 7 pt
  bo.text_box = [&](const scene::Text& t, const scene::View& v) { return measure.box(t, v); };
  const Point middle{0.5 * (content[0] + content[2]), 0.5 * (content[1] + content[3])};
  // The drawing in its box; `over`: the page's items drawn over it, which its labels keep clear of.
  auto drawing = [&](int scale, const Point& centre, bool all_labels, const std::vector<scene::Item>& over,
                     int* collisions = nullptr) {
    SheetDrawing dr;
    dr.box = drawing_box;
    dr.view.width = static_cast<int>(drawing_box[2]);
    dr.view.height = static_cast<int>(drawing_box[3]);
    dr.view.px_per_m = ppm_of(scale);
    dr.view.centre = centre;
    const auto page_boxes = over_the_drawing(d, over, drawing_box);
    // The route and zone names keep clear of the page's items and of the marker symbols, drawn over the
    // scene afterwards; the marker labels of the page's items (they find the symbols themselves).
    scene::BuildOptions with = bo;
    with.reserved = symbol_boxes(d, dr.view);
    with.reserved.insert(with.reserved.end(), page_boxes.begin(), page_boxes.end());
    dr.scene = scene::build_scene(in, dr.view, layers, with);
    std::vector<Eigen::Vector4d> collided;
    dr.groups = marker_groups(d, dr.view, dr.scene, page_boxes, all_labels, collisions, &collided);
    if (!collided.empty()) {
      // A marker's label that found no free place takes its place first: the route and zone names, which
      // the scene places anywhere along their shapes, make way for it.
      with.reserved.insert(with.reserved.end(), collided.begin(), collided.end());
      dr.scene = scene::build_scene(in, dr.view, layers, with);
      dr.groups = marker_groups(d, dr.view, dr.scene, page_boxes, all_labels, collisions);
    }
    return dr;
  };
  // The labels that would collide with a text or a marker at 1:n, over the whole site at once.
  auto collisions_at = [&](int n) {
    scene::View v;
    v.px_per_m = ppm_of(n);
    // At least the drawing's box: a label beside the content, within the box, is no collision with the frame.
    v.width = static_cast<int>(std::max(drawing_box[2], std::ceil(cw * v.px_per_m + 2 * inner)));
    v.height = static_cast<int>(std::max(drawing_box[3], std::ceil(ch * v.px_per_m + 2 * inner)));
    v.centre = middle;
    scene::BuildOptions with = bo;
    with.reserved = symbol_boxes(d, v);
    const scene::Scene sc = scene::build_scene(in, v, layers, with);
    int c = 0;
    marker_groups(d, v, sc, {}, true, &c);
    return c;
  };
  // The tiles at 1:n: a grid over the content, row by row from the top-left, centred on it.
  struct Tile {
    Eigen::Vector4d rect;  // world x0, y0, x1, y1
    int row, col;
  };
  auto tile_grid = [&](int n) {
    const double tw = (drawing_box[2] - 2 * inner) / ppm_of(n), th = (drawing_box[3] - 2 * inner) / ppm_of(n);
    const long nx = static_cast<long>(std::ceil(cw / tw - 1e-9)), ny = static_cast<long>(std::ceil(ch / th - 1e-9));
    std::vector<Tile> tiles;
    if (nx * ny > max_tiles) return std::pair{nx * ny, tiles};
    const double x0 = middle.x() - 0.5 * nx * tw, y1 = middle.y() + 0.5 * ny * th;
    for (int r = 0; r < ny; ++r)
      for (int c = 0; c < nx; ++c)
        tiles.push_back({{x0 + c * tw, y1 - (r + 1) * th, x0 + (c + 1) * tw, y1 - r * th}, r, c});
    return std::pair{nx * ny, tiles};
  };

  // The scale: the one asked for; by default the largest at which the site fits one sheet, unless labels
  // would collide there: then the largest standard scale at which none do, tiled, with an overview.
  s.scale = o.scale == 0 ? fit_scale : o.scale;
  if (o.scale == 0) {
    const int at_fit = collisions_at(fit_scale);
    if (at_fit > 0) {
      // Down the standard scales until none collide, the tiles would be too many, or two steps in a row
      // gain nothing (markers that coincide collide at every scale).
      int chosen = fit_scale, least = at_fit, previous = at_fit, idle = 0;
      for (auto it = std::find(std::rbegin(standard_scales), std::rend(standard_scales), fit_scale) + 1;
           it != std::rend(standard_scales) && tile_grid(*it).first <= max_tiles && idle < 2; ++it) {
        const int c = collisions_at(*it);
        if (c < least) chosen = *it, least = c;
        if (c == 0) break;
        idle = c >= previous ? idle + 1 : 0;
        previous = c;
      }
      s.scale = chosen;
      s.notes.push_back(std::to_string(at_fit) + " labels would collide at 1:" + std::to_string(fit_scale) +
                        (least == 0 ? "; none do at 1:" : "; fewest (" + std::to_string(least) + ") at 1:") +
                        std::to_string(chosen));
    }
  } else if (const int c = collisions_at(s.scale); c > 0) {
    s.notes.push_back(std::to_string(c) + " labels collide at 1:" + std::to_string(s.scale) +
                      " (the default scale, --scale 0, tiles the site so that none do)");
  }
  const bool tiled = !fits(s.scale);
  std::vector<Tile> tiles;
  if (tiled) {
    const auto [count, grid] = tile_grid(s.scale);
    if (count > max_tiles)
      throw Error("plan: at 1:" + std::to_string(s.scale) + " the site needs " + std::to_string(count) +
                  " sheets (more than " + std::to_string(max_tiles) +
                  "); choose a smaller scale such as 1:" + std::to_string(fit_scale));
    // A tile of empty floor is not printed; the others keep their row and column in the grid. A reference
    // point is content: the crew measures from it. The tile is looked at as far as its page shows, and
    // as far again as a label reaches, so that nothing a neighbour would have shown is lost with it.
    const double reach = (inner + 64.0) / ppm_of(s.scale);
    auto shows_content = [&, index = scene::ContentIndex(in)](const Tile& t) {
      const Eigen::Vector4d seen = t.rect + Eigen::Vector4d(-reach, -reach, reach, reach);
      for (const auto* r : {&d.list.ref_a, &d.list.ref_b})
        if (model::segment_meets_rectangle(r->p, r->p, seen)) return true;
      return index.meets(seen);
    };
    for (const auto& t : grid)
      if (shows_content(t)) tiles.push_back(t);
    const size_t empty = grid.size() - tiles.size();
    s.tiles = static_cast<int>(tiles.size());
    s.overview_scale = fit_scale;
    s.notes.push_back("at 1:" + std::to_string(s.scale) + " the site does not fit on one " + (a3 ? "A3" : "A4") +
                      " sheet: an overview at 1:" + std::to_string(fit_scale) + " and " + std::to_string(tiles.size()) +
                      (tiles.size() == 1 ? " tile follows" : " tiles follow") +
                      (empty ? " (" + std::to_string(empty) + " of empty floor left out)" : std::string()));
  }

  auto decorate = [&](std::vector<scene::Item>& items) {
    items.emplace_back(
        box(margin - 4, margin - 4, s.width - 2 * margin + 8, s.height - 2 * margin + 8, scene::none, {ink, 1.2f}));
    items.emplace_back(box(drawing_box[0], drawing_box[1], drawing_box[2], drawing_box[3], scene::none, {rule, 0.8f}));
    axis_titles(drawing_box, items);
    fails_banner(d, drawing_box, items);
  };
  const double cx = s.width - margin - column;
  // Legend and scale bar at the top of the column; returns where the column goes on below them.
  auto column_head = [&](int scale, std::vector<scene::Item>& items) {
    const double lh = legend(d, cx, margin, column, items), y = margin + lh + 4;
    north_arrow(p.sheet.north_deg, {cx + column - 24.0, y + 30.0}, items);
    return y + std::max(58.0, scale_bar(scale, cx, y, column, items));
  };

  // Page 1: the drawing (or the overview with the tiles marked), legend, table start and title block.
  SheetPage first;
  decorate(first.items);
  if (tiled) {
    scene::View v;
    v.width = static_cast<int>(drawing_box[2]);
    v.height = static_cast<int>(drawing_box[3]);
    v.px_per_m = ppm_of(fit_scale);
    v.centre = middle;
    for (size_t i = 0; i < tiles.size(); ++i) {
      const auto& t = tiles[i];
      const Point a = v.to_pixel({t.rect[0], t.rect[3]}) + drawing_box.head<2>(),
                  b = v.to_pixel({t.rect[2], t.rect[1]}) + drawing_box.head<2>();
      first.items.emplace_back(box(a.x(), a.y(), b.x() - a.x(), b.y() - a.y(), scene::none, {reference_ink, 0.8f}));
      first.items.emplace_back(
          text(a.x() + 3, a.y() + 3, "sheet " + std::to_string(i + 2), 7.0f, Anchor::top_left, reference_ink));
    }
  }
  first.drawing = drawing(tiled ? fit_scale : s.scale, middle, !tiled, first.items);
  const double table_y = column_head(tiled ? fit_scale : s.scale, first.items);
  // The number of sheets depends on how the table runs on; the title blocks are written once it is known.
  std::vector<scene::Item> scratch;
  const int sheet_scale = tiled ? fit_scale : s.scale, tile_scale = tiled ? s.scale : 0;
  const double tb_height = title_block(d, sheet_scale, tile_scale, 1, 1, cx, s.height - margin, column, scratch);
  const bool heights_missing =
      std::any_of(d.list.rows.begin(), d.list.rows.end(), [](const auto& r) { return !r.height; });
  const double note_h = heights_missing ? 10.0 : 0.0;
  size_t next =
      table(d, 0, cx, table_y + 14, column, s.height - margin - table_y - 14 - tb_height - 8 - note_h, first.items);
  first.items.emplace_back(text(cx, table_y, "Markers", 10.0f));
  const std::string no_height = "h m \"-\": no height set; mount in the sensor's plane";
  if (heights_missing)
    first.items.emplace_back(text(cx, s.height - margin - tb_height - 6, no_height, 6.5f, Anchor::bottom_left));
  s.pages.push_back(std::move(first));

  std::vector<std::string> what;  // the strip's text for each page after the first
  for (size_t i = 0; i < tiles.size(); ++i) {
    const auto& t = tiles[i];
    SheetPage page;
    decorate(page.items);
    page.drawing = drawing(s.scale, {0.5 * (t.rect[0] + t.rect[2]), 0.5 * (t.rect[1] + t.rect[3])}, true, page.items);
    column_head(s.scale, page.items);
    s.pages.push_back(std::move(page));
    what.push_back("Tile: row " + std::to_string(t.row + 1) + ", column " + std::to_string(t.col + 1) +
                   " at 1:" + std::to_string(s.scale) + " (overview: sheet 1)");
  }
  while (next < d.list.rows.size()) {
    SheetPage more;
    more.items.emplace_back(
        box(margin - 4, margin - 4, s.width - 2 * margin + 8, s.height - 2 * margin + 8, scene::none, {ink, 1.2f}));
    more.items.emplace_back(text(margin, margin, "Markers (continued)", 10.0f));
    // Each table sheet says why its heights are "-": a crew member may hold this sheet alone.
    if (heights_missing)
      more.items.emplace_back(text(s.width - margin, margin, no_height, 6.5f, Anchor::top_right));
    next = table(d, next, margin, margin + 14, s.width - 2 * margin, s.height - 2 * margin - 14 - 40, more.items);
    s.pages.push_back(std::move(more));
    what.push_back("Marker table, continued");
  }
  const int pages = static_cast<int>(s.pages.size());
  title_block(d, sheet_scale, tile_scale, 1, pages, cx, s.height - margin, column, s.pages[0].items);
  for (int i = 1; i < pages; ++i)
    title_strip(d, what[i - 1], i + 1, pages, s.width - margin, s.height - margin, column, s.pages[i].items);
  return s;
}

}  // namespace waymark::sheet
