#include "core/scene/build.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/error.hpp"
#include "core/model/geometry.hpp"
#include "core/model/trajectory.hpp"
#include "core/scene/build_detail.hpp"
#include "core/scene/label_placer.hpp"

namespace waymark::scene {
namespace detail {

std::vector<std::vector<Eigen::Vector3d>> desired_paths(const SceneInput& in) {
  std::vector<std::vector<Eigen::Vector3d>> out;
  if (in.analysis) {
    for (const auto& ta : in.analysis->trajectories)
      if (ta.lin.area < 0) out.push_back(ta.trajectory.x);  // an area's lanes are the lanes layer's
    return out;
  }
  for (const auto& spec : in.project->trajectories) {
    std::vector<Eigen::Vector3d> x;
    try {
      x = model::generate_trajectory(spec, in.project->robot).x;
    } catch (const Error&) {
      // A trajectory being edited may be invalid for a moment; show its waypoints as they are.
      for (const auto& w : spec.waypoints) x.emplace_back(w.p.x(), w.p.y(), 0.0);
    }
    out.push_back(std::move(x));
  }
  return out;
}

std::vector<std::string> trajectory_names(const SceneInput& in) {
  std::vector<std::string> names;
  for (const auto& spec : in.project->trajectories) names.push_back(spec.name);
  return names;
}

double nice_step(double at_least) {
  if (!(at_least > 0) || !std::isfinite(at_least)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(at_least)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= at_least * (1 - 1e-9)) return m * p;
  return 10.0 * p;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace detail

Eigen::Vector4d content_bounds(const SceneInput& in) {
  const auto& p = *in.project;
  // A formation on its own (no routes, no markers): the team is the content, not the empty hall around
  // it, so it opens large enough to arrange and F fits it.
  if (in.formation && !in.formation->robots.empty() && p.trajectories.empty() && p.landmarks.empty()) {
    Eigen::Vector4d t(1e300, 1e300, -1e300, -1e300);
    for (const auto& r : in.formation->robots)
      t << std::min(t[0], r.position.x()), std::min(t[1], r.position.y()), std::max(t[2], r.position.x()),
          std::max(t[3], r.position.y());
    const double pad = std::max(1.0, 0.25 * std::max(t[2] - t[0], t[3] - t[1]));
    if ((t.array().isFinite()).all()) return {t[0] - pad, t[1] - pad, t[2] + pad, t[3] + pad};
  }
  Eigen::Vector4d b = p.bounds;
  auto add = [&b](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    b[0] = std::min(b[0], x), b[1] = std::min(b[1], y), b[2] = std::max(b[2], x), b[3] = std::max(b[3], y);
  };
  for (const auto& path : detail::desired_paths(in))
    for (const auto& x : path) add(x[0], x[1]);
  for (const auto& l : p.landmarks) add(l.x, l.y);
  for (const auto& r : p.regions)
    for (const auto& q : r.polygon) add(q.x(), q.y());
  for (const auto& line : in.floorplan)
    for (const auto& q : line) add(q.x(), q.y());
  if (in.formation)
    for (const auto& r : in.formation->robots) add(r.position.x(), r.position.y());
  return b;
}

ContentIndex::ContentIndex(const SceneInput& in) {
  const auto& p = *in.project;
  for (const auto& l : p.landmarks) points_.emplace_back(l.x, l.y);
  for (const auto& path : detail::desired_paths(in)) {
    auto& line = lines_.emplace_back();
    line.reserve(path.size());
    for (const auto& x : path) line.emplace_back(x[0], x[1]);
  }
  for (const auto& r : p.regions) rings_.push_back(r.polygon);
  for (const auto& line : in.floorplan) lines_.push_back(line);
  if (in.formation)
    for (const auto& r : in.formation->robots) points_.push_back(r.position);
  if (in.floorplan_picture) {
    const auto& c = in.floorplan_picture->corners;
    rings_.push_back({c[0], c[1], c[2], c[3]});
  }
}

bool ContentIndex::meets(const Eigen::Vector4d& rect) const {
  auto line_meets = [&rect](const std::vector<Point>& line, bool closed) {
    const size_t n = line.size();
    if (n == 1) return model::segment_meets_rectangle(line[0], line[0], rect);
    const size_t edges = n < 2 ? 0 : closed && n > 2 ? n : n - 1;
    for (size_t i = 0; i < edges; ++i)
      if (model::segment_meets_rectangle(line[i], line[(i + 1) % n], rect)) return true;
    return false;
  };
  for (const auto& q : points_)
    if (model::segment_meets_rectangle(q, q, rect)) return true;
  for (const auto& line : lines_)
    if (line_meets(line, false)) return true;
  const Point centre{0.5 * (rect[0] + rect[2]), 0.5 * (rect[1] + rect[3])};
  for (const auto& ring : rings_)
    if (line_meets(ring, true) || (ring.size() > 2 && model::contains(ring, centre))) return true;
  return false;
}

View default_view(const SceneInput& in, const LayerSet& layers, const BuildOptions& o, int width, int height) {
  const Eigen::Vector4d rect = content_bounds(in);
  const double margin = 48.0 * o.px;
  const double panel = panel_width(in, layers, o);
  const View plain = View::fit(rect, width, height, margin);
  if (panel <= 0) return plain;
  const View reserved = View::fit(rect, width, height, margin, panel + 8.0 * o.px);
  return reserved.px_per_m >= 0.8 * plain.px_per_m ? reserved : plain;
}

namespace {

// The placed names of zones, areas, routes and failures into the labels layer (after the formation, before the
// scale bar): their own layers lie under the routes and markers, which would cross them (issue 47 point 4).
void lift_labels(Scene& s) {
  Layer labels{LayerId::labels, {}};
  for (auto& l : s.layers) {
    if (l.id != LayerId::regions && l.id != LayerId::coverage && l.id != LayerId::trajectories &&
        l.id != LayerId::failures)
      continue;
    auto is_label = [](const Item& it) {
      const auto* t = std::get_if<Text>(&it);
      return t && t->space == Space::world && !t->text.empty();
    };
    std::vector<Item> kept;
    for (auto& it : l.items) (is_label(it) ? labels.items : kept).push_back(std::move(it));
    l.items = std::move(kept);
  }
  if (labels.items.empty()) return;
  const auto after = std::find_if(s.layers.begin(), s.layers.end(), [](const Layer& l) { return l.id > LayerId::labels; });
  s.layers.insert(after, std::move(labels));
}

}  // namespace

Scene build_scene(const SceneInput& in, const View& view, const LayerSet& layers, const BuildOptions& o) {
  if (!in.project) throw Error("scene: no project given");
  Scene s;
  s.content = content_bounds(in);
  const detail::Ctx c{in, view, layers, o, o.px, estimation::confidence_scale(in.project->p_min), s.content};
  const auto paths = detail::desired_paths(in);
  auto layer = [&s](LayerId id) -> Layer& {
    s.layers.push_back(Layer{id, {}});
    return s.layers.back();
  };
  if (layers.has(LayerId::floorplan)) detail::build_floorplan(c, layer(LayerId::floorplan));
  if (layers.has(LayerId::grid)) detail::build_grid(c, layer(LayerId::grid));
  if (layers.has(LayerId::regions)) detail::build_regions(c, layer(LayerId::regions));
  if (layers.has(LayerId::coverage)) detail::build_coverage(c, layer(LayerId::coverage));
  if (layers.has(LayerId::lanes)) detail::build_lanes(c, layer(LayerId::lanes));
  if (layers.has(LayerId::fov)) detail::build_fov(c, layer(LayerId::fov));
  if (layers.has(LayerId::ellipses)) detail::build_ellipses(c, layer(LayerId::ellipses));
  if (layers.has(LayerId::trajectories)) detail::build_trajectories(c, paths, layer(LayerId::trajectories));
  if (layers.has(LayerId::failures)) detail::build_failures(c, layer(LayerId::failures));
  if (layers.has(LayerId::landmarks)) {
    Layer& l = layer(LayerId::landmarks);
    detail::build_sight(c, l);  // under the markers
    detail::build_landmarks(c, l);
  }
  if (layers.has(LayerId::formation)) detail::build_formation(c, layer(LayerId::formation));
  if (layers.has(LayerId::scale_bar)) detail::build_scale_bar(c, layer(LayerId::scale_bar));
  // The title block first: the panel's box goes into the first of the two, under the legend.
  if (layers.has(LayerId::title)) layer(LayerId::title);
  if (layers.has(LayerId::legend)) layer(LayerId::legend);
  Layer* legend = nullptr;
  Layer* title = nullptr;
  for (auto& l : s.layers) {
    if (l.id == LayerId::legend) legend = &l;
    if (l.id == LayerId::title) title = &l;
  }
  if (legend || title) detail::build_panel(c, title, legend);
  s.labels_left_out = place_labels(s, view, o);
  lift_labels(s);
  return s;
}

}  // namespace waymark::scene
