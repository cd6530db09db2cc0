#include "core/scene/input.hpp"

namespace waymark::scene {

SceneInput input_from_project(const project::Project& p, const estimation::ProjectAnalysis* analysis) {
  SceneInput in;
  in.project = &p;
  in.analysis = analysis;
  if (p.montecarlo) in.montecarlo = p.montecarlo->recorded;
  if (p.floorplan) in.floorplan = p.floorplan->all_outlines();
  return in;
}

}  // namespace waymark::scene
