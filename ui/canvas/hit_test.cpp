#include "ui/canvas/hit_test.hpp"

#include "core/model/geometry.hpp"
#include "ui/document/edits.hpp"

namespace waymark::canvas {

using K = document::Selection::Kind;

Hit hit_test(const project::Project& p, const Eigen::Vector2d& at, double tolerance, bool formation_mode) {
  Hit best;
  double best_d = tolerance;
  auto consider = [&](const Eigen::Vector2d& pos, document::Selection s) {
    const double d = (pos - at).norm();
    if (d <= best_d) best_d = d, best = {s, pos};
  };
  if (formation_mode) {
    if (p.formation)
      for (int i = 0; i < p.formation->team.size(); ++i)
        consider(p.formation->team.robots[i].position, document::Selection::of(K::robot, i));
    return best;
  }
  // Handles first: a corner or a waypoint wins over the line or area it belongs to. The Select tool moves
  // a formation's robots too (issue 47 point 6); the Formation tool alone edits their edges.
  if (p.formation)
    for (int i = 0; i < p.formation->team.size(); ++i)
      consider(p.formation->team.robots[i].position, document::Selection::of(K::robot, i));
  for (int i = 0; i < static_cast<int>(p.landmarks.size()); ++i)
    consider(p.landmarks[i].position(), document::Selection::of(K::landmark, i));
  for (int t = 0; t < static_cast<int>(p.trajectories.size()); ++t)
    for (int w = 0; w < static_cast<int>(p.trajectories[t].waypoints.size()); ++w)
      consider(p.trajectories[t].waypoints[w].p, document::Selection::of(K::waypoint, t, w));
  auto corners = [&](const std::vector<model::Polygon>& polys, K kind) {
    for (int i = 0; i < static_cast<int>(polys.size()); ++i)
      for (int v = 0; v < static_cast<int>(polys[i].size()); ++v)
        consider(polys[i][v], document::Selection::of(kind, i, v));
  };
  std::vector<model::Polygon> region_polys;
  for (const auto& r : p.regions) region_polys.push_back(r.polygon);
  corners(region_polys, K::region_vertex);
  corners(p.mounting.allowed, K::allowed_vertex);
  corners(p.mounting.forbidden, K::forbidden_vertex);
  std::vector<model::Polygon> area_outlines;
  for (const auto& a : p.areas) area_outlines.push_back(a.outline);
  corners(area_outlines, K::area_vertex);
  if (!best.what.empty()) return best;

  for (int t = 0; t < static_cast<int>(p.trajectories.size()); ++t) {
    const int seg = document::nearest_segment(p.trajectories[t], at, tolerance);
    if (seg >= 0) return {document::Selection::of(K::trajectory, t, seg), at};
  }
  // Areas last, the smallest kind of thing on top: forbidden zones, then regions, then mounting areas.
  for (int i = static_cast<int>(p.mounting.forbidden.size()) - 1; i >= 0; --i)
    if (model::contains(p.mounting.forbidden[i], at)) return {document::Selection::of(K::forbidden, i), at};
  for (int i = static_cast<int>(p.regions.size()) - 1; i >= 0; --i)
    if (model::contains(p.regions[i].polygon, at)) return {document::Selection::of(K::region, i), at};
  for (int i = static_cast<int>(p.mounting.allowed.size()) - 1; i >= 0; --i)
    if (model::contains(p.mounting.allowed[i], at)) return {document::Selection::of(K::allowed, i), at};
  // Free-navigation areas under everything: they often cover the whole floor.
  for (int i = static_cast<int>(p.areas.size()) - 1; i >= 0; --i)
    if (model::contains(p.areas[i].outline, at)) return {document::Selection::of(K::area, i), at};
  return best;
}

}  // namespace waymark::canvas
