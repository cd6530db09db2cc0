#pragma once
// The scenes the canvas draws: the current project with the results when they belong to its revision;
// otherwise the current geometry plus the older revision's results as a separate, dimmed scene, so that
// old ellipses never appear as if they described the new layout (issue 7: dimmed, never mixed).
#include <cstdint>

#include "core/session/worker.hpp"
#include "core/scene/build.hpp"

namespace waymark::canvas {

struct CanvasScene {
  scene::Scene current;
  scene::Scene stale;  // ellipses, failures and formation of an older revision
  bool has_stale = false;
};

// The formation as the scene draws it, from the team and its steady state (P null: robots only).
scene::FormationInput formation_input(const formation::Team& team, const formation::SteadyState* P, double p);

scene::SceneInput canvas_input(const project::Project& p, const session::Results* r, bool with_results);

CanvasScene build_canvas_scene(const project::Project& p, std::uint64_t revision, const session::Results* results,
                               const scene::View& view, const scene::LayerSet& layers, const scene::BuildOptions& bo,
                               const std::optional<scene::Picture>& floorplan_picture = std::nullopt,
                               const scene::Sight& sight = {},
                               const std::optional<scene::FormationInput::Before>& before = std::nullopt);

}  // namespace waymark::canvas
