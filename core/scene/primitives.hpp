#pragma once
// What a picture shows, as plain primitives. Positions are in world metres (x right, y up) unless a
// primitive says Space::screen (pixels from the viewport's top-left corner, y down: legends, title,
// scale bar). Widths and marker and text sizes are always in pixels, so lines stay crisp at any zoom.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "core/scene/color.hpp"

namespace waymark::scene {

using Point = Eigen::Vector2d;

enum class Space { world, screen };

// "No fill" and "no outline" are a fully transparent colour (alpha 0): plain values, no optionals.
inline constexpr Color none{0, 0, 0, 0};
constexpr bool visible(Color c) { return c.a != 0; }

struct Stroke {
  Color color = none;
  float width = 1.0f;  // px
};

struct Polyline {
  std::vector<Point> points;
  bool closed = false;
  Stroke stroke;
  Space space = Space::world;
};

// A simple polygon (convex or not). `triangles` indexes `points` (ear clipping, filled by the builder) for
// sinks that can only fill triangles; sinks with a path filler ignore it.
struct Polygon {
  std::vector<Point> points;
  std::vector<std::array<int, 3>> triangles;
  Color fill = none;
  Stroke outline;
  Space space = Space::world;
};

// An ellipse in world metres: semi-axes along `angle` (rad, counter-clockwise from +x) and across it.
struct Ellipse {
  Point centre = Point::Zero();
  double semi_major = 0.0, semi_minor = 0.0;
  double angle = 0.0;
  Color fill = none;
  Stroke outline;
};

// A circle: radius in metres (Space::world) or pixels (Space::screen).
struct Circle {
  Point centre = Point::Zero();
  double radius = 0.0;
  Color fill = none;
  Stroke outline;
  Space space = Space::world;
};

// tag: a printed marker seen from above, a square with a point on its top edge (the edge above the image).
enum class MarkerShape { triangle, circle, square, diamond, cross, arrow, tag };

// A symbol of a fixed pixel size centred on `position`. `angle` turns arrows (their point) and tags (their
// top edge), rad, world counter-clockwise from +x; the other shapes ignore it.
struct Marker {
  Point position = Point::Zero();
  MarkerShape shape = MarkerShape::circle;
  float size = 8.0f;  // px, the symbol's extent
  double angle = 0.0;
  Color fill = none;
  Stroke outline;
  Space space = Space::world;
};

enum class Anchor { top_left, top, top_right, left, centre, right, bottom_left, bottom, bottom_right };

// Text placed so that its `anchor` point sits at `position` + `offset` (offset in px, x right, y down).
struct Text {
  Point position = Point::Zero();
  std::string text;
  float size = 14.0f;  // px, the line height
  Color color = rgb(0, 0, 0);
  Anchor anchor = Anchor::top_left;
  Eigen::Vector2f offset = Eigen::Vector2f::Zero();
  Color background = none;  // a box behind the text, for labels over busy content
  Space space = Space::world;
  // What the user asked to see (the Sight tool's count and warning): the label placer places it first and never
  // leaves it out, where it fits nowhere it stays where it was put.
  bool keep = false;
};

// Decoded image pixels: RGBA8, row-major, top row first.
struct Pixels {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  int source_width = 0, source_height = 0;  // of the image file, where these pixels average it down
};

// A raster image laid into the world (a scanned or exported floor plan): where its top-left, top-right,
// bottom-right and bottom-left corners land, in world metres. The pixels are shared, not copied, as scenes
// are rebuilt on every view change.
struct Picture {
  std::shared_ptr<const Pixels> pixels;
  std::array<Point, 4> corners;
  float opacity = 1.0f;
};

using Item = std::variant<Polyline, Polygon, Ellipse, Circle, Marker, Text, Picture>;

}  // namespace waymark::scene
