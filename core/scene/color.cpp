#include "core/scene/color.hpp"

#include <array>
#include <cmath>

namespace waymark::scene {

Color ratio_color(double ratio) {
  struct Stop {
    double at;
    Color c;
  };
  // Green (comfortable) -> yellow -> orange (close to the bound) up to 1; beyond 1 a distinct red, so a
  // failing step never looks like one that merely comes close.
  static constexpr std::array<Stop, 4> stops = {
      {{0.0, rgb(26, 152, 80)}, {0.6, rgb(190, 180, 20)}, {0.85, rgb(240, 150, 30)}, {1.0, rgb(225, 95, 20)}}};
  if (ratio > 1.0) return rgb(200, 0, 30);
  if (!(ratio > stops.front().at)) return stops.front().c;  // also NaN
  for (size_t i = 1; i < stops.size(); ++i) {
    if (ratio > stops[i].at) continue;
    const double f = (ratio - stops[i - 1].at) / (stops[i].at - stops[i - 1].at);
    auto mix = [f](std::uint8_t a, std::uint8_t b) {
      return static_cast<std::uint8_t>(std::lround(a + f * (static_cast<double>(b) - a)));
    };
    const Color a = stops[i - 1].c, b = stops[i].c;
    return rgb(mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b));
  }
  return stops.back().c;
}

Color trajectory_color(int i) {
  // Blues and purples: apart from the green-to-red ellipse scale and the landmark colour.
  static constexpr std::array<Color, 5> palette = {
      {rgb(33, 102, 172), rgb(118, 42, 131), rgb(0, 128, 128), rgb(90, 90, 90), rgb(166, 86, 40)}};
  return palette[static_cast<size_t>(i) % palette.size()];
}

}  // namespace waymark::scene
