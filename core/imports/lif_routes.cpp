// LIF edges to routes and corridor zones, in time linear in the edges (up to logarithms): a site of
// 100,000 edges is read in seconds.
#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "core/base/error.hpp"
#include "core/base/format.hpp"
#include "core/imports/lif_graph.hpp"

namespace waymark::imports {
namespace detail {
namespace {

using Vec2 = Eigen::Vector2d;

bool same_path(const std::vector<Vec2>& a, const std::vector<Vec2>& b, bool reversed) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if ((a[i] - b[reversed ? b.size() - 1 - i : i]).norm() > 1e-3) return false;
  return true;
}

std::vector<model::Waypoint> waypoints_of(const std::vector<const LifEdge*>& chain) {
  std::vector<model::Waypoint> w;
  for (const LifEdge* e : chain)
    for (const Vec2& q : e->path)
      if (w.empty() || (q - w.back().p).norm() > 1e-4) w.push_back({q, 0.0});
  return w;
}

// What the corridor leaves the robot's kinematic centre on its narrower side: the widths themselves for
// the centre, less half the robot's width for its contour. Empty when the width is needed and unknown.
std::optional<double> corridor_d_max(const LifEdge& e, const std::optional<double>& width) {
  const LifCorridor& c = *e.corridor;
  const double narrower = std::min(c.left, c.right);
  if (c.contour && !width) return std::nullopt;
  const double d = c.contour ? narrower - 0.5 * *width : narrower;
  if (!c.contour && !(d > 0.0))
    throw Error(
        base::format("edge %s: its corridor (%.3g m left, %.3g m right of the path, for the robot's "
                     "kinematic centre) leaves the robot no room to deviate",
                     e.id.c_str(), c.left, c.right));
  if (!(d > 0.0))
    throw Error(
        base::format("edge %s: its corridor (%.3g m left, %.3g m right of the path, for the robot's contour) "
                     "leaves a %.3g m wide robot no room to deviate",
                     e.id.c_str(), c.left, c.right, *width));
  return d;
}

// The corridor as a polygon: the path offset by the left width on its left, the right width on its
// right (mitred at the corners), a millimetre longer at both ends so that the nodes lie inside.
model::Polygon corridor_polygon(const std::vector<Vec2>& path, double left, double right) {
  const size_t n = path.size();
  std::vector<Vec2> dir(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec2 in = i > 0 ? (path[i] - path[i - 1]).normalized() : Vec2::Zero();
    const Vec2 out = i + 1 < n ? (path[i + 1] - path[i]).normalized() : Vec2::Zero();
    const Vec2 sum = in + out;
    dir[i] = sum.norm() > 1e-9 ? sum.normalized() : out.norm() > 0 ? out : in;  // a hairpin: the way out
  }
  std::vector<Vec2> l, r;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 normal(-dir[i].y(), dir[i].x());
    const Vec2 seg = (i + 1 < n ? path[i + 1] - path[i] : path[i] - path[i - 1]).normalized();
    const double miter = 1.0 / std::max(0.5, normal.dot(Vec2(-seg.y(), seg.x())));  // at most twice the width
    Vec2 p = path[i];
    if (i == 0) p -= 1e-3 * dir[i];
    if (i + 1 == n) p += 1e-3 * dir[i];
    l.push_back(p + left * miter * normal);
    r.push_back(p - right * miter * normal);
  }
  model::Polygon poly(l.begin(), l.end());
  poly.insert(poly.end(), r.rbegin(), r.rend());
  return poly;
}

// The path of the run of edges [i, k) of a chain.
std::vector<Vec2> run_path(const std::vector<const LifEdge*>& chain, size_t i, size_t k) {
  std::vector<Vec2> path;
  for (size_t m = i; m < k; ++m)
    for (const Vec2& q : chain[m]->path)
      if (path.empty() || (q - path.back()).norm() > 1e-4) path.push_back(q);
  return path;
}

// A run of edges with one corridor as a free-navigation area: the band it allows the kinematic centre, as an
// outline whose drivable part (robot_radius in from it) is that band; a corridor for the contour is that
// outline itself. Lanes half the band's width apart (at most 1 m) so that a narrow band has two along it.
model::Area corridor_area(const std::vector<const LifEdge*>& chain, size_t i, size_t k, double robot_radius) {
  const LifCorridor& c = *chain[i]->corridor;
  const double grow = c.contour ? 0.0 : robot_radius;
  const double band = c.left + c.right + 2.0 * grow - 2.0 * robot_radius;  // the drivable width
  if (!(band > 0.0))
    throw Error(base::format("edge %s: its corridor (%.3g m left, %.3g m right of the path, for the robot's %s) "
                             "leaves no room for a robot of radius %.3g m (robot.radius)",
                             chain[i]->id.c_str(), c.left, c.right, c.contour ? "contour" : "kinematic centre",
                             robot_radius));
  model::Area a;
  a.name = "corridor " + chain[i]->id + (k - i > 1 ? " .. " + chain[k - 1]->id : "");
  a.outline = corridor_polygon(run_path(chain, i, k), c.left + grow, c.right + grow);
  for (size_t m = i; m < k; ++m)
    if (chain[m]->max_speed) a.speed = std::min(a.speed.value_or(*chain[m]->max_speed), *chain[m]->max_speed);
  a.lane_spacing = std::clamp(0.5 * band, model::min_lane_spacing, 1.0);
  return a;
}

model::Region zone_of(const std::string& name, model::Polygon polygon, double d_max) {
  model::Region z;
  z.name = name;
  z.polygon = std::move(polygon);
  Eigen::Vector4d box(1e300, 1e300, -1e300, -1e300);
  for (const Vec2& q : z.polygon) box = {std::min(box[0], q.x()), std::min(box[1], q.y()), std::max(box[2], q.x()),
                                         std::max(box[3], q.y())};
  z.rect = box;
  z.d_max = d_max;
  return z;
}

// An edge and its reverse along the same path are one stretch of route, driven both ways and seen the
// same; so are two edges between the same nodes in the same direction along the same path.
std::vector<const LifEdge*> distinct_edges(const std::vector<LifEdge>& edges, ImportedLayout& out) {
  std::map<std::pair<std::string, std::string>, std::vector<size_t>> between;
  std::vector<const LifEdge*> kept;
  int two_way = 0, parallel = 0;
  // Whether a kept edge from `a` to `b` runs along `path` (reversed: from b to a).
  auto along = [&](const std::string& a, const std::string& b, const std::vector<Vec2>& path, bool reversed) {
    const auto it = between.find({a, b});
    return it != between.end() && std::any_of(it->second.begin(), it->second.end(),
                                              [&](size_t k) { return same_path(edges[k].path, path, reversed); });
  };
  for (size_t i = 0; i < edges.size(); ++i) {
    const LifEdge& e = edges[i];
    if (along(e.to, e.from, e.path, true)) {
      ++two_way;
      continue;
    }
    if (along(e.from, e.to, e.path, false)) {
      ++parallel;
      continue;
    }
    between[{e.from, e.to}].push_back(i);
    kept.push_back(&e);
  }
  if (two_way > 0)
    out.notes.push_back(std::to_string(two_way) + " two-way edge" + (two_way == 1 ? "" : "s") +
                        " (the same path both ways) taken once");
  if (parallel > 0)
    out.notes.push_back(std::to_string(parallel) + " edge" + (parallel == 1 ? "" : "s") +
                        " along the same path as another between the same nodes taken once");
  return kept;
}

// Chains: from every node that is not a plain pass-through (one edge in, one out), follow the edges
// through pass-through nodes. What is left over is loops. Each chain is a route, its corridors zones.
class RouteChains {
 public:
  RouteChains(std::vector<const LifEdge*> kept, const LayoutImportOptions& o, ImportedLayout& out)
      : kept_(std::move(kept)), o_(o), out_(out) {
    for (const LifEdge* e : kept_) ++outd_[e->from], ++in_[e->to], leaving_.emplace(e->from, e);
  }

  void follow() {
    for (const LifEdge* start : kept_) {
      if (used_[start] || pass_through(start->from)) continue;
      std::vector<const LifEdge*> chain{start};
      used_[start] = true;
      while (pass_through(chain.back()->to) && next_unused(chain.back())) {
        chain.push_back(next_unused(chain.back()));
        used_[chain.back()] = true;
      }
      emit(chain, chain.back()->to == chain.front()->from);  // back where it began: a loop through a junction
    }
    for (const LifEdge* start : kept_) {
      if (used_[start]) continue;
      std::vector<const LifEdge*> chain{start};
      used_[start] = true;
      while (chain.back()->to != start->from && next_unused(chain.back())) {
        chain.push_back(next_unused(chain.back()));
        used_[chain.back()] = true;
      }
      emit(chain, chain.back()->to == start->from);
    }
  }

  int contour_unknown() const { return contour_unknown_; }

 private:
  bool pass_through(const std::string& n) { return in_[n] == 1 && outd_[n] == 1; }

  const LifEdge* next_unused(const LifEdge* e) {
    const auto it = leaving_.find(e->to);
    return it == leaving_.end() || used_[it->second] ? nullptr : it->second;
  }

  void emit(const std::vector<const LifEdge*>& chain, bool closed) {
    model::TrajectorySpec t;
    const std::string first = chain.front()->from, last = chain.back()->to;
    t.name = chain.front()->layout + ": " + (closed ? "loop at " + first : first + " -> " + last);
    t.waypoints = waypoints_of(chain);
    t.closed = closed;
    if (closed && t.waypoints.size() > 1 && (t.waypoints.back().p - t.waypoints.front().p).norm() < 1e-4)
      t.waypoints.pop_back();
    for (const LifEdge* e : chain)
      if (e->max_speed) t.cruise_speed = std::min(t.cruise_speed.value_or(*e->max_speed), *e->max_speed);
    out_.trajectories.push_back(std::move(t));
    corridor_zones(chain);
  }

  // Runs of edges with the same corridor become one zone.
  void corridor_zones(const std::vector<const LifEdge*>& chain) {
    for (size_t i = 0; i < chain.size();) {
      if (!chain[i]->corridor) {
        ++i;
        continue;
      }
      const LifCorridor c = *chain[i]->corridor;
      size_t k = i + 1;
      while (k < chain.size() && chain[k]->corridor && chain[k]->corridor->left == c.left &&
             chain[k]->corridor->right == c.right && chain[k]->corridor->contour == c.contour)
        ++k;
      if (o_.corridors_as_areas) {
        out_.areas.push_back(corridor_area(chain, i, k, o_.robot_radius));
        i = k;
        continue;
      }
      const auto d = corridor_d_max(*chain[i], o_.vehicle_width);
      if (!d) {
        contour_unknown_ += static_cast<int>(k - i);
      } else {
        const std::vector<Vec2> path = run_path(chain, i, k);
        model::Region z;
        z.name = "corridor " + chain[i]->id + (k - i > 1 ? " .. " + chain[k - 1]->id : "");
        z.polygon = corridor_polygon(path, c.left, c.right);
        z.d_max = *d;
        out_.corridors.push_back(std::move(z));
      }
      i = k;
    }
  }

  const std::vector<const LifEdge*> kept_;
  const LayoutImportOptions& o_;
  ImportedLayout& out_;
  std::unordered_map<std::string, int> in_, outd_;
  std::unordered_map<std::string, const LifEdge*> leaving_;  // the one edge out of a pass-through node
  std::unordered_map<const LifEdge*, bool> used_;
  int contour_unknown_ = 0;
};

void route_notes(int contour_unknown, ImportedLayout& out) {
  if (contour_unknown > 0)
    out.notes.push_back(base::format(
        "%d edge%s a corridor for the robot's contour: its d_max needs the robot's width (--vehicle-width); "
        "those edges keep the project's d_max",
        contour_unknown, contour_unknown == 1 ? " has" : "s have"));
  if (!out.areas.empty())
    out.notes.push_back(base::format("%zu corridor%s free-navigation area%s, driven freely within the band they allow",
                                     out.areas.size(), out.areas.size() == 1 ? " is a" : "s are",
                                     out.areas.size() == 1 ? "" : "s"));
  if (!out.corridors.empty())
    out.notes.push_back(base::format("%zu corridor zone%s with the d_max the corridor leaves on its narrower side",
                                     out.corridors.size(), out.corridors.size() == 1 ? "" : "s"));
}

}  // namespace

void deviation_zones(const std::vector<LifNodeDeviation>& nodes, const std::vector<LifEdge>& edges,
                     ImportedLayout& out) {
  int exact = 0;
  for (const auto& n : nodes) {
    const LifDeviation& d = n.deviation;
    if (!(std::min(d.a, d.b) > 0.0)) {
      ++exact;
      continue;
    }
    // The ellipse, a millimetre larger so that the node's own steps lie inside at every turn of it.
    model::Polygon ellipse;
    const Vec2 u(std::cos(d.theta), std::sin(d.theta)), v(-u.y(), u.x());
    for (int k = 0; k < 32; ++k) {
      const double t = 2.0 * M_PI * k / 32.0;
      ellipse.push_back(n.at + (d.a + 1e-3) * std::cos(t) * u + (d.b + 1e-3) * std::sin(t) * v);
    }
    out.deviations.push_back(zone_of("allowed deviation " + n.node, std::move(ellipse), std::min(d.a, d.b)));
  }
  for (const auto& e : edges) {
    if (!e.deviation) continue;
    const LifDeviation& d = *e.deviation;
    if (!(std::min(d.a, d.b) > 0.0)) {
      ++exact;
      continue;
    }
    const double w = std::max(d.a, d.b);
    out.deviations.push_back(zone_of("allowed deviation " + e.id, corridor_polygon(e.path, w, w), std::min(d.a, d.b)));
  }
  if (exact > 0)
    out.notes.push_back(base::format("%d allowed deviation%s of 0 (as precisely as the vehicle can): no zone, the "
                                     "project's d_max applies there",
                                     exact, exact == 1 ? "" : "s"));
}

void build_routes(std::vector<LifEdge> edges, const LayoutImportOptions& o, ImportedLayout& out) {
  RouteChains chains(distinct_edges(edges, out), o, out);
  chains.follow();
  route_notes(chains.contour_unknown(), out);
}

}  // namespace detail

void apply_layout(project::Project& p, ImportedLayout& layout) {
  std::vector<model::TrajectorySpec> routes;
  for (auto& t : layout.trajectories) {
    if (t.waypoints.size() < 2) {
      layout.notes.push_back("route \"" + t.name +
                             "\" has a single point (its nodes coincide), nothing to drive: "
                             "left out");
      continue;
    }
    routes.push_back(t);
  }
  if (routes.empty())
    throw Error((layout.where.empty() ? std::string() : layout.where + ": ") + "layout \"" + layout.layout_id +
                "\": no route with two points or more for the robot to drive (every route's nodes coincide)");
  p.trajectories = std::move(routes);
  // A zone replaces the project's region of its name, else joins them: by an index, as a layout may
  // hold 200,000 stations (issue 45: linear work).
  std::unordered_map<std::string, size_t> by_name;
  for (size_t i = 0; i < p.regions.size(); ++i) by_name.emplace(p.regions[i].name, i);
  for (const auto* zones : {&layout.zones, &layout.corridors, &layout.deviations})
    for (const auto& z : *zones) {
      const auto [it, fresh] = by_name.emplace(z.name, p.regions.size());
      if (fresh)
        p.regions.push_back(z);
      else
        p.regions[it->second] = z;
    }
  for (const auto& a : layout.areas) p.put_area(a);
  Eigen::Vector4d b = p.bounds;
  auto grow = [&](const Eigen::Vector2d& q) {
    b = {std::min(b[0], q.x() - 2.0), std::min(b[1], q.y() - 2.0), std::max(b[2], q.x() + 2.0),
         std::max(b[3], q.y() + 2.0)};
  };
  for (const auto& t : p.trajectories)
    for (const auto& w : t.waypoints) grow(w.p);
  for (const auto* zones : {&layout.zones, &layout.corridors, &layout.deviations})
    for (const auto& z : *zones)
      for (const auto& q : z.polygon) grow(q);
  for (const auto& a : layout.areas)
    for (const auto& q : a.outline) grow(q);
  p.bounds = b;
}

}  // namespace waymark::imports
