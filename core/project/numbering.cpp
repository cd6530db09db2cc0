#include "core/project/numbering.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <set>
#include <tuple>

#include "core/model/geometry.hpp"

namespace waymark::project {
namespace {

struct WalkKey {
  int route = std::numeric_limits<int>::max();  // none: after every route
  double s = 0.0;                               // m along the route's drawn polyline
  double y = 0.0, x = 0.0;                      // no route: row by row
};

WalkKey walk_key(const std::vector<model::TrajectorySpec>& routes, const Eigen::Vector2d& q) {
  WalkKey k;
  k.y = q.y(), k.x = q.x();
  double best = std::numeric_limits<double>::infinity();
  for (size_t r = 0; r < routes.size(); ++r) {
    const auto& w = routes[r].waypoints;
    const size_t n = w.size();
    const size_t segments = routes[r].closed && n > 2 ? n : (n > 0 ? n - 1 : 0);
    double s = 0.0;
    for (size_t i = 0; i < segments; ++i) {
      const Eigen::Vector2d a = w[i].p, b = w[(i + 1) % n].p;
      const double len = (b - a).norm();
      const double t = len > 0 ? std::clamp((q - a).dot(b - a) / (len * len), 0.0, 1.0) : 0.0;
      const double d = (a + t * (b - a) - q).norm();
      if (d < best - 1e-9) best = d, k.route = static_cast<int>(r), k.s = s + t * len;
      s += len;
    }
  }
  return k;
}

std::vector<int> walk_order(const std::vector<Landmark>& landmarks, const std::vector<model::TrajectorySpec>& routes) {
  std::vector<WalkKey> keys;
  for (const auto& l : landmarks) keys.push_back(walk_key(routes, l.position()));
  std::vector<int> order(landmarks.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const auto& ka = keys[a];
    const auto& kb = keys[b];
    return std::tie(ka.route, ka.s, ka.y, ka.x, landmarks[a].id) <
           std::tie(kb.route, kb.s, kb.y, kb.x, landmarks[b].id);
  });
  return order;
}

}  // namespace

std::vector<int> walk_order(const Project& p) { return walk_order(p.landmarks, p.trajectories); }

int number_landmarks(Project& p) { return number_landmarks(p.landmarks, p.trajectories); }

int number_landmarks(std::vector<Landmark>& landmarks, const std::vector<model::TrajectorySpec>& routes) {
  std::set<int> used;
  for (const auto& l : landmarks)
    if (l.number > 0) used.insert(l.number);
  int next = 1, given = 0;
  for (int i : walk_order(landmarks, routes)) {
    auto& l = landmarks[i];
    if (l.number > 0) continue;
    while (used.count(next)) ++next;
    l.number = next;
    used.insert(next);
    ++given;
  }
  return given;
}

int renumber_landmarks(Project& p) {
  int n = 0, changed = 0;
  for (int i : walk_order(p)) {
    changed += p.landmarks[i].number != ++n;
    p.landmarks[i].number = n;
  }
  return changed;
}

}  // namespace waymark::project
