#pragma once
// The a-priori analysis of a whole project: per trajectory its desired states, the covariances,
// a_t against d_max and where the guarantee first fails.
#include <string>
#include <vector>

#include "core/estimation/apriori.hpp"
#include "core/estimation/entry_covariance.hpp"
#include "core/project/project.hpp"

namespace waymark::estimation {

struct TrajectoryAnalysis {
  model::Trajectory trajectory;
  Linearization lin;
  AprioriResult apriori;  // with visible landmark indices recorded
  int worst_t = 0;        // the step of the largest a_t / d_max
  double worst_ratio = 0.0;
  // Why the route could not be analysed ("/trajectories/2: needs at least two waypoints"); empty: it was.
  // The editor analyses the other routes around such a one; it neither holds nor fails anywhere.
  std::string broken;
  // Where the desired path crosses a wall, rack or occupied cell of the floor plan (at most
  // max_route_crossings): the robot cannot drive there, whatever the guarantee says.
  std::vector<model::Crossing> crossings;
  bool guarantee_holds() const { return broken.empty() && apriori.t_max == trajectory.T(); }
  int first_failure() const { return broken.empty() && !guarantee_holds() ? apriori.t_max + 1 : -1; }
  // Whether the guarantee holds at step t (a_t against d_max, and the landmarks in view against min_visible;
  // on a lane also the filter covariance against the entry covariance).
  bool holds_at(int t) const;
  double carry_at(int t) const;  // a lane's entry_carry at t; 0 for a drawn route
  // Why it fails at t: "a 0.61 m > d_max 0.50 m" or "2 landmarks in view < min_visible 3".
  std::string failure_reason(int t) const;
};

struct ProjectAnalysis {
  // The drawn routes in the project's order, then the areas' lanes (lin.area >= 0) area by area.
  std::vector<TrajectoryAnalysis> trajectories;
  std::vector<AreaEntry> areas;  // one per project area: its entry covariance
  bool guarantee_holds() const;
};

// The desired trajectories and their linearizations (no landmarks needed): the drawn routes, then every
// area's lanes and turns, each from its area's entry covariance.
// The occluders of the project's floor plan (its layers that occlude), indexed once; null when none.
std::shared_ptr<const model::Occluders> project_occluders(const project::Project& p);

inline constexpr size_t max_route_crossings = 100;  // a route through a whole rack row says enough by then

// Where `tr` crosses an edge of `occ` (may be null), step by step, at most max_route_crossings.
std::vector<model::Crossing> route_crossings(const model::Trajectory& tr, const model::Occluders* occ);
// How many crossings a route_crossings list holds, in words: "1 crossing", "3 crossings", "at least 100
// crossings" (a list cut short at max_route_crossings).
std::string crossing_count(size_t n);

// The name of the plan layer an occluder of project_occluders(p) comes from.
std::string occluder_layer(const project::Project& p, const model::Occluders& occ, int occluder);

// A route that crosses a wall, a rack or an occupied cell of the floor plan: one line per route, naming it,
// the layer and the first place. Where the robot stands inside a footprint the analysis treats it as absent
// (docs/model.md, Line of sight).
std::vector<std::string> route_occluder_warnings(const project::Project& p);

std::vector<Linearization> linearize_project(const project::Project& p,
                                             std::vector<model::Trajectory>* trajectories = nullptr);

ProjectAnalysis analyze(const project::Project& p);

// The analysis of `p` from `previous`, the analysis of `before`, recomputing only what p's changes can
// reach: a trajectory whose inputs are unchanged keeps its desired states and linearization, and its
// recursion is rerun only when a landmark that was added, removed or moved lies within the field of
// view of one of its steps. Equal to analyze(p).
ProjectAnalysis analyze(const project::Project& p, const project::Project& before, const ProjectAnalysis& previous);

}  // namespace waymark::estimation
