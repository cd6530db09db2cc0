// A ROS map's free space as polygons (import-floorplan --area-from-free): the 4-connected parts of the free
// cells, each traced along its cell edges into one outer ring and the rings of the obstacles inside it,
// straightened (collinear corners dropped, then Douglas-Peucker within 1.5 cells), in world metres.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_map>

#include "core/imports/floorplan_import.hpp"

namespace waymark::imports::detail {
namespace {

using Cell = Eigen::Vector2i;  // a cell corner (column, row) counted from the lower left

// How far a straightened ring may leave the cells' edges, in cells: a wall drawn at an angle is a staircase whose
// corners stray up to about a cell and a half from its line.
constexpr double straighten_cells = 1.5;

double signed_area(const std::vector<Cell>& ring) {
  double twice = 0.0;
  for (size_t i = 0, n = ring.size(); i < n; ++i) {
    const Cell& a = ring[i];
    const Cell& b = ring[(i + 1) % n];
    twice += static_cast<double>(a.x()) * b.y() - static_cast<double>(b.x()) * a.y();
  }
  return 0.5 * twice;
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

// Douglas-Peucker on the open chain pts[i..j], marking the corners it keeps.
void keep_corners(const std::vector<Eigen::Vector2d>& pts, size_t i, size_t j, double tolerance,
                  std::vector<char>& keep) {
  if (j <= i + 1) return;
  size_t far = i;
  double worst = 0.0;
  for (size_t k = i + 1; k < j; ++k) {
    const double d = distance_to_segment(pts[k], pts[i], pts[j]);
    if (d > worst) worst = d, far = k;
  }
  if (worst <= tolerance) return;
  keep[far] = 1;
  keep_corners(pts, i, far, tolerance, keep);
  keep_corners(pts, far, j, tolerance, keep);
}

// A closed ring straightened within `tolerance` (cells): split at its corner farthest from its first, each half
// simplified on its own, so that the ring's extreme corners stay.
std::vector<Eigen::Vector2d> straightened(const std::vector<Cell>& ring, double tolerance) {
  std::vector<Eigen::Vector2d> pts;
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    const Cell d_in = ring[i] - ring[(i + n - 1) % n], d_out = ring[(i + 1) % n] - ring[i];
    if (d_in.x() * d_out.y() - d_in.y() * d_out.x() != 0) pts.push_back(ring[i].cast<double>());  // a corner
  }
  if (pts.size() < 4) return pts;
  size_t far = 0;
  for (size_t k = 1; k < pts.size(); ++k)
    if ((pts[k] - pts[0]).squaredNorm() > (pts[far] - pts[0]).squaredNorm()) far = k;
  std::vector<Eigen::Vector2d> loop(pts);
  loop.push_back(pts[0]);
  std::vector<char> keep(loop.size(), 0);
  keep[0] = keep[far] = keep.back() = 1;
  keep_corners(loop, 0, far, tolerance, keep);
  keep_corners(loop, far, loop.size() - 1, tolerance, keep);
  std::vector<Eigen::Vector2d> out;
  for (size_t k = 0; k + 1 < loop.size(); ++k)
    if (keep[k]) out.push_back(loop[k]);
  return out.size() >= 3 ? out : pts;
}

// A part's cell edges against every other cell, directed with the part on their left, by their start.
struct PartEdges {
  struct Edge {
    Cell a, b;
    bool used = false;
  };
  int W;
  std::vector<Edge> edges;
  std::unordered_multimap<std::int64_t, int> from;

  std::int64_t key(const Cell& q) const { return static_cast<std::int64_t>(q.y()) * (W + 1) + q.x(); }

  void add(Cell a, Cell b) {
    from.emplace(key(a), static_cast<int>(edges.size()));
    edges.push_back({a, b});
  }

  // Rings: at a corner two parts touch only diagonally the sharpest left turn is taken, so that each ring
  // hugs one side (free cells 4-connected, the rest 8-connected) and stays simple.
  std::vector<std::vector<Cell>> rings() {
    std::vector<std::vector<Cell>> out;
    for (size_t s = 0; s < edges.size(); ++s) {
      if (edges[s].used) continue;
      std::vector<Cell> ring;
      int e = static_cast<int>(s);
      while (e >= 0 && !edges[e].used) {
        edges[e].used = true;
        ring.push_back(edges[e].a);
        const Cell dir = edges[e].b - edges[e].a;
        int next = -1, best = -2;
        const auto [lo, hi] = from.equal_range(key(edges[e].b));
        for (auto it = lo; it != hi; ++it) {
          if (edges[it->second].used) continue;
          const Cell d = edges[it->second].b - edges[it->second].a;
          const int turn = dir.x() * d.y() - dir.y() * d.x();  // 1 left, 0 straight, -1 right
          if (turn > best) best = turn, next = it->second;
        }
        e = next;
      }
      if (ring.size() >= 4) out.push_back(std::move(ring));
    }
    return out;
  }
};

// The free cells' 4-connected parts: each cell's part (-1: not free) and each part's size in cells.
struct FreeParts {
  const std::vector<char>& free;
  int W, H;
  std::vector<int> label;
  std::vector<long> size;

  FreeParts(const std::vector<char>& cells, int width, int height)
      : free(cells), W(width), H(height), label(cells.size(), -1) {}

  bool is_free(int i, int r) const {
    return i >= 0 && r >= 0 && i < W && r < H && free[static_cast<size_t>(r) * W + i];
  }
  bool in(int i, int r, int id) const { return is_free(i, r) && label[static_cast<size_t>(r) * W + i] == id; }

  // Labelled in scan order (row from the bottom, then column).
  void label_all() {
    std::vector<int> stack;
    for (int r = 0; r < H; ++r)
      for (int i = 0; i < W; ++i) {
        const size_t c = static_cast<size_t>(r) * W + i;
        if (!free[c] || label[c] >= 0) continue;
        const int id = static_cast<int>(size.size());
        size.push_back(0);
        label[c] = id;
        stack.assign(1, static_cast<int>(c));
        while (!stack.empty()) {
          const int k = stack.back();
          stack.pop_back();
          ++size[id];
          const int ci = k % W, cr = k / W;
          for (const auto& [di, dr] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            if (!is_free(ci + di, cr + dr)) continue;
            const size_t n = static_cast<size_t>(cr + dr) * W + (ci + di);
            if (label[n] < 0) label[n] = id, stack.push_back(static_cast<int>(n));
          }
        }
      }
  }

  PartEdges edges_of(int id) const {
    PartEdges e{W, {}, {}};
    for (int r = 0; r < H; ++r)
      for (int i = 0; i < W; ++i) {
        if (!in(i, r, id)) continue;
        if (!in(i, r - 1, id)) e.add({i, r}, {i + 1, r});
        if (!in(i + 1, r, id)) e.add({i + 1, r}, {i + 1, r + 1});
        if (!in(i, r + 1, id)) e.add({i + 1, r + 1}, {i, r + 1});
        if (!in(i - 1, r, id)) e.add({i, r + 1}, {i, r});
      }
    return e;
  }
};

// A part's region from its rings: the outer ring runs counter-clockwise (positive area), the obstacles'
// inside it clockwise. None when no ring encloses anything.
std::optional<FreeRegion> region_of(const std::vector<std::vector<Cell>>& rings, long cells,
                                    const std::function<Eigen::Vector2d(double, double)>& world) {
  size_t outer = 0;
  for (size_t k = 1; k < rings.size(); ++k)
    if (signed_area(rings[k]) > signed_area(rings[outer])) outer = k;
  if (rings.empty() || !(signed_area(rings[outer]) > 0.0)) return std::nullopt;
  FreeRegion region;
  region.cells = cells;
  auto to_world = [&](const std::vector<Eigen::Vector2d>& ring) {
    model::Polygon poly;
    for (const auto& q : ring) poly.push_back(world(q.x(), q.y()));
    return poly;
  };
  region.outline = to_world(straightened(rings[outer], straighten_cells));
  for (size_t k = 0; k < rings.size(); ++k)
    if (k != outer && signed_area(rings[k]) < 0.0) region.holes.push_back(to_world(straightened(rings[k], straighten_cells)));
  return region;
}

}  // namespace

std::vector<FreeRegion> trace_free_regions(const std::vector<char>& free, int W, int H, long min_cells,
                                           const std::function<Eigen::Vector2d(double, double)>& world) {
  FreeParts parts{free, W, H};
  parts.label_all();
  std::vector<FreeRegion> out;
  for (int id = 0; id < static_cast<int>(parts.size.size()); ++id) {
    if (parts.size[id] < min_cells) continue;
    if (auto region = region_of(parts.edges_of(id).rings(), parts.size[id], world)) out.push_back(std::move(*region));
  }
  std::stable_sort(out.begin(), out.end(), [](const FreeRegion& a, const FreeRegion& b) { return a.cells > b.cells; });
  return out;
}

}  // namespace waymark::imports::detail
