#pragma once
// The edits the tools make, as plain functions on a project (no ImGui): the canvas calls them inside
// Document::edit, and the tests call them directly.
#include <Eigen/Core>
#include <string>

#include "core/formation/formation_json.hpp"
#include "core/project/project.hpp"
#include "ui/document/selection.hpp"

namespace waymark::document {

using Point = Eigen::Vector2d;

// The preset of the region tool: a pick and place zone (000's T5) asks 0.2 m.
inline constexpr double pick_and_place_d_max = 0.2;

// Trajectories.
int add_trajectory(project::Project& p, const Point& first);  // returns its index; name "path N"
void add_waypoint(project::Project& p, int trajectory, const Point& at);
void insert_waypoint(project::Project& p, int trajectory, int after_index, const Point& at);
void move_waypoint(project::Project& p, int trajectory, int waypoint, const Point& to);
void delete_waypoint(project::Project& p, int trajectory, int waypoint);  // a path left with < 2 goes
// The segment (index of its first waypoint) nearest to `at` within `tolerance`, or -1.
int nearest_segment(const model::TrajectorySpec& t, const Point& at, double tolerance);

// Landmarks; ids stay unique ("L<n>", the next free number).
std::string next_landmark_id(const project::Project& p);
int add_landmark(project::Project& p, const Point& at, bool fixed = false);
void move_landmark(project::Project& p, int landmark, const Point& to);

// Regions with their own d_max; a rectangle given by two corners in any order.
int add_rect_region(project::Project& p, const Point& a, const Point& b, double d_max);
int add_polygon_region(project::Project& p, const model::Polygon& poly, double d_max);
// A free-navigation area of that outline with the defaults (docs/model.md, Free navigation), named
// "area N" with a number no other area has; returns its index.
int add_area(project::Project& p, const model::Polygon& outline);
model::Polygon* polygon_of(project::Project& p, Selection::Kind kind, int index);  // region/allowed/forbidden
const model::Polygon* polygon_of(const project::Project& p, Selection::Kind kind, int index);
void move_vertex(project::Project& p, Selection::Kind kind, int index, int vertex, const Point& to);
void translate_polygon(project::Project& p, Selection::Kind kind, int index, const Point& delta);

// Auto-place's result applied to a project the user kept editing while it ran: a three-way merge per
// landmark id of `base` (what the placement started from), `placed` (its result) and `current`. The user's
// edits win: a landmark the user moved, relabelled or deleted stays so; one the user added stays; the
// placement's additions come in (renamed if the user took the id meanwhile), and its moves and removals
// apply to landmarks the user left alone. Returns how many of the user's landmark edits were kept.
int rebase_placement(std::vector<project::Landmark>& current, const std::vector<project::Landmark>& base,
                     const std::vector<project::Landmark>& placed);

// Deletes what `s` names; returns false when it names nothing deletable.
bool delete_selected(project::Project& p, const Selection& s);

// Moves robot i towards `to` but no closer than d_min to any other robot (003 V): the point is pushed
// out of every violated disc, a few rounds, so a drag slides along the others.
Point enforce_d_min(const formation::Team& team, int robot, Point to);
void move_robot(project::Project& p, int robot, const Point& to);
// Edits the RPMG as a free graph (the preset's edges become explicit first).
void toggle_edge(project::Project& p, int i, int j);
void toggle_absolute_sensor(project::Project& p, int robot, double sigma_alpha = 0.2);

// Snaps to the grid of `step` metres (step <= 0: unchanged).
Point snap(const Point& p, double step);

}  // namespace waymark::document
