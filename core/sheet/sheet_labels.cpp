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

namespace {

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

}  // namespace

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

namespace {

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

constexpr double label_gap = 0.5 * marker_pt + 1.0, label_air = 0.6;  // pt kept free around a label

struct Place {
  Anchor anchor;
  float dx, dy;
};
constexpr Place places[] = {{Anchor::bottom_left, 1, -1}, {Anchor::top_left, 1, 1}, {Anchor::bottom_right, -1, -1},
                            {Anchor::top_right, -1, 1},   {Anchor::left, 1.4f, 0},  {Anchor::right, -1.4f, 0},
                            {Anchor::bottom, 0, -1.4f},   {Anchor::top, 0, 1.4f}};

// The part of box b (pt) outside the drawing.
double outside(const Eigen::Vector4d& b, const scene::View& v) {
  const double area = (b[2] - b[0]) * (b[3] - b[1]);
  const double in_w = std::max(0.0, std::min(b[2], double(v.width)) - std::max(b[0], 0.0)),
               in_h = std::max(0.0, std::min(b[3], double(v.height)) - std::max(b[1], 0.0));
  return area - in_w * in_h;
}

// A marker's label where it was placed: the text, its box, what it collides with and its ring.
struct LabelPlace {
  scene::Text text;
  double hard = 0.0, cost = 1e300;
  Eigen::Vector4d box;
  int ring = 0;
};

// Of the eight places beside the marker, the least costly; where a cluster leaves no room there, three times as
// far (ring 2, with a leader line).
std::optional<LabelPlace> best_place(const Document& d, const scene::View& v, const Obstacles& occ,
                                     const installation::InstallationRow& r, const std::string& label) {
  std::optional<LabelPlace> best;
  for (int ring = 1; ring <= 2 && (!best || best->cost > 0.0); ++ring)
    for (const auto& pl : places) {
      const double reach = ring == 1 ? label_gap : 3.0 * label_gap;
      scene::Text t = text(r.x, r.y, label, label_pt, pl.anchor, code_ink, Space::world);
      t.offset = {static_cast<float>(pl.dx * reach), static_cast<float>(pl.dy * reach)};
      t.background = scene::rgb(255, 255, 255, 215);
      const double air = label_air;
      const Eigen::Vector4d tight = d.measure->box(t, v), b = tight + Eigen::Vector4d(-air, -air, air, air);
      const double best_cost = best ? best->cost : 1e300;
      // A far label costs a little more than a near one that covers a route over a fifth of its box. The
      // air around it is kept where it can be: touching another's air is no collision.
      // Covered four times over is buried: counting further tells places apart no better.
      const double buried = 4.0 * (b[2] - b[0]) * (b[3] - b[1]);
      // What would stand outside the drawing is cut off by its frame: as bad as covering a marker.
      const double hard = occ.hard.overlap(tight, std::min(buried, best_cost / 1e3)) + outside(tight, v);
      if (1e3 * hard >= best_cost) continue;
      const double cost = 1e3 * hard + 10.0 * occ.hard.overlap(b, std::min(buried, best_cost / 10.0)) +
                          occ.soft.overlap(b, std::min(buried, best_cost)) + 10.0 * outside(b, v) +
                          (ring == 2 ? 0.2 * (b[2] - b[0]) * (b[3] - b[1]) : 0.0);
      if (!best || cost < best_cost) best = LabelPlace{t, hard, cost, tight, ring};
      if (cost == 0.0) break;
    }
  return best;
}

// The leader of a far label: from the symbol's edge (q, pt) to the label box's nearest point.
scene::Polyline leader(const scene::View& v, const Point& q, const Eigen::Vector4d& box) {
  const Point near{std::clamp(q.x(), box[0], box[2]), std::clamp(q.y(), box[1], box[3])};
  const Point from = q + (near - q).normalized() * (0.5 * marker_pt);
  scene::Polyline lead;
  lead.space = Space::world;
  lead.points = {v.to_world(from), v.to_world(near)};
  lead.stroke = {code_ink, 0.4f};
  return lead;
}

}  // namespace

// Each marker's group: its symbol and "number #code" beside it, at the first of eight places around it that
// collides with nothing (no text, symbol or reserved box), covers no route and stays on the drawing; else
// the place that collides least. `all_labels` false (an overview): a label that would collide is left out;
// the tiles and the table carry it. `collisions`: the labels on the drawing that collide.
std::vector<SheetGroup> marker_groups(const Document& d, const scene::View& v, const scene::Scene& s,
                                      const std::vector<Eigen::Vector4d>& reserved, bool all_labels,
                                      int* collisions, std::vector<Eigen::Vector4d>* collided_boxes) {
  Obstacles occ = obstacles(d, v, s, reserved);
  std::vector<scene::Text> ref_labels;
  for (const auto* ref : {&d.list.ref_a, &d.list.ref_b}) {
    ref_labels.push_back(reference_label(d, *ref, v, occ.hard));
    occ.hard.add(d.measure->box(ref_labels.back(), v));
  }
  std::vector<SheetGroup> out;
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
    const auto best = best_place(d, v, occ, r, label);
    if (on_sheet && best && (all_labels || best->hard == 0.0)) {
      collided += best->hard > 0.0;
      if (best->hard > 0.0 && collided_boxes) collided_boxes->push_back(best->box);
      occ.hard.add(best->box);
      if (best->ring == 2) g.items.emplace_back(leader(v, q, best->box));
      g.items.emplace_back(best->text);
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

}  // namespace waymark::sheet::detail
