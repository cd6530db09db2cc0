#include "core/project/project.hpp"

#include <algorithm>

namespace waymark::project {

std::vector<Eigen::Vector2d> Project::landmark_positions() const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(landmarks.size());
  for (const auto& l : landmarks) out.push_back(l.position());
  return out;
}

std::optional<double> Project::default_landmark_height() const {
  return robot.landmark_height ? robot.landmark_height : ceiling_height;
}

std::vector<const PlanLayer*> Project::mounting_surfaces() const {
  std::vector<const PlanLayer*> out;
  if (!robot.surface_mounted || !floorplan) return out;
  for (const auto& layer : floorplan->layers) {
    const bool named = mounting.surfaces && std::find(mounting.surfaces->begin(), mounting.surfaces->end(),
                                                      layer.name) != mounting.surfaces->end();
    if (mounting.surfaces ? named : layer.occludes) out.push_back(&layer);
  }
  return out;
}

double Project::default_dz() const {
  const auto h = default_landmark_height();
  return h ? *h - robot.sensor_height : 0.0;
}

std::vector<double> Project::landmark_dz() const {
  std::vector<double> out;
  out.reserve(landmarks.size());
  const double fallback = default_dz();
  for (const auto& l : landmarks) out.push_back(l.height ? *l.height - robot.sensor_height : fallback);
  return out;
}

}  // namespace waymark::project
