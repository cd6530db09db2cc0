#include "ui/canvas/canvas_scene.hpp"

#include "ui/document/edits.hpp"

namespace waymark::canvas {

scene::FormationInput formation_input(const formation::Team& team, const formation::SteadyState* P, double p) {
  scene::FormationInput f;
  for (int i = 0; i < team.size(); ++i) {
    scene::FormationRobot r;
    r.id = team.robots[i].id;
    r.position = team.robots[i].position;
    r.absolute_sensor = team.robots[i].sigma_alpha.has_value();
    if (P && P->P_inf.rows() == 2 * team.size()) r.P = P->block(i);
    f.robots.push_back(r);
  }
  if (P)
    for (const auto& e : P->edges) f.edges.emplace_back(e.i, e.j);
  f.p = p;
  f.heading = team.motion.phi_o;
  f.trace_P = P ? P->trace : -1.0;
  f.d_min = team.d_min;
  return f;
}

scene::SceneInput canvas_input(const project::Project& p, const session::Results* r, bool with_results) {
  const estimation::ProjectAnalysis* analysis = with_results && r ? r->analysis.get() : nullptr;
  scene::SceneInput in = scene::input_from_project(p, analysis);
  if (with_results && r && r->montecarlo) {
    in.montecarlo = r->montecarlo->summary();
  }
  if (with_results && r && r->team) {
    in.formation = formation_input(*r->team, r->formation.get(), p.p_min);
  } else if (p.formation) {
    in.formation = formation_input(p.formation->team, nullptr, p.p_min);
  }
  return in;
}

CanvasScene build_canvas_scene(const project::Project& p, std::uint64_t revision, const session::Results* results,
                               const scene::View& view, const scene::LayerSet& layers, const scene::BuildOptions& bo,
                               const std::optional<scene::Picture>& floorplan_picture, const scene::Sight& sight,
                               const std::optional<scene::FormationInput::Before>& before) {
  CanvasScene out;
  const bool fresh = results && results->revision == revision;
  auto input = [&](bool with_results) {
    auto in = canvas_input(p, results, with_results);
    in.floorplan_picture = floorplan_picture;
    in.sight_landmark = sight.landmark;
    in.sight_point = sight.point;
    in.occluders = sight.occluders;
    if (in.formation) in.formation->before = before;
    return in;
  };
  if (fresh || !results) {
    out.current = scene::build_scene(input(true), view, layers, bo);
    return out;
  }
  out.current = scene::build_scene(input(false), view, layers, bo);
  scene::LayerSet only;
  for (auto id : {scene::LayerId::ellipses, scene::LayerId::failures, scene::LayerId::formation})
    if (layers.has(id)) only.set(id);
  out.stale = scene::build_scene(canvas_input(results->snapshot->project, results, true), view, only, bo);
  out.has_stale = true;
  return out;
}

}  // namespace waymark::canvas
