#include "core/formation/rpmg.hpp"

#include <algorithm>
#include <numeric>

#include "core/base/error.hpp"

namespace waymark::formation {

namespace {

double distance(const Eigen::VectorXd& X, int i, int j) { return (X.segment<2>(2 * j) - X.segment<2>(2 * i)).norm(); }

std::vector<Edge> preset_edges(const Team& team, const Eigen::VectorXd& X) {
  const int n = team.size();
  std::vector<Edge> out;
  switch (team.rpmg.preset) {
    case GraphPreset::complete:
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          if (i != j) out.push_back({i, j});
      break;
    case GraphPreset::ring:
      for (int i = 0; i < n; ++i) out.push_back({i, (i + 1) % n});
      break;
    case GraphPreset::chain:
      for (int i = 0; i + 1 < n; ++i) out.push_back({i, i + 1});
      break;
    case GraphPreset::nearest_k: {
      std::vector<int> order;
      for (int i = 0; i < n; ++i) {
        order.resize(n);
        std::iota(order.begin(), order.end(), 0);
        order.erase(order.begin() + i);
        std::stable_sort(order.begin(), order.end(),
                         [&](int a, int b) { return distance(X, i, a) < distance(X, i, b); });
        for (int m = 0; m < std::min(team.rpmg.k, n - 1); ++m) out.push_back({i, order[m]});
      }
      break;
    }
    case GraphPreset::free: out = team.rpmg.edges; break;
  }
  return out;
}

}  // namespace

std::vector<Edge> rpmg_edges(const Team& team, const Eigen::VectorXd& X) {
  std::vector<Edge> edges = preset_edges(team, X);
  if (team.rpmg.sensing_range) {
    const double range = *team.rpmg.sensing_range;
    std::erase_if(edges, [&](const Edge& e) { return distance(X, e.i, e.j) > range; });
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& a, const Edge& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  return edges;
}

void require_localizable(const Team& team, const Eigen::VectorXd& X, const std::vector<Edge>& edges) {
  const int n = team.size();
  if (edges.empty())
    throw Error(team.rpmg.sensing_range ? "the RPMG has no edges within the sensing range: no robot measures another"
                                        : "the RPMG has no edges: no robot measures another");
  const double scale = std::max(1.0, X.cwiseAbs().maxCoeff());  // of the positions, not of d_min
  for (const Edge& e : edges)
    if (distance(X, e.i, e.j) <= 1e-9 * scale)
      throw Error("robots " + team.robots[e.i].id + " and " + team.robots[e.j].id +
                  " coincide: the bearing between them is undefined");
  // Union-find over the undirected graph; a component is anchored when it holds an absolute sensor.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const Edge& e : edges) parent[root(e.i)] = root(e.j);
  std::vector<bool> anchored(n, false);
  bool any_absolute = false;
  for (int i = 0; i < n; ++i)
    if (team.robots[i].sigma_alpha) anchored[root(i)] = any_absolute = true;
  if (!any_absolute)
    throw Error(
        "/formation/robots: no robot has an absolute position sensor (sigma_alpha): the team cannot be localized");
  std::vector<std::string> lost;
  for (int i = 0; i < n; ++i)
    if (!anchored[root(i)]) lost.push_back(team.robots[i].id);
  if (lost.empty()) return;
  std::string names = lost.front();
  for (size_t k = 1; k < lost.size(); ++k) names += (k + 1 == lost.size() ? " and " : ", ") + lost[k];
  throw Error((lost.size() == 1 ? "robot " + names + " cannot" : "robots " + names + " cannot") +
              " be localized: no path to an absolute sensor");
}

}  // namespace waymark::formation
