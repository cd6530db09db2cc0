#include "core/model/missions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>

namespace waymark::model {
namespace {

// The drivable part on a grid: a cell is free when its whole square is drivable (its centre at least the
// radius plus half its diagonal from every edge), so that a path through free cells is drivable.
struct FreeGrid {
  Point origin;
  int nx = 0, ny = 0;
  std::vector<unsigned char> free;
  Point centre(int ix, int iy) const { return origin + mission_cell * Point(ix + 0.5, iy + 0.5); }
  bool ok(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < nx && iy < ny && free[iy * nx + ix]; }
  bool cell_of(const Point& p, int& ix, int& iy) const {
    ix = static_cast<int>(std::floor((p.x() - origin.x()) / mission_cell));
    iy = static_cast<int>(std::floor((p.y() - origin.y()) / mission_cell));
    return ok(ix, iy);
  }
  // Whether the straight segment stays in free cells (sampled at a fifth of a cell).
  bool clear(const Point& a, const Point& b) const {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.2 * mission_cell))));
    int ix = 0, iy = 0;
    for (int i = 0; i <= n; ++i)
      if (!cell_of(a + (b - a) * (static_cast<double>(i) / n), ix, iy)) return false;
    return true;
  }
};

FreeGrid free_grid(const Area& area, const Obstacles& obstacles, double radius) {
  FreeGrid g;
  Point lo = area.outline.front(), hi = lo;
  for (const auto& q : area.outline) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  g.origin = lo;
  g.nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / mission_cell));
  g.ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / mission_cell));
  g.free.assign(static_cast<size_t>(g.nx) * g.ny, 0);
  const double r = radius + 0.5 * std::sqrt(2.0) * mission_cell;
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix) g.free[iy * g.nx + ix] = drivable(area, obstacles, r, g.centre(ix, iy)) ? 1 : 0;
  return g;
}

// A* over the free cells, 8-connected without cutting a corner; the cells from `from` to `to`, empty if none.
std::vector<int> shortest(const FreeGrid& g, int from, int to) {
  const size_t n = g.free.size();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> back(n, -1);
  auto h = [&](int c) {
    const double dx = std::abs(c % g.nx - to % g.nx), dy = std::abs(c / g.nx - to / g.nx);
    return std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[from] = 0.0;
  open.emplace(h(from), from);
  while (!open.empty()) {
    const auto [f, c] = open.top();
    open.pop();
    if (c == to) break;
    if (f > cost[c] + h(c) + 1e-9) continue;
    const int x = c % g.nx, y = c / g.nx;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !g.ok(x + dx, y + dy)) continue;
        if (dx != 0 && dy != 0 && (!g.ok(x + dx, y) || !g.ok(x, y + dy))) continue;
        const int d = (y + dy) * g.nx + x + dx;
        const double step = dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0;
        if (cost[c] + step < cost[d]) {
          cost[d] = cost[c] + step, back[d] = c;
          open.emplace(cost[d] + h(d), d);
        }
      }
  }
  std::vector<int> path;
  if (back[to] < 0 && to != from) return path;
  for (int c = to; c >= 0; c = back[c]) path.push_back(c);
  std::reverse(path.begin(), path.end());
  return path;
}

// The path pulled straight: from each kept point, the farthest later point the straight line reaches.
std::vector<Point> pulled(const FreeGrid& g, const std::vector<Point>& pts) {
  std::vector<Point> out{pts.front()};
  size_t i = 0;
  while (i + 1 < pts.size()) {
    size_t j = i + 1;
    while (j + 1 < pts.size() && g.clear(pts[i], pts[j + 1])) ++j;
    out.push_back(pts[j]);
    i = j;
  }
  return out;
}

// Uniform in [0, 1) from 53 bits, the same on every standard library.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

std::vector<TrajectorySpec> random_missions(const Area& area, int area_index, const Obstacles& obstacles, double radius,
                                            double speed, int n, std::uint64_t seed) {
  std::vector<TrajectorySpec> out;
  if (n <= 0 || area.outline.size() < 3) return out;
  const FreeGrid g = free_grid(area, obstacles, radius);
  Point lo = area.outline.front(), hi = lo;
  for (const auto& q : area.outline) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(area_index) + 1);
  auto draw = [&](Point& p, int& cell) {
    for (int k = 0; k < 1000; ++k) {
      p = lo + Point(unit(rng) * (hi.x() - lo.x()), unit(rng) * (hi.y() - lo.y()));
      int ix = 0, iy = 0;
      if (g.cell_of(p, ix, iy)) {
        cell = iy * g.nx + ix;
        return true;
      }
    }
    return false;
  };
  // A small area (a corridor's band, a bay) has missions as long as half its free cells' diagonal allows.
  Point free_lo = hi, free_hi = lo;
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix)
      if (g.ok(ix, iy)) free_lo = free_lo.cwiseMin(g.centre(ix, iy)), free_hi = free_hi.cwiseMax(g.centre(ix, iy));
  const double apart = std::min(min_mission_distance, 0.5 * (free_hi - free_lo).cwiseMax(0.0).norm());
  int tries = 0;
  while (static_cast<int>(out.size()) < n && tries++ < mission_draws_per_mission * n) {
    Point a, b;
    int ca = 0, cb = 0;
    if (!draw(a, ca) || !draw(b, cb)) break;
    if ((b - a).norm() < apart || !(apart > 0.0)) continue;
    const auto cells = shortest(g, ca, cb);
    if (cells.empty()) continue;  // not connected to the first point
    std::vector<Point> pts{a};
    for (size_t i = 1; i + 1 < cells.size(); ++i) pts.push_back(g.centre(cells[i] % g.nx, cells[i] / g.nx));
    pts.push_back(b);
    TrajectorySpec spec;
    spec.name = area.name + " / mission " + std::to_string(out.size() + 1);
    spec.cruise_speed = speed;
    for (const auto& q : pulled(g, pts))
      if (spec.waypoints.empty() || (q - spec.waypoints.back().p).norm() > 1e-6) spec.waypoints.push_back({q, 0.0});
    if (spec.waypoints.size() >= 2) out.push_back(std::move(spec));
  }
  return out;
}

}  // namespace waymark::model
