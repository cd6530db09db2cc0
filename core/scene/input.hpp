#pragma once
// What the scene is built from: the project, its results (all optional) and the drawing options.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/estimation/analysis.hpp"
#include "core/project/project.hpp"
#include "core/project/verdict.hpp"
#include "core/scene/formation_input.hpp"
#include "core/scene/primitives.hpp"
#include "core/scene/view.hpp"

namespace waymark::scene {

struct SceneInput {
  const project::Project* project = nullptr;              // required
  const estimation::ProjectAnalysis* analysis = nullptr;  // null: no ellipses, no failure marks
  std::optional<project::MonteCarloSummary> montecarlo;   // a run (Result::summary) or one recorded in the file
  std::optional<FormationInput> formation;
  std::vector<std::vector<Point>> floorplan;  // outlines of an imported plan, world m (closed or open lines)
  std::optional<Picture> floorplan_picture;   // a raster plan's pixels (imports::floorplan_picture loads them)
  // Line of sight (the editor): the landmark whose visibility region is drawn, the point whose view is.
  std::optional<int> sight_landmark;
  std::optional<Point> sight_point;
  std::shared_ptr<const model::Occluders> occluders;  // the analysis's; null: indexed from the project
};

// What the editor asks to see of line of sight (SceneInput's sight fields, compared to rebuild on change).
struct Sight {
  std::optional<int> landmark;
  std::optional<Point> point;
  std::shared_ptr<const model::Occluders> occluders;
  friend bool operator==(const Sight&, const Sight&) = default;
};

struct BuildOptions {
  int ellipse_every = 10;  // k: the ellipse of every k-th step (and of the last one); 1 = all
  // Level of detail: k grows so that drawn ellipses are at least this far apart on screen (0: off).
  double ellipse_min_spacing_px = 6.0;
  float px = 1.0f;               // multiplies every pixel size (widths, markers, text): print sizes, high DPI
  bool grid_everywhere = false;  // grid over the whole viewport (the editor) or only over the content (prints)
  // Boxes (view px: x0, y0, x1, y1) that labels keep clear of: what a sink draws over the view, such as a
  // sheet's north arrow and axis titles.
  std::vector<Eigen::Vector4d> reserved;
  // The box a text covers as the sink sets it (a sheet's font metrics); empty: estimated_text_box.
  std::function<Eigen::Vector4d(const Text&, const View&)> text_box;
};

// A SceneInput with everything the project file itself holds; the caller adds analysis and formation.
SceneInput input_from_project(const project::Project& p, const estimation::ProjectAnalysis* analysis);

}  // namespace waymark::scene
