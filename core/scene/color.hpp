#pragma once
// Colours of the scene: 8-bit RGBA, so every sink (GL, cairo, DXF) reads the same numbers.
#include <algorithm>
#include <cstdint>

namespace waymark::scene {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Color&, const Color&) = default;
};

constexpr Color rgb(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255) { return {r, g, b, a}; }
constexpr Color with_alpha(Color c, std::uint8_t a) { return {c.r, c.g, c.b, a}; }

// Colour of a ratio a_t / d_max: green well inside the guarantee, through yellow to orange at 1, and a
// distinct red beyond 1 (the guarantee fails there). Piecewise linear so a legend can show the stops.
Color ratio_color(double ratio);

// The i-th colour of a palette for trajectories (distinct from the ratio colours and the landmarks).
Color trajectory_color(int i);

}  // namespace waymark::scene
