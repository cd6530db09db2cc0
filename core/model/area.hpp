#pragma once
// Free-navigation areas (docs/model.md, Free navigation): floors where the robot may drive any path, and
// the lane lattice that stands for those paths. The drivable part of an area is its outline less its holes,
// less the solid footprints of the floor plan (racks, columns), less everything within the robot's radius
// of an edge (the outline's, a hole's, a wall's or a footprint's).
#include <optional>
#include <string>
#include <vector>

#include "core/model/geometry.hpp"
#include "core/model/occluders.hpp"

namespace waymark::model {

struct Area {
  std::string name;
  Polygon outline;
  std::vector<Polygon> holes;
  std::optional<double> d_max;  // m; the project's when empty
  std::optional<double> speed;  // m/s; the profile's cruise speed when empty
  double lane_spacing = 1.0;    // m between parallel lanes
  int headings = 8;             // lane directions, evenly over 360 degrees (8: every 45 degrees, both senses)
  bool operator==(const Area&) const = default;
};

inline constexpr double min_lane_spacing = 0.1, max_lane_spacing = 20.0;  // m
inline constexpr int max_headings = 72;                                   // every 5 degrees
// A drivable piece shorter than this is no lane (a corner's sliver between two racks).
inline constexpr double min_lane_length = 0.5;  // m

// What the robot cannot drive through or near: the floor plan's occluding outlines.
struct Obstacles {
  std::vector<std::pair<Point, Point>> edges;  // every edge: walls, footprints
  // Footprints whose inside is not drivable, by plan layer: a point is in the material where an odd
  // number of one layer's footprints hold it (a ROS map's boundary with rooms inside).
  std::vector<std::vector<Polygon>> solids;
};
Obstacles obstacles_of(const std::vector<Occluder>& occluders);

// One lane: a maximal drivable piece of a lattice line, driven from `a` to `b`.
struct Lane {
  int heading_index = 0;  // j: heading 360 j / headings degrees
  double heading_deg = 0.0;
  int k = 0;  // the line n . p = k * lane_spacing, n = (-sin H, cos H)
  Point a = Point::Zero(), b = Point::Zero();
  double length() const { return (b - a).norm(); }
};

// The lane lattice of `area` (docs/model.md, Free navigation, The lane lattice): for each heading H, the
// lines n . p = k * lane_spacing through the site's origin, cut to the drivable part, each piece of at
// least min_lane_length a lane from its lower to its higher d . p (d = (cos H, sin H)). Ordered by
// heading, then k, then along the line.
std::vector<Lane> lane_lattice(const Area& area, const Obstacles& obstacles, double radius);

// A robot turns from one lattice line to another only at a crossing of two turn lines: the lines whose k is a
// multiple of turn_line_every (docs/model.md, Free navigation, Turns), so that turn lines are about turn_spacing
// apart with up to 8 headings, and that times headings / 8 with more.
inline constexpr double turn_spacing = 3.0;  // m
int turn_line_every(const Area& area);
// A turn piece's legs are at least this long: a crossing nearer a lane's end has no turn there.
inline constexpr double min_turn_leg = 0.05;  // m

// A turn at a crossing c of two turn lanes: from a, the cut before c on the lane it leaves, through c to b,
// the cut after c on the lane it takes.
struct LaneTurn {
  int from_heading = 0, to_heading = 0;  // heading indices
  double from_deg = 0.0, to_deg = 0.0;
  Point a = Point::Zero(), c = Point::Zero(), b = Point::Zero();
};

// The lattice with its turns: every lane of a turn line is cut at the midpoints between its crossings with
// the other turn lines, so that each piece holds one crossing; every turn runs from the cut before its
// crossing to the cut after it. Pieces in lattice order; turns by the lane they leave, then along it, then
// by the lane they take.
struct Lattice {
  std::vector<Lane> lanes;
  std::vector<LaneTurn> turns;
};
Lattice lattice_with_turns(const Area& area, const Obstacles& obstacles, double radius);

// Whether p lies in the drivable part (docs/model.md): inside the outline, outside every hole and solid,
// and at least `radius` from every edge.
bool drivable(const Area& area, const Obstacles& obstacles, double radius, const Point& p);

}  // namespace waymark::model
