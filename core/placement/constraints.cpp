#include "core/placement/constraints.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/base/format.hpp"
#include "core/estimation/analysis.hpp"
#include "core/model/occluders.hpp"

namespace waymark::placement {

Constraints Constraints::of(const project::Project& p) {
  Constraints c;
  c.bounds = p.bounds;
  c.allowed = p.mounting.allowed;
  c.forbidden = p.mounting.forbidden;
  c.min_spacing = p.mounting.min_spacing;
  c.index_forbidden();
  // A surface-mounted profile's candidates stand in front of their faces, outside; the baselines and the
  // markers --extend keeps are held to the material as well (issue 45).
  c.occupied = estimation::project_occluders(p);
  return c;
}

void Constraints::index_forbidden() {
  forbidden_boxes.clear();
  for (const auto& poly : forbidden) {
    Eigen::Vector4d box(1e300, 1e300, -1e300, -1e300);
    for (const auto& q : poly)
      box << std::min(box[0], q.x()), std::min(box[1], q.y()), std::max(box[2], q.x()), std::max(box[3], q.y());
    forbidden_boxes.push_back(box);
  }
  forbidden_cells.clear();
  const double w = bounds[2] - bounds[0], h = bounds[3] - bounds[1];
  if (forbidden.size() < 16 || !(w > 0.0 && h > 0.0)) return;  // a few zones: four comparisons each
  // About as many cells as zones, so that a cell holds few of them (at most 512 x 512).
  forbidden_cell = std::max(std::sqrt(w * h / static_cast<double>(forbidden.size())), std::max(w, h) / 512.0);
  forbidden_columns = static_cast<int>(std::floor(w / forbidden_cell)) + 1;
  const int rows = static_cast<int>(std::floor(h / forbidden_cell)) + 1;
  forbidden_cells.assign(static_cast<size_t>(forbidden_columns) * rows, {});
  for (size_t i = 0; i < forbidden_boxes.size(); ++i) {
    const auto& b = forbidden_boxes[i];
    if (b[2] < bounds[0] || b[0] > bounds[2] || b[3] < bounds[1] || b[1] > bounds[3]) continue;  // outside the hall
    for (int r = forbidden_row(b[1]); r <= forbidden_row(b[3]); ++r)
      for (int k = forbidden_column(b[0]); k <= forbidden_column(b[2]); ++k)
        forbidden_cells[static_cast<size_t>(r) * forbidden_columns + k].push_back(static_cast<int>(i));
  }
}

int Constraints::forbidden_column(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - bounds[0]) / forbidden_cell)), 0, forbidden_columns - 1);
}

int Constraints::forbidden_row(double y) const {
  const int rows = static_cast<int>(forbidden_cells.size()) / forbidden_columns;
  return std::clamp(static_cast<int>(std::floor((y - bounds[1]) / forbidden_cell)), 0, rows - 1);
}

bool Constraints::in_forbidden(const Eigen::Vector2d& l) const {
  const auto inside = [&](size_t i) {
    if (i < forbidden_boxes.size()) {
      const auto& b = forbidden_boxes[i];
      if (l.x() < b[0] || l.x() > b[2] || l.y() < b[1] || l.y() > b[3]) return false;
    }
    return model::contains(forbidden[i], l);
  };
  const bool in_hall = l.x() >= bounds[0] && l.x() <= bounds[2] && l.y() >= bounds[1] && l.y() <= bounds[3];
  if (forbidden_cells.empty() || !in_hall) {  // the grid covers the hall (mountable asks only there)
    for (size_t i = 0; i < forbidden.size(); ++i)
      if (inside(i)) return true;
    return false;
  }
  for (int i : forbidden_cells[static_cast<size_t>(forbidden_row(l.y())) * forbidden_columns + forbidden_column(l.x())])
    if (inside(i)) return true;
  return false;
}

std::vector<std::string> mounting_warnings(const project::Project& p) {
  std::vector<std::string> out;
  if (!p.robot.surface_mounted || !p.mounting_surfaces().empty()) return out;
  const std::string why = !p.floorplan                                          ? "the project has no floor plan"
                          : p.mounting.surfaces && p.mounting.surfaces->empty() ? "/mounting/surfaces is empty"
                                                                                : "no layer of the floor plan occludes";
  out.push_back("/robot: profile \"" + p.robot.name +
                "\" mounts its landmarks on surfaces (walls, posts, racks), but " + why +
                ": they are placed at free spots instead, on the routes themselves included (import the floor "
                "plan, or name its layers in mounting.surfaces)");
  return out;
}

KeptMarkerWarnings kept_marker_warnings(const project::Project& p) {
  KeptMarkerWarnings out;
  const auto c = Constraints::of(p);
  for (size_t i = 0; i < p.landmarks.size(); ++i) {
    const auto& l = p.landmarks[i];
    const std::string why = c.why_not(l.position());
    if (!why.empty())
      out.each.push_back(
          base::format("/landmarks/%zu: kept marker %s at (%.2f, %.2f) is %s; an extension keeps every "
                       "marker: move or delete it",
                       i, l.id.c_str(), l.x, l.y, why.c_str()));
  }
  const size_t n = out.each.size();
  if (n > 0)
    out.summary = std::to_string(n) + " kept " + (n == 1 ? "marker breaks" : "markers break") +
                  " a mounting constraint (see the warnings)";
  return out;
}

std::string Constraints::why_not(const Eigen::Vector2d& l) const {
  if (mountable(l)) return {};
  if (!(l.x() >= bounds[0] && l.x() <= bounds[2] && l.y() >= bounds[1] && l.y() <= bounds[3]))
    return "outside the hall (/bounds)";
  if (!allowed.empty()) {
    bool in = false;
    for (const auto& poly : allowed) in = in || model::contains(poly, l);
    if (!in) return "outside the allowed area (/mounting/allowed)";
  }
  for (size_t i = 0; i < forbidden.size(); ++i)
    if (model::contains(forbidden[i], l))
      return "inside forbidden zone " + std::to_string(i + 1) + " (/mounting/forbidden/" + std::to_string(i) + ")";
  if (occupied && occupied->in_material(l)) return "on an occupied area of the floor plan (a rack, a column, a wall)";
  return "within the clearance kept around the routes";
}

bool Constraints::mountable(const Eigen::Vector2d& l) const {
  if (!(l.x() >= bounds[0] && l.x() <= bounds[2] && l.y() >= bounds[1] && l.y() <= bounds[3])) return false;
  if (!allowed.empty()) {
    bool in = false;
    for (const auto& poly : allowed) in = in || model::contains(poly, l);
    if (!in) return false;
  }
  if (in_forbidden(l)) return false;
  if (occupied && occupied->in_material(l)) return false;
  if (path_clearance > 0.0) {
    thread_local std::vector<int> near;
    path.near(l, near);
    if (!near.empty()) return false;
  }
  return true;
}

bool Constraints::admissible(const Eigen::Vector2d& l, std::span<const Eigen::Vector2d> others) const {
  if (!mountable(l)) return false;
  const double d = spacing();
  for (const auto& o : others)
    if ((o - l).squaredNorm() < d * d) return false;
  return true;
}

std::vector<Eigen::Vector2d> Constraints::spacing_neighbours(const Eigen::Vector2d& c, double r,
                                                             std::span<const Eigen::Vector2d> others) const {
  const double reach = r + spacing();
  std::vector<Eigen::Vector2d> out;
  for (const auto& o : others)
    if ((o - c).squaredNorm() <= reach * reach) out.push_back(o);
  return out;
}

namespace {
// A candidate stands this far in front of its face (docs/model.md, Line of sight).
constexpr double face_offset = 0.02;  // m
}  // namespace

void Constraints::add_surfaces(const project::Project& p, std::span<const Eigen::Vector2d> states, double reach,
                               const model::Occluders* occluders) {
  const auto layers = p.mounting_surfaces();
  if (layers.empty() || states.empty()) return;
  const estimation::PointGrid route(states, reach);
  const double spacing = p.mounting.surface_spacing;
  std::vector<int> near;
  // A face's point counts on a side some route passes within reach of: there a robot can see it.
  auto seen_side = [&](const Eigen::Vector2d& f, const Eigen::Vector2d& n) {
    route.near(f + face_offset * n, near);
    for (int i : near)
      if ((states[i] - f).dot(n) > face_offset) return true;
    return false;
  };
  for (const auto* layer : layers) {
    bool used = false;
    for (const auto& outline : layer->outlines) {
      const size_t m = outline.size();  // a closed outline repeats its first point: its last edge is here too
      for (size_t i = 0; i + 1 < m; ++i) {
        const Eigen::Vector2d a = outline[i], b = outline[i + 1], d = b - a;
        const double len = d.norm();
        if (!(len > 1e-6)) continue;
        const Eigen::Vector2d n(-d.y() / len, d.x() / len);
        const int k = std::max(1, static_cast<int>(std::lround(len / spacing)));
        for (int j = 0; j < k; ++j) {
          const Eigen::Vector2d f = a + d * ((j + 0.5) / k);
          for (const Eigen::Vector2d& side : {n, Eigen::Vector2d(-n)}) {
            const Eigen::Vector2d q = f + face_offset * side;
            if (!seen_side(f, side) || !mountable(q)) continue;
            if (occluders && occluders->in_material(q)) continue;  // inside the next rack
            surface.push_back(q);
            used = true;
          }
        }
      }
    }
    if (used) surface_layers.push_back(layer->name);
  }
  surface_grid = estimation::PointGrid(surface, reach);
}

std::vector<Eigen::Vector2d> Constraints::spots(const Eigen::Vector2d& c, double r, double h,
                                                std::span<const Eigen::Vector2d> others) const {
  std::vector<Eigen::Vector2d> pts;
  if (!on_surfaces()) {
    const int n = static_cast<int>(std::floor(r / h));
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) {
        const Eigen::Vector2d q = c + h * Eigen::Vector2d(i, j);
        if ((q - c).norm() <= r && admissible(q, others)) pts.push_back(q);
      }
    return pts;
  }
  thread_local std::vector<int> near;
  surface_grid.near(c, near);
  std::map<std::pair<long, long>, bool> taken;  // one point per cell of side h, the first in index order
  for (int i : near) {
    const Eigen::Vector2d& q = surface[i];
    if ((q - c).norm() > r) continue;
    const std::pair<long, long> cell{std::lround(std::floor((q.x() - c.x()) / h)),
                                     std::lround(std::floor((q.y() - c.y()) / h))};
    if (taken.count(cell) || !admissible(q, others)) continue;
    taken[cell] = true;
    pts.push_back(q);
  }
  return pts;
}

std::vector<Eigen::Vector2d> Constraints::surface_near(const Eigen::Vector2d& l, double h,
                                                       std::span<const Eigen::Vector2d> others, int most) const {
  std::vector<Eigen::Vector2d> pts;
  thread_local std::vector<int> near;
  surface_grid.near(l, near);
  for (int i : near) {
    const Eigen::Vector2d& q = surface[i];
    const double d = (q - l).norm();
    if (d > 0.0 && d <= h && admissible(q, others)) pts.push_back(q);
  }
  if (static_cast<int>(pts.size()) <= most) return pts;
  std::vector<Eigen::Vector2d> spread;
  const double stride = static_cast<double>(pts.size()) / most;
  for (int k = 0; k < most; ++k) spread.push_back(pts[static_cast<size_t>(k * stride)]);
  return spread;
}

}  // namespace waymark::placement
