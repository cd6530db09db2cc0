#include "core/scene/label_placer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/scene/geometry.hpp"

namespace waymark::scene {
namespace {

bool overlaps(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

// The same label mirrored about its point: horizontally, vertically, both.
Text mirrored(Text t, bool x, bool y) {
  using A = Anchor;
  auto flip_x = [](A a) {
    switch (a) {
      case A::top_left: return A::top_right;
      case A::top_right: return A::top_left;
      case A::left: return A::right;
      case A::right: return A::left;
      case A::bottom_left: return A::bottom_right;
      case A::bottom_right: return A::bottom_left;
      default: return a;
    }
  };
  auto flip_y = [](A a) {
    switch (a) {
      case A::top_left: return A::bottom_left;
      case A::bottom_left: return A::top_left;
      case A::top: return A::bottom;
      case A::bottom: return A::top;
      case A::top_right: return A::bottom_right;
      case A::bottom_right: return A::top_right;
      default: return a;
    }
  };
  if (x) t.anchor = flip_x(t.anchor), t.offset.x() = -t.offset.x();
  if (y) t.anchor = flip_y(t.anchor), t.offset.y() = -t.offset.y();
  return t;
}

int rank(LayerId id) {
  switch (id) {
    case LayerId::failures: return 0;
    case LayerId::trajectories: return 1;
    case LayerId::regions: return 2;
    case LayerId::formation: return 3;
    case LayerId::landmarks: return 4;
    default: return -1;  // not placed
  }
}

// The placed boxes, bucketed in 64 px cells: a site's 1,700 labels are placed in linear time.
class Taken {
 public:
  bool hits(const Eigen::Vector4d& b) const {
    for (int i = cell(b[0]); i <= cell(b[2]); ++i)
      for (int j = cell(b[1]); j <= cell(b[3]); ++j)
        if (const auto it = cells_.find(key(i, j)); it != cells_.end())
          for (const size_t k : it->second)
            if (overlaps(b, boxes_[k])) return true;
    return false;
  }
  void add(const Eigen::Vector4d& b) {
    boxes_.push_back(b);
    for (int i = cell(b[0]); i <= cell(b[2]); ++i)
      for (int j = cell(b[1]); j <= cell(b[3]); ++j) cells_[key(i, j)].push_back(boxes_.size() - 1);
  }

 private:
  static int cell(double px) { return static_cast<int>(std::floor(std::clamp(px, -1e6, 1e6) / 64.0)); }
  static std::int64_t key(int i, int j) { return (static_cast<std::int64_t>(i) << 32) ^ static_cast<std::uint32_t>(j); }
  std::vector<Eigen::Vector4d> boxes_;
  std::unordered_map<std::int64_t, std::vector<size_t>> cells_;
};

}  // namespace

int place_labels(Scene& s, const View& v, const BuildOptions& o) {
  auto text_box = [&](const Text& t) { return o.text_box ? o.text_box(t, v) : estimated_text_box(t, v); };
  Taken taken;
  for (const auto& b : o.reserved) taken.add(b);
  // Screen text keeps its place; a grid number that would run into a reserved box, or into another
  // number, is left out (it repeats every step).
  std::vector<std::pair<size_t, size_t>> drop;
  // The legend's, the title block's and the scale bar's panels are drawn over the scene: a name under them is
  // hidden ("block 2 aisles 13-14" under the legend's box, "dock 6" under the scale bar's, on the distribution
  // centre).
  for (const auto& l : s.layers)
    if (l.id == LayerId::legend || l.id == LayerId::title || l.id == LayerId::scale_bar)
      for (const auto& it : l.items)
        if (const auto* g = std::get_if<Polygon>(&it); g && g->space == Space::screen && !g->points.empty()) {
          Eigen::Vector4d b(g->points[0].x(), g->points[0].y(), g->points[0].x(), g->points[0].y());
          for (const auto& q : g->points)
            b << std::min(b[0], q.x()), std::min(b[1], q.y()), std::max(b[2], q.x()), std::max(b[3], q.y());
          taken.add(b);
        }
  for (size_t li = 0; li < s.layers.size(); ++li)
    for (size_t i = 0; i < s.layers[li].items.size(); ++i)
      if (const auto* t = std::get_if<Text>(&s.layers[li].items[i]); t && t->space == Space::screen) {
        const auto b = text_box(*t);
        if (s.layers[li].id == LayerId::grid && taken.hits(b))
          drop.emplace_back(li, i);
        else
          taken.add(b);
      }
  struct Ref {
    int rank;
    size_t layer, item;
  };
  std::vector<Ref> order;
  for (size_t li = 0; li < s.layers.size(); ++li) {
    const int r = rank(s.layers[li].id);
    if (r < 0) continue;
    for (size_t i = 0; i < s.layers[li].items.size(); ++i)
      if (const auto* t = std::get_if<Text>(&s.layers[li].items[i]); t && t->space == Space::world && !t->text.empty())
        order.push_back({t->keep ? -1 : r, li, i});
  }
  std::stable_sort(order.begin(), order.end(), [](const Ref& a, const Ref& b) { return a.rank < b.rank; });
  int left_out = 0;
  const Eigen::Vector4d screen(-50.0, -50.0, v.width + 50.0, v.height + 50.0);
  for (const Ref& r : order) {
    Text& t = std::get<Text>(s.layers[r.layer].items[r.item]);
    if (!overlaps(text_box(t), screen)) continue;  // off the view: nothing to collide with
    bool placed = false;
    // Only a place wholly inside the view: a label the edge cuts reads as another ("rimeter" for the route
    // "perimeter", "26" for marker 1266). One that fits nowhere inside is left out like a colliding one.
    auto in_view = [&](const Eigen::Vector4d& b) { return b[0] >= 0 && b[1] >= 0 && b[2] <= v.width && b[3] <= v.height; };
    for (const auto& [mx, my] :
         std::array<std::pair<bool, bool>, 4>{{{false, false}, {true, false}, {false, true}, {true, true}}}) {
      const Text candidate = mirrored(t, mx, my);
      const Eigen::Vector4d box = text_box(candidate);
      if (taken.hits(box) || !in_view(box)) continue;
      t = candidate;
      taken.add(box);
      placed = true;
      break;
    }
    if (!placed && t.keep) {
      taken.add(text_box(t));
    } else if (!placed) {
      drop.emplace_back(r.layer, r.item);
      ++left_out;
    }
  }
  // Erased last to first within each layer, so that the indices stay valid.
  std::sort(drop.begin(), drop.end(), [](const auto& a, const auto& b) { return a > b; });
  for (const auto& [li, i] : drop)
    s.layers[li].items.erase(s.layers[li].items.begin() + static_cast<std::ptrdiff_t>(i));
  return left_out;
}

}  // namespace waymark::scene
