#include "core/project/project.hpp"

namespace waymark::project {

std::vector<Eigen::Vector2d> Project::landmark_positions() const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(landmarks.size());
  for (const auto& l : landmarks) out.push_back(l.position());
  return out;
}

}  // namespace waymark::project
