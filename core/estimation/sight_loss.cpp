#include "core/estimation/sight_loss.hpp"

#include <set>

namespace waymark::estimation {

project::Project without_occluders(project::Project p) {
  if (p.floorplan)
    for (auto& layer : p.floorplan->layers) layer.occludes = false;
  return p;
}

SightLoss sight_loss(const project::Project& p, ProjectAnalysis* glass) {
  SightLoss out;
  const auto occluders = project_occluders(p);
  ProjectAnalysis a = analyze(without_occluders(p));
  const auto positions = p.landmark_positions();
  const auto dz = p.landmark_dz();
  std::set<int> hidden;
  for (const auto& ta : a.trajectories) {
    if (!ta.broken.empty()) continue;
    const double h_s = ta.lin.profile.sensor_height;
    for (int t = 1; t < static_cast<int>(ta.apriori.visible.size()); ++t) {
      ++out.steps;
      const auto& vis = ta.apriori.visible[t];
      out.counted += static_cast<long>(vis.size());
      if (!occluders || vis.empty()) continue;
      const SightTest test(*occluders, ta.apriori.S[t].topLeftCorner<2, 2>(), ta.lin.x[t].head<2>(), ta.lin.c, h_s);
      bool any = false;
      for (int j : vis)
        if (test.blocked(positions[j], h_s + dz[j])) {
          ++out.counted_hidden;
          hidden.insert(j);
          any = true;
        }
      out.steps_hidden += any;
    }
  }
  out.landmarks_hidden = static_cast<int>(hidden.size());
  if (glass) *glass = std::move(a);
  return out;
}

}  // namespace waymark::estimation
