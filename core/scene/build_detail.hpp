#pragma once
// Internal to the scene builder: one function per layer, sharing the context below.
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/scene/build.hpp"

namespace waymark::scene::detail {

struct Ctx {
  const SceneInput& in;
  const View& view;
  const LayerSet& layers;
  const BuildOptions& o;
  float px;                 // pixel-size multiplier
  double c;                 // c(p_min)
  Eigen::Vector4d content;  // content_bounds(in)
};

// Colours used by more than one layer (the legend repeats them).
inline constexpr Color ink = rgb(30, 30, 30);
inline constexpr Color landmark_color = rgb(20, 20, 20);
inline constexpr Color fixed_landmark_color = rgb(120, 120, 120);
inline constexpr Color region_color = rgb(230, 140, 20);
inline constexpr Color forbidden_color = rgb(120, 120, 120);
inline constexpr Color failure_color = rgb(215, 25, 28);
inline constexpr Color fov_color = rgb(60, 90, 200);
inline constexpr Color robot_color = rgb(118, 42, 131);
inline constexpr Color absolute_robot_color = rgb(0, 128, 128);

// The paths the scene draws: the analysis's desired states, or generated from the waypoints.
std::vector<std::vector<Eigen::Vector3d>> desired_paths(const SceneInput& in);
std::vector<std::string> trajectory_names(const SceneInput& in);

// A label at a world point.
Text label(Point at, std::string s, float size, Color color, Anchor anchor);
// A filled polygon with its triangles (for the sinks that fill only triangles).
Polygon shaded(const std::vector<Point>& pts, Color fill, Stroke outline);

void build_floorplan(const Ctx& c, Layer& out);
void build_regions(const Ctx& c, Layer& out);
void build_coverage(const Ctx& c, Layer& out);
void build_lanes(const Ctx& c, Layer& out);
void build_fov(const Ctx& c, Layer& out);
void build_ellipses(const Ctx& c, Layer& out);
void build_trajectories(const Ctx& c, const std::vector<std::vector<Eigen::Vector3d>>& paths, Layer& out);
void build_failures(const Ctx& c, Layer& out);
void build_landmarks(const Ctx& c, Layer& out);
// The selected landmark's visibility region with its shadows, and what a clicked point sees.
void build_sight(const Ctx& c, Layer& out);
void build_formation(const Ctx& c, Layer& out);
void build_grid(const Ctx& c, Layer& out);
void build_scale_bar(const Ctx& c, Layer& out);
// a_t / d_max beyond which the ellipses are not drawn (the failing stretch is).
inline constexpr double ellipse_cap_ratio = 3.0;
// How many times the P_inf ellipses are drawn enlarged: 1, or the round factor (2, 5, 10, 20, ...) that
// makes the largest a quarter of d_min (else of the robots' spacing), so that a drag shows; the legend
// states it.
double formation_exaggeration(const FormationInput& f);
// The title block and the legend share one panel; `out_title` and `out_legend` may be the same layer.
void build_panel(const Ctx& c, Layer* out_title, Layer* out_legend);

// Appends a primitive, constructing the variant in place (GCC 12 warns falsely about moved-from variants).
template <class T>
void put(std::vector<Item>& items, T&& x) {
  items.emplace_back(std::in_place_type<std::decay_t<T>>, std::forward<T>(x));
}

// Rough text width for layout (DejaVu Sans and ImGui's font both average ~0.56 em per character).
inline double text_width(const std::string& s, double size) { return 0.56 * size * static_cast<double>(s.size()); }
// A round step (1, 2, 5 x 10^k) not below `at_least`.
double nice_step(double at_least);
std::string format(const char* fmt, double v);

}  // namespace waymark::scene::detail
