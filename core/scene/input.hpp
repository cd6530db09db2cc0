#pragma once
// What the scene is built from: the project, its results (all optional) and the drawing options.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/estimation/analysis.hpp"
#include "core/project/project.hpp"
#include "core/scene/formation_input.hpp"
#include "core/scene/primitives.hpp"

namespace waymark::scene {

// p_MC as the title block shows it (000 V-B): the fraction with its 95% Wilson interval.
struct MonteCarloSummary {
  double p_mc = 0.0;
  std::optional<Eigen::Vector2d> interval;  // lower, upper (95%, over episodes)
  long long episodes = 0;                   // 0: unknown
  std::optional<double> p_run;              // the share of episodes never outside d_max
  std::optional<Eigen::Vector2d> p_run_interval;
  std::string verdict;         // of the guarantee that decides: "meets", "fails", "undecided"; empty: not known
  bool run_guarantee = false;  // the verdict is p_run's (whole runs), not p_MC's
};

// What every sink prints of a Monte Carlo result (the scene's title panel, the plan's title block), in two
// lines: the verdict ("Monte Carlo meets p_min, 1000 episodes") and the numbers ("p_MC 0.9934 [0.9912,
// 0.9951], p_run 0.962 [0.950, 0.972]").
std::string montecarlo_verdict_line(const MonteCarloSummary& m);
std::string montecarlo_numbers_line(const MonteCarloSummary& m);

struct SceneInput {
  const project::Project* project = nullptr;              // required
  const estimation::ProjectAnalysis* analysis = nullptr;  // null: no ellipses, no failure marks
  std::optional<MonteCarloSummary> montecarlo;
  std::optional<FormationInput> formation;
  std::vector<std::vector<Point>> floorplan;  // outlines of an imported plan, world m (closed or open lines)
  std::optional<Picture> floorplan_picture;   // a raster plan's pixels (io::floorplan_picture loads them)
};

struct BuildOptions {
  int ellipse_every = 10;  // k: the ellipse of every k-th step (and of the last one); 1 = all
  // Level of detail: k grows so that drawn ellipses are at least this far apart on screen (0: off).
  double ellipse_min_spacing_px = 6.0;
  float px = 1.0f;               // multiplies every pixel size (widths, markers, text): print sizes, high DPI
  bool grid_everywhere = false;  // grid over the whole viewport (the editor) or only over the content (prints)
};

// Reads what the scene can show from a project's own sections, tolerating their absence:
//  montecarlo: "p_mc" (or "result"/"results" { "p_mc" }), optional "interval" or "ci" [lo, hi], "episodes";
//  floorplan:  "outlines" (or "lines"): [[[x, y], ...], ...] in world metres.
std::optional<MonteCarloSummary> montecarlo_summary(const nlohmann::json& section);
// The same from the keys of the project's "montecarlo" section that its settings do not use.
std::optional<MonteCarloSummary> montecarlo_summary(const project::Project& p);
std::vector<std::vector<Point>> floorplan_outlines(const nlohmann::json& section);

// A SceneInput with everything the project file itself holds; the caller adds analysis and formation.
SceneInput input_from_project(const project::Project& p, const estimation::ProjectAnalysis* analysis);

}  // namespace waymark::scene
