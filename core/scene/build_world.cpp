// The world layers: hall and floor plan, regions, fields of view, ellipses, paths, failures, landmarks.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "core/base/compare_text.hpp"
#include "core/model/region.hpp"
#include "core/scene/build_detail.hpp"
#include "core/scene/geometry.hpp"

namespace waymark::scene::detail {

Polygon shaded(const std::vector<Point>& pts, Color fill, Stroke outline) {
  Polygon poly;
  poly.points = pts;
  poly.triangles = triangulate(pts);
  poly.fill = fill;
  poly.outline = outline;
  return poly;
}

Text label(Point at, std::string s, float size, Color color, Anchor anchor) {
  Text t;
  t.position = at;
  t.text = std::move(s);
  t.size = size;
  t.color = color;
  t.anchor = anchor;
  return t;
}

namespace {

// The area centroid, where a region's label goes (the vertex mean for degenerate polygons).
Point centroid(const std::vector<Point>& pts) {
  double a = 0.0;
  Point c = Point::Zero(), mean = Point::Zero();
  for (size_t i = 0; i < pts.size(); ++i) {
    const Point& p = pts[i];
    const Point& q = pts[(i + 1) % pts.size()];
    const double w = p.x() * q.y() - q.x() * p.y();
    a += w;
    c += w * (p + q);
    mean += p;
  }
  if (std::abs(a) < 1e-12) return pts.empty() ? Point::Zero() : Point(mean / static_cast<double>(pts.size()));
  return c / (3.0 * a);
}


// A ring or cross in the failure colour where a route cannot go on: a broken route's waypoints, a crossing.
void put_failure_mark(const Ctx& c, const Point& at, MarkerShape shape, Layer& out) {
  Marker m;
  m.position = at;
  m.shape = shape;
  m.size = 12.0f * c.px;
  m.outline = Stroke{failure_color, 2.5f * c.px};
  put(out.items, m);
}

}  // namespace

void build_floorplan(const Ctx& c, Layer& out) {
  const auto& b = c.in.project->bounds;
  const std::vector<Point> hall = {{b[0], b[1]}, {b[2], b[1]}, {b[2], b[3]}, {b[0], b[3]}};
  // The hall as an outline only: a tinted fill would cost a software renderer a full-screen fill per frame.
  if (c.in.floorplan_picture && c.in.floorplan_picture->pixels) put(out.items, *c.in.floorplan_picture);
  put(out.items, shaded(hall, none, {rgb(60, 60, 60), 2.0f * c.px}));
  // Occluders shaded by height (docs/model.md, Line of sight): a footprint darker the taller it stands, full
  // height darkest; a wall drawn heavier. Under the outlines.
  if (const auto& plan = c.in.project->floorplan)
    for (const auto& layer : plan->layers) {
      if (!layer.occludes) continue;
      const double h = layer.height.value_or(12.0);
      const auto alpha = static_cast<std::uint8_t>(std::clamp(40.0 + 14.0 * h, 50.0, 210.0));
      for (const auto& line : layer.outlines) {
        const bool closed =
            line.size() > 3 && (line.front() - line.back()).norm() < 1e-9 && !project::wall_like(layer.name);
        if (closed) {
          put(out.items, shaded({line.begin(), line.end() - 1}, rgb(110, 110, 120, alpha), {}));
        } else {
          Polyline wall;
          wall.points = line;
          wall.stroke = {rgb(60, 60, 70, alpha), 4.0f * c.px};
          put(out.items, std::move(wall));
        }
      }
    }
  for (const auto& line : c.in.floorplan) {
    Polyline pl;
    pl.points = line;
    pl.closed = line.size() > 2 && (line.front() - line.back()).norm() < 1e-9;
    pl.stroke = {rgb(90, 90, 90), 1.5f * c.px};
    put(out.items, std::move(pl));
  }
}

// Level of detail for a whole site on screen: a landmark's triangle is 16 px, smaller where the view
// puts less than 1.6 m in 16 px (a marker is a fraction of a metre; 16 px of it would bury a warehouse).
float landmark_size(const Ctx& c) { return static_cast<float>(std::clamp(1.6 * c.view.px_per_m, 6.0, 16.0)) * c.px; }

Text landmark_label(const Ctx& c, const project::Landmark& l) {
  const float s = landmark_size(c);
  // The marker's number where it has one (the plan's and the installation list's identity), else its id.
  Text t = label(l.position(), l.number > 0 ? std::to_string(l.number) : l.id, 12.0f * c.px, ink, Anchor::bottom_left);
  t.offset = {0.5625f * s, -0.4375f * s};  // 9 and 7 px beside a 16 px triangle
  return t;
}

bool overlaps(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

// Which landmarks get their id printed: each unless it would overlap an id printed before it (list
// order), so a zoomed-out site shows a readable subset instead of a smear. Looked up in 32 px cells.
std::vector<char> shown_ids(const Ctx& c) {
  const auto& ls = c.in.project->landmarks;
  std::vector<char> shown(ls.size(), 0);
  constexpr double cell = 32.0;
  std::unordered_map<std::int64_t, std::vector<Eigen::Vector4d>> placed;
  auto key = [](long i, long j) {
    return static_cast<std::int64_t>((std::uint64_t{static_cast<std::uint32_t>(i)} << 32) |
                                     static_cast<std::uint32_t>(j));
  };
  for (size_t k = 0; k < ls.size(); ++k) {
    const Eigen::Vector4d box = estimated_text_box(landmark_label(c, ls[k]), c.view);
    if (!box.allFinite()) continue;
    const long i0 = static_cast<long>(std::floor(box[0] / cell)), i1 = static_cast<long>(std::floor(box[2] / cell));
    const long j0 = static_cast<long>(std::floor(box[1] / cell)), j1 = static_cast<long>(std::floor(box[3] / cell));
    if (i1 - i0 > 64 || j1 - j0 > 64) continue;  // absurd text sizes: leave the label out
    bool clear = true;
    for (long i = i0; i <= i1 && clear; ++i)
      for (long j = j0; j <= j1 && clear; ++j)
        if (auto it = placed.find(key(i, j)); it != placed.end())
          for (const auto& b : it->second) clear = clear && !overlaps(b, box);
    if (!clear) continue;
    shown[k] = 1;
    for (long i = i0; i <= i1; ++i)
      for (long j = j0; j <= j1; ++j) placed[key(i, j)].push_back(box);
  }
  return shown;
}

// What a label must not cover: each landmark's triangle and its id where shown, in pixels.
std::vector<Eigen::Vector4d> landmark_boxes(const Ctx& c) {
  std::vector<Eigen::Vector4d> boxes;
  const auto shown = shown_ids(c);
  const double h = 0.5625 * landmark_size(c);
  for (size_t k = 0; k < c.in.project->landmarks.size(); ++k) {
    const auto& l = c.in.project->landmarks[k];
    const Eigen::Vector2d q = c.view.to_pixel(l.position());
    boxes.emplace_back(q.x() - h, q.y() - h, q.x() + h, q.y() + h);
    if (shown[k]) boxes.push_back(estimated_text_box(landmark_label(c, l), c.view));
  }
  return boxes;
}

// The drawn routes as small boxes every 4 px (pixels), so that a label can keep off the path.
void add_route_boxes(const Ctx& c, std::vector<Eigen::Vector4d>& boxes) {
  const double w = c.view.width, h = c.view.height;
  for (const auto& t : c.in.project->trajectories) {
    const size_t n = t.waypoints.size();
    for (size_t i = 0; i + 1 < n + (t.closed && n > 2 ? 1 : 0); ++i) {
      const Point a = c.view.to_pixel(t.waypoints[i].p), b = c.view.to_pixel(t.waypoints[(i + 1) % n].p);
      const int steps = std::min(20000, static_cast<int>((b - a).norm() / 4.0) + 1);
      for (int k = 0; k <= steps; ++k) {
        const Point q = a + (b - a) * (static_cast<double>(k) / steps);
        if (q.x() > -20 && q.y() > -20 && q.x() < w + 20 && q.y() < h + 20)
          boxes.emplace_back(q.x() - 2, q.y() - 2, q.x() + 2, q.y() + 2);
      }
    }
  }
}

// The first of the candidate placements of a label that lies inside the view and covers none of `avoid`;
// else the first inside the view; else the first, moved into the view ("perimeter" was cut to "rimeter" at
// the canvas edge, issue 47 point 4).
Text first_clear(const std::vector<Text>& candidates, const std::vector<Eigen::Vector4d>& avoid, const View& v) {
  auto inside = [&](const Eigen::Vector4d& b) { return b[0] >= 0 && b[1] >= 0 && b[2] <= v.width && b[3] <= v.height; };
  const Text* in_view = nullptr;
  for (const auto& t : candidates) {
    const auto box = estimated_text_box(t, v);
    if (!inside(box)) continue;
    if (std::none_of(avoid.begin(), avoid.end(), [&](const auto& b) { return boxes_overlap(box, b); })) return t;
    if (!in_view) in_view = &t;
  }
  if (in_view) return *in_view;
  Text t = candidates.front();
  const auto b = estimated_text_box(t, v);
  // A label whose anchor is in the view is shifted in whole; one whose anchor is off it stays with it.
  const Point q = v.to_pixel(t.position);
  if (q.x() >= 0 && q.y() >= 0 && q.x() <= v.width && q.y() <= v.height) {
    const double dx = b[0] < 0 ? -b[0] : (b[2] > v.width ? v.width - b[2] : 0.0);
    const double dy = b[1] < 0 ? -b[1] : (b[3] > v.height ? v.height - b[3] : 0.0);
    t.offset.x() += static_cast<float>(dx);
    t.offset.y() += static_cast<float>(dy);
  }
  return t;
}

void build_regions(const Ctx& c, Layer& out) {
  const auto& p = *c.in.project;
  auto avoid = landmark_boxes(c);
  if (!p.regions.empty()) add_route_boxes(c, avoid);
  for (const auto& r : p.regions) {
    if (r.polygon.size() < 3) continue;
    put(out.items, shaded(r.polygon, with_alpha(region_color, 48), {region_color, 1.5f * c.px}));
    // Above the region's top edge (the path through the region stays visible), else below its bottom
    // edge, else inside along the top: the first place that covers no landmark or landmark id.
    double top = r.polygon.front().y(), bottom = top;
    for (const auto& q : r.polygon) top = std::max(top, q.y()), bottom = std::min(bottom, q.y());
    const double cx = centroid(r.polygon).x();
    const std::string text = (r.name.empty() ? std::string("region") : r.name) + ", d_max " + format("%.2f m", r.d_max);
    const float gap = 4.0f * c.px;
    auto at = [&](Point p, Anchor a, float dy) {
      Text t = label(p, text, 12.0f * c.px, rgb(120, 60, 0), a);
      t.offset = {0.0f, dy};
      return t;
    };
    double left = r.polygon.front().x(), right = left;
    for (const auto& q : r.polygon) left = std::min(left, q.x()), right = std::max(right, q.x());
    auto side = [&](Point p, Anchor a, float dx) {
      Text t = label(p, text, 12.0f * c.px, rgb(120, 60, 0), a);
      t.offset = {dx, 0.0f};
      return t;
    };
    // Above, below, then beside the region; inside along its top edge last.
    Text t = first_clear({at({cx, top}, Anchor::bottom, -gap), at({cx, bottom}, Anchor::top, gap),
                          at({left, top}, Anchor::bottom_right, -gap), at({right, top}, Anchor::bottom_left, -gap),
                          at({left, bottom}, Anchor::top_right, gap), at({right, bottom}, Anchor::top_left, gap),
                          side({right, 0.5 * (top + bottom)}, Anchor::left, gap),
                          side({left, 0.5 * (top + bottom)}, Anchor::right, -gap), at({cx, top}, Anchor::top, gap)},
                         avoid, c.view);
    t.background = rgb(255, 255, 255, 200);
    put(out.items, std::move(t));
  }
  // Mounting constraints: where landmarks may not go, and the allowed areas when given.
  for (const auto& f : p.mounting.forbidden) {
    if (f.size() < 3) continue;
    put(out.items, shaded(f, with_alpha(forbidden_color, 60), {forbidden_color, 1.0f * c.px}));
  }
  for (const auto& a : p.mounting.allowed) {
    Polyline pl;
    pl.points = a;
    pl.closed = true;
    pl.stroke = {rgb(60, 140, 60, 200), 1.0f * c.px};
    put(out.items, std::move(pl));
  }
}

void build_fov(const Ctx& c, Layer& out) {
  const double r = c.in.project->view().r_max;
  for (const auto& l : c.in.project->landmarks) {
    Circle ci;
    ci.centre = l.position();
    ci.radius = r;
    ci.fill = with_alpha(fov_color, 14);
    ci.outline = Stroke{with_alpha(fov_color, 130), 1.0f * c.px};
    put(out.items, ci);
  }
}

void build_ellipses(const Ctx& c, Layer& out) {
  if (!c.in.analysis) return;
  for (const auto& ta : c.in.analysis->trajectories) {
    if (ta.lin.area >= 0) continue;  // an area shows its coverage map
    const int T = ta.trajectory.T();
    // Level of detail: at least the user's stride, and drawn ellipses at least the asked pixels apart.
    const double step_px = T > 0 ? ta.trajectory.length / T * c.view.px_per_m : 0.0;
    const double lod = step_px > 0.0 ? std::ceil(c.o.ellipse_min_spacing_px / step_px) : 1.0;
    const int k = std::max({1, c.o.ellipse_every, static_cast<int>(std::clamp(lod, 1.0, 1e6))});
    const auto& S = ta.apriori.S;
    for (int t = 0; t <= T && t < static_cast<int>(S.size()); ++t) {
      if (t % k != 0 && t != T) continue;
      const double d = ta.lin.d_max.empty() ? c.in.project->d_max : ta.lin.d_max[t];
      const double ratio = ta.apriori.a[t] / d;
      // An ellipse many times d_max (a route whose robot is lost a priori) would cover the site: the
      // failing stretch and its label say how far over it is instead.
      if (!(ratio <= ellipse_cap_ratio)) continue;
      Ellipse e = covariance_ellipse(ta.trajectory.x[t].head<2>(), S[t].topLeftCorner<2, 2>(), c.c);
      e.outline = Stroke{with_alpha(ratio_color(ratio), 210), 1.2f * c.px};
      put(out.items, e);
    }
  }
}

namespace {

// A route that cannot be analysed is flagged where it is drawn, with why (the others are analysed).
void flag_not_analysed(const Ctx& c, size_t i, Layer& out) {
  const auto& w = c.in.project->trajectories[i].waypoints;
  for (const auto& q : w) put_failure_mark(c, q.p, MarkerShape::cross, out);
  std::string why = c.in.analysis->trajectories[i].broken;
  if (const auto colon = why.find(": "); colon != std::string::npos) why = why.substr(colon + 2);
  Text t = label(w.front().p, "not analysed: " + why, 12.0f * c.px, failure_color, Anchor::bottom_left);
  t.offset = {9.0f * c.px, -7.0f * c.px};
  t.background = rgb(255, 255, 255, 210);
  put(out.items, std::move(t));
}

// Waypoints, small and hollow: where the path was drawn from; a dwell is a filled square with its time.
void waypoints(const Ctx& c, const model::TrajectorySpec& tr, Color col, const std::vector<Eigen::Vector4d>& avoid, Layer& out) {
  for (const auto& w : tr.waypoints) {
    Marker m;
    m.position = w.p;
    m.shape = w.dwell > 0 ? MarkerShape::square : MarkerShape::circle;
    m.size = (w.dwell > 0 ? 10.0f : 7.0f) * c.px;
    m.fill = w.dwell > 0 ? with_alpha(col, 160) : rgb(255, 255, 255);
    m.outline = Stroke{with_alpha(col, 200), 1.2f * c.px};
    put(out.items, m);
    if (w.dwell <= 0) continue;
    auto at = [&](Anchor a, float dx, float dy) {
      Text t = label(w.p, "dwell " + format("%.3g s", w.dwell), 11.0f * c.px, col, a);
      t.offset = {dx * c.px, dy * c.px};
      t.background = rgb(255, 255, 255, 190);
      return t;
    };
    put(out.items, first_clear({at(Anchor::top_left, 7, 5), at(Anchor::bottom_left, 7, -5),
                                at(Anchor::top_right, -7, 5), at(Anchor::bottom_right, -7, -5)},
                               avoid, c.view));
  }
}

// Direction arrows about every arrow_every metres along the path.
void arrows(const Ctx& c, const std::vector<Eigen::Vector3d>& x, Color col, double arrow_every, Layer& out) {
  double run = 0.5 * arrow_every;
  for (size_t t = 1; t < x.size(); ++t) {
    run += std::hypot(x[t][0] - x[t - 1][0], x[t][1] - x[t - 1][1]);
    if (run < arrow_every) continue;
    run = 0.0;
    Marker m;
    m.position = {x[t][0], x[t][1]};
    m.shape = MarkerShape::arrow;
    m.size = 12.0f * c.px;
    m.angle = x[t][2];
    m.fill = col;
    put(out.items, m);
  }
}

// The start (a circle) and the end (a square), and the route's name below right of the start, else in another
// corner around it: clear of landmarks and their ids.
void ends_and_name(const Ctx& c, const std::vector<Eigen::Vector3d>& x, Color col, const std::string& name,
                   const std::vector<Eigen::Vector4d>& avoid, Layer& out) {
  Marker start;
  start.position = {x.front()[0], x.front()[1]};
  start.shape = MarkerShape::circle;
  start.size = 11.0f * c.px;
  start.fill = col;
  start.outline = Stroke{rgb(255, 255, 255), 1.5f * c.px};
  put(out.items, start);
  Marker end = start;
  end.position = {x.back()[0], x.back()[1]};
  end.shape = MarkerShape::square;
  end.size = 10.0f * c.px;
  put(out.items, end);
  if (name.empty()) return;
  auto at = [&](Anchor a, float dx, float dy) {
    Text t = label(start.position, name, 13.0f * c.px, col, a);
    t.offset = {dx * c.px, dy * c.px};
    return t;
  };
  Text t = first_clear({at(Anchor::top_left, 8, 6), at(Anchor::top_right, -8, 6), at(Anchor::bottom_left, 8, -6),
                        at(Anchor::bottom_right, -8, -6)},
                       avoid, c.view);
  t.background = rgb(255, 255, 255, 190);
  put(out.items, std::move(t));
}

}  // namespace

void build_trajectories(const Ctx& c, const std::vector<std::vector<Eigen::Vector3d>>& paths, Layer& out) {
  const auto names = trajectory_names(c.in);
  const auto avoid = landmark_boxes(c);
  // Arrows about every 110 px on screen, but not closer than 0.5 m.
  const double arrow_every = std::max(0.5, 110.0 * c.px / c.view.px_per_m);
  const auto& routes = c.in.project->trajectories;
  for (size_t i = 0; i < paths.size(); ++i) {
    const auto& x = paths[i];
    if (c.in.analysis && i < c.in.analysis->trajectories.size() && !c.in.analysis->trajectories[i].broken.empty() &&
        i < routes.size() && !routes[i].waypoints.empty())
      flag_not_analysed(c, i, out);
    if (x.empty()) continue;
    const Color col = trajectory_color(static_cast<int>(i));
    Polyline pl;
    // A 5 km plan has 110,000 points, and each costs the anti-aliased stroke a joint: the line drawn keeps
    // every point within a quarter pixel, and a straight aisle becomes its two ends.
    std::vector<Point> all;
    all.reserve(x.size());
    for (const auto& q : x) all.emplace_back(q[0], q[1]);
    pl.points = simplify_polyline(all, 0.25 / c.view.px_per_m);
    pl.stroke = {col, 2.5f * c.px};
    if (i < routes.size()) waypoints(c, routes[i], col, avoid, out);
    put(out.items, std::move(pl));
    arrows(c, x, col, arrow_every, out);
    ends_and_name(c, x, col, i < names.size() ? names[i] : std::string(), avoid, out);
  }
}

// Where a route crosses a wall, rack or occupied cell: a ring at each crossing, and the first named.
void build_crossings(const Ctx& c, const estimation::TrajectoryAnalysis& ta, Layer& out) {
  if (ta.crossings.empty() || !ta.lin.occluders) return;
  for (const auto& x : ta.crossings) put_failure_mark(c, x.at, MarkerShape::circle, out);
  const auto& first = ta.crossings.front();
  const size_t n = ta.crossings.size();
  std::string text = "crosses " + estimation::occluder_layer(*c.in.project, *ta.lin.occluders, first.occluder) +
                     " at t " + std::to_string(first.t);
  if (n > 1) text += " (" + estimation::crossing_count(n) + ")";
  Text t = label(first.at, text, 12.0f * c.px, failure_color, Anchor::top_left);
  t.offset = {9.0f * c.px, 7.0f * c.px};
  t.background = rgb(255, 255, 255, 210);
  put(out.items, std::move(t));
}

void build_failures(const Ctx& c, Layer& out) {
  if (!c.in.analysis) return;
  for (const auto& ta : c.in.analysis->trajectories) build_crossings(c, ta, out);
  for (const auto& ta : c.in.analysis->trajectories) {
    if (ta.lin.area >= 0) continue;  // an area's failing cells are on its coverage map
    const auto& a = ta.apriori.a;
    const int T = std::min<int>(ta.trajectory.T(), static_cast<int>(a.size()) - 1);
    auto fails = [&](int t) { return !ta.holds_at(t); };
    // Each failing stretch as one translucent red band along the path.
    for (int t = 0; t <= T;) {
      if (!fails(t)) {
        ++t;
        continue;
      }
      Polyline band;
      band.stroke = {with_alpha(failure_color, 110), 8.0f * c.px};
      for (; t <= T && fails(t); ++t) band.points.emplace_back(ta.trajectory.x[t][0], ta.trajectory.x[t][1]);
      if (band.points.size() == 1) band.points.push_back(band.points.front() + Point(1e-3, 0.0));
      put(out.items, std::move(band));
    }
    const int f = ta.first_failure();
    if (f < 0 || f > T) continue;
    Marker m;
    m.position = ta.trajectory.x[f].head<2>();
    m.shape = MarkerShape::cross;
    m.size = 16.0f * c.px;
    m.outline = Stroke{failure_color, 3.0f * c.px};
    put(out.items, m);
    // The stretch from the first failure: where it ends and how far over d_max it goes.
    int end = f;
    double worst = 0.0;
    for (int t = f; t <= T && !ta.holds_at(t); ++t) {
      end = t;
      const double d = ta.lin.d_max.empty() ? c.in.project->d_max : ta.lin.d_max[t];
      if (d > 0) worst = std::max(worst, a[t] / d);
    }
    std::string text = "fails at t " + std::to_string(f) + ": " + ta.failure_reason(f);
    if (end > f) text += "; to t " + std::to_string(end) + (worst > 1.5 ? format(", up to %.3gx d_max", worst) : "");
    Text t = label(m.position, text, 12.0f * c.px, failure_color, Anchor::bottom_left);
    t.offset = {10.0f * c.px, -8.0f * c.px};
    t.background = rgb(255, 255, 255, 210);
    put(out.items, std::move(t));
  }
}

void build_landmarks(const Ctx& c, Layer& out) {
  const auto shown = shown_ids(c);
  for (size_t k = 0; k < c.in.project->landmarks.size(); ++k) {
    const auto& l = c.in.project->landmarks[k];
    Marker m;
    m.position = l.position();
    m.shape = MarkerShape::triangle;
    m.size = landmark_size(c);
    m.fill = l.fixed ? fixed_landmark_color : landmark_color;
    m.outline = Stroke{rgb(255, 255, 255), 1.5f * c.px};
    put(out.items, m);
    if (!shown[k]) continue;
    // The id above and to the right, clear of the triangle so its colour stays at its position.
    Text t = landmark_label(c, l);
    t.background = rgb(255, 255, 255, 170);
    put(out.items, std::move(t));
  }
}

}  // namespace waymark::scene::detail
