#include "core/estimation/analysis.hpp"

#include <algorithm>

namespace waymark::estimation {

bool ProjectAnalysis::guarantee_holds() const {
  return std::all_of(trajectories.begin(), trajectories.end(), [](const auto& t) { return t.guarantee_holds(); });
}

std::vector<Linearization> linearize_project(const project::Project& p, std::vector<model::Trajectory>* trajectories) {
  std::vector<Linearization> out;
  for (const auto& spec : p.trajectories) {
    model::Trajectory tr = model::generate_trajectory(spec, p.robot);
    out.push_back(linearize(tr, p.robot, p.sensor, p.p_min, p.regions, p.d_max));
    if (trajectories) trajectories->push_back(std::move(tr));
  }
  return out;
}

ProjectAnalysis analyze(const project::Project& p) {
  ProjectAnalysis out;
  std::vector<model::Trajectory> trajectories;
  std::vector<Linearization> lins = linearize_project(p, &trajectories);
  const auto landmarks = p.landmark_positions();
  for (size_t i = 0; i < lins.size(); ++i) {
    TrajectoryAnalysis ta;
    ta.apriori = apriori_covariances(lins[i], landmarks, true);
    for (int t = 0; t <= lins[i].T(); ++t) {
      const double ratio = ta.apriori.a[t] / lins[i].d_max[t];
      if (ratio > ta.worst_ratio) ta.worst_ratio = ratio, ta.worst_t = t;
    }
    ta.trajectory = std::move(trajectories[i]);
    ta.lin = std::move(lins[i]);
    out.trajectories.push_back(std::move(ta));
  }
  return out;
}

}  // namespace waymark::estimation
