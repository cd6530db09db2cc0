#include "ui/document/edits.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include "core/base/error.hpp"
#include "core/formation/rpmg.hpp"
#include "core/project/numbering.hpp"

namespace waymark::document {
namespace {

bool valid_trajectory(const project::Project& p, int t) {
  return t >= 0 && t < static_cast<int>(p.trajectories.size());
}

}  // namespace

int add_trajectory(project::Project& p, const Point& first) {
  model::TrajectorySpec t;
  int n = static_cast<int>(p.trajectories.size()) + 1;
  auto taken = [&](const std::string& name) {
    return std::any_of(p.trajectories.begin(), p.trajectories.end(), [&](const auto& x) { return x.name == name; });
  };
  while (taken("path " + std::to_string(n))) ++n;
  t.name = "path " + std::to_string(n);
  t.waypoints.push_back({first, 0.0});
  p.trajectories.push_back(std::move(t));
  return static_cast<int>(p.trajectories.size()) - 1;
}

void add_waypoint(project::Project& p, int trajectory, const Point& at) {
  if (!valid_trajectory(p, trajectory)) return;
  p.trajectories[trajectory].waypoints.push_back({at, 0.0});
}

void insert_waypoint(project::Project& p, int trajectory, int after_index, const Point& at) {
  if (!valid_trajectory(p, trajectory)) return;
  auto& w = p.trajectories[trajectory].waypoints;
  const int pos = std::clamp(after_index + 1, 0, static_cast<int>(w.size()));
  w.insert(w.begin() + pos, model::Waypoint{at, 0.0});
}

void move_waypoint(project::Project& p, int trajectory, int waypoint, const Point& to) {
  if (!valid_trajectory(p, trajectory)) return;
  auto& w = p.trajectories[trajectory].waypoints;
  if (waypoint >= 0 && waypoint < static_cast<int>(w.size())) w[waypoint].p = to;
}

void delete_waypoint(project::Project& p, int trajectory, int waypoint) {
  if (!valid_trajectory(p, trajectory)) return;
  auto& w = p.trajectories[trajectory].waypoints;
  if (waypoint < 0 || waypoint >= static_cast<int>(w.size())) return;
  w.erase(w.begin() + waypoint);
  // A path of one point cannot be driven and would only make the analysis fail.
  if (w.size() < 2) p.trajectories.erase(p.trajectories.begin() + trajectory);
}

int nearest_segment(const model::TrajectorySpec& t, const Point& at, double tolerance) {
  const int n = static_cast<int>(t.waypoints.size());
  int best = -1;
  double best_d = tolerance;
  const int segments = t.closed ? n : n - 1;
  for (int i = 0; i < segments; ++i) {
    const double d = model::distance_to_segment(at, t.waypoints[i].p, t.waypoints[(i + 1) % n].p);
    if (d <= best_d) best_d = d, best = i;
  }
  return best;
}

std::string next_landmark_id(const project::Project& p) {
  int next = 1;
  for (const auto& l : p.landmarks) {
    if (l.id.size() > 1 && (l.id[0] == 'L' || l.id[0] == 'l')) {
      try {
        next = std::max(next, std::stoi(l.id.substr(1)) + 1);
      } catch (const std::exception&) {
      }
    }
  }
  for (;; ++next) {
    const std::string id = "L" + std::to_string(next);
    if (std::none_of(p.landmarks.begin(), p.landmarks.end(), [&](const auto& l) { return l.id == id; })) return id;
  }
}

int add_landmark(project::Project& p, const Point& at, bool fixed) {
  project::Landmark l;
  l.id = next_landmark_id(p);
  l.x = at.x();
  l.y = at.y();
  l.fixed = fixed;
  p.landmarks.push_back(l);
  project::number_landmarks(p);
  return static_cast<int>(p.landmarks.size()) - 1;
}

void move_landmark(project::Project& p, int landmark, const Point& to) {
  if (landmark < 0 || landmark >= static_cast<int>(p.landmarks.size())) return;
  p.landmarks[landmark].x = to.x();
  p.landmarks[landmark].y = to.y();
}

int add_rect_region(project::Project& p, const Point& a, const Point& b, double d_max) {
  model::Region r;
  r.name = "zone " + std::to_string(p.regions.size() + 1);
  const Eigen::Vector4d rect(std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()),
                             std::max(a.y(), b.y()));
  r.rect = rect;
  r.polygon = model::rectangle(rect[0], rect[1], rect[2], rect[3]);
  r.d_max = d_max;
  p.regions.push_back(std::move(r));
  return static_cast<int>(p.regions.size()) - 1;
}

int add_area(project::Project& p, const model::Polygon& outline) {
  model::Area a;
  a.outline = outline;
  // The file refuses two areas of one name (their lanes are named after them).
  for (int n = static_cast<int>(p.areas.size()) + 1; a.name.empty(); ++n) {
    const std::string name = "area " + std::to_string(n);
    if (std::none_of(p.areas.begin(), p.areas.end(), [&](const model::Area& b) { return b.name == name; }))
      a.name = name;
  }
  p.areas.push_back(std::move(a));
  return static_cast<int>(p.areas.size()) - 1;
}

int add_polygon_region(project::Project& p, const model::Polygon& poly, double d_max) {
  model::Region r;
  r.name = "zone " + std::to_string(p.regions.size() + 1);
  r.polygon = poly;
  r.d_max = d_max;
  p.regions.push_back(std::move(r));
  return static_cast<int>(p.regions.size()) - 1;
}

model::Polygon* polygon_of(project::Project& p, Selection::Kind kind, int index) {
  using K = Selection::Kind;
  auto pick = [&](auto& list) -> model::Polygon* {
    if (index < 0 || index >= static_cast<int>(list.size())) return nullptr;
    if constexpr (std::is_same_v<std::decay_t<decltype(list[0])>, model::Region>)
      return &list[index].polygon;
    else if constexpr (std::is_same_v<std::decay_t<decltype(list[0])>, model::Area>)
      return &list[index].outline;
    else
      return &list[index];
  };
  switch (kind) {
    case K::region:
    case K::region_vertex: return pick(p.regions);
    case K::allowed:
    case K::allowed_vertex: return pick(p.mounting.allowed);
    case K::forbidden:
    case K::forbidden_vertex: return pick(p.mounting.forbidden);
    case K::area:
    case K::area_vertex: return pick(p.areas);
    default: return nullptr;
  }
}

const model::Polygon* polygon_of(const project::Project& p, Selection::Kind kind, int index) {
  return polygon_of(const_cast<project::Project&>(p), kind, index);  // the non-const one only looks
}

namespace {
// A rectangle region whose corner moves is a polygon from then on (its rect would no longer describe it).
void drop_rect(project::Project& p, Selection::Kind kind, int index) {
  using K = Selection::Kind;
  if ((kind == K::region || kind == K::region_vertex) && index >= 0 && index < static_cast<int>(p.regions.size()))
    p.regions[index].rect.reset();
}
}  // namespace

void move_vertex(project::Project& p, Selection::Kind kind, int index, int vertex, const Point& to) {
  auto* poly = polygon_of(p, kind, index);
  if (!poly || vertex < 0 || vertex >= static_cast<int>(poly->size())) return;
  (*poly)[vertex] = to;
  drop_rect(p, kind, index);
}

void translate_polygon(project::Project& p, Selection::Kind kind, int index, const Point& delta) {
  auto* poly = polygon_of(p, kind, index);
  if (!poly) return;
  for (auto& v : *poly) v += delta;
  using K = Selection::Kind;
  if ((kind == K::region) && p.regions[index].rect) {
    auto& r = *p.regions[index].rect;
    r += Eigen::Vector4d(delta.x(), delta.y(), delta.x(), delta.y());
  }
}

bool delete_selected(project::Project& p, const Selection& s) {
  using K = Selection::Kind;
  auto erase = [&](auto& list, int i) {
    if (i < 0 || i >= static_cast<int>(list.size())) return false;
    list.erase(list.begin() + i);
    return true;
  };
  switch (s.kind) {
    case K::trajectory: return erase(p.trajectories, s.index);
    case K::waypoint:
      if (!valid_trajectory(p, s.index)) return false;
      delete_waypoint(p, s.index, s.sub);
      return true;
    case K::landmark: return erase(p.landmarks, s.index);
    case K::region: return erase(p.regions, s.index);
    case K::allowed: return erase(p.mounting.allowed, s.index);
    case K::forbidden: return erase(p.mounting.forbidden, s.index);
    case K::area: return erase(p.areas, s.index);
    case K::region_vertex:
    case K::allowed_vertex:
    case K::forbidden_vertex:
    case K::area_vertex: {
      auto* poly = polygon_of(p, s.kind, s.index);
      if (!poly || poly->size() <= 3) return false;  // a polygon keeps three corners at least
      drop_rect(p, s.kind, s.index);
      return erase(*poly, s.sub);
    }
    case K::robot: {
      if (!p.formation) return false;
      auto& f = *p.formation;
      if (s.index < 0 || s.index >= f.team.size() || f.team.size() <= 1) return false;
      f.team.robots.erase(f.team.robots.begin() + s.index);
      std::vector<formation::Edge> kept;
      for (auto e : f.team.rpmg.edges) {
        if (e.i == s.index || e.j == s.index) continue;
        if (e.i > s.index) --e.i;
        if (e.j > s.index) --e.j;
        kept.push_back(e);
      }
      f.team.rpmg.edges = kept;
      return true;
    }
    case K::none: return false;
  }
  return false;
}

int rebase_placement(std::vector<project::Landmark>& current, const std::vector<project::Landmark>& base,
                     const std::vector<project::Landmark>& placed) {
  // By id in O(1): this runs on the UI thread, and a distribution centre has some 1,500 markers.
  using Index = std::unordered_map<std::string, const project::Landmark*>;
  auto index = [](const std::vector<project::Landmark>& v) {
    Index m;
    for (const auto& l : v) m.emplace(l.id, &l);
    return m;
  };
  const Index in_base = index(base), in_placed = index(placed), in_current = index(current);
  auto find = [](const Index& m, const std::string& id) -> const project::Landmark* {
    const auto it = m.find(id);
    return it == m.end() ? nullptr : it->second;
  };
  int kept = 0;
  std::vector<project::Landmark> out;
  std::set<std::string> taken;
  std::set<int> numbers;  // a number the user's set holds stays theirs; a clashing addition is numbered anew
  // The user's set first, in its order: untouched landmarks follow the placement (moved or pruned).
  for (const auto& l : current) {
    const auto* b = find(in_base, l.id);
    if (b && *b == l) {
      if (const auto* p = find(in_placed, l.id)) out.push_back(*p), taken.insert(l.id);
      continue;
    }
    ++kept;  // moved, edited, or added while the placement ran
    out.push_back(l);
    taken.insert(l.id);
  }
  for (const auto& l : out) numbers.insert(l.number);
  for (const auto& b : base)
    if (!find(in_current, b.id)) ++kept;  // deleted by the user: stays deleted
  // Then what the placement added.
  for (const auto& p : placed) {
    if (find(in_base, p.id)) continue;
    project::Landmark l = p;
    for (int n = 2; taken.count(l.id); ++n) l.id = p.id + "-" + std::to_string(n);
    taken.insert(l.id);
    if (l.number > 0 && !numbers.insert(l.number).second) l.number = 0;
    out.push_back(l);
  }
  current = std::move(out);
  return kept;
}

Point enforce_d_min(const formation::Team& team, int robot, Point to) {
  const double d_min = team.d_min;
  for (int round = 0; round < 8; ++round) {
    bool moved = false;
    for (int j = 0; j < team.size(); ++j) {
      if (j == robot) continue;
      const Point other = team.robots[j].position;
      Point d = to - other;
      const double n = d.norm();
      if (n >= d_min) continue;
      // Push radially out of the disc; a coincident point goes out along +x.
      d = n > 1e-12 ? Point(d / n) : Point(1.0, 0.0);
      to = other + d * d_min * (1.0 + 1e-9);
      moved = true;
    }
    if (!moved) break;
  }
  return to;
}

void move_robot(project::Project& p, int robot, const Point& to) {
  if (!p.formation) return;
  auto& f = *p.formation;
  if (robot < 0 || robot >= f.team.size()) return;
  f.team.robots[robot].position = enforce_d_min(f.team, robot, to);
}

void toggle_edge(project::Project& p, int i, int j) {
  if (!p.formation) return;
  auto& f = *p.formation;
  if (i == j || i < 0 || j < 0 || i >= f.team.size() || j >= f.team.size()) return;
  auto& g = f.team.rpmg;
  if (g.preset != formation::GraphPreset::free) {
    g.edges = formation::rpmg_edges(f.team);
    g.preset = formation::GraphPreset::free;
  }
  const formation::Edge e{i, j};
  auto it = std::find(g.edges.begin(), g.edges.end(), e);
  if (it != g.edges.end())
    g.edges.erase(it);
  else
    g.edges.push_back(e);
}

void toggle_absolute_sensor(project::Project& p, int robot, double sigma_alpha) {
  if (!p.formation) return;
  auto& f = *p.formation;
  if (robot < 0 || robot >= f.team.size()) return;
  auto& s = f.team.robots[robot].sigma_alpha;
  if (s)
    s.reset();
  else
    s = sigma_alpha;
}

Point snap(const Point& p, double step) {
  if (step <= 0) return p;
  return {std::round(p.x() / step) * step, std::round(p.y() / step) * step};
}

}  // namespace waymark::document
