#pragma once
// What is selected on the canvas: a kind and indices into the project's lists. Plain data, no ImGui.
namespace waymark::document {

struct Selection {
  enum class Kind {
    none,
    trajectory,
    waypoint,
    landmark,
    region,
    region_vertex,
    allowed,
    allowed_vertex,
    forbidden,
    forbidden_vertex,
    robot,
    area,  // a free-navigation area (its outline)
    area_vertex
  };
  Kind kind = Kind::none;
  int index = -1;  // trajectory, landmark, region, polygon or robot
  int sub = -1;    // waypoint or vertex within it

  bool empty() const { return kind == Kind::none; }
  static Selection of(Kind k, int i, int s = -1) { return {k, i, s}; }
  friend bool operator==(const Selection&, const Selection&) = default;
};

}  // namespace waymark::document
