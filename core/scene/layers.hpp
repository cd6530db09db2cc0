#pragma once
// The layers of a scene, drawn in this order, and the choice of which to show.
#include <array>
#include <string>
#include <string_view>

namespace waymark::scene {

enum class LayerId {
  floorplan,     // the hall outline and the imported floor plan
  grid,          // metric grid with its labels
  regions,       // shaded regions labelled with their d_max
  coverage,      // free-navigation areas: outline and coverage map (worst a/d_max per cell, blind cells)
  lanes,         // the areas' lane lattice (on request)
  fov,           // field-of-view circles around the landmarks (on request)
  ellipses,      // p_min covariance ellipses every k-th step, coloured by a_t / d_max
  trajectories,  // desired paths with direction arrows
  failures,      // the steps where a_t > d_max
  landmarks,     // triangles with ids
  formation,     // robots, RPMG edges, P_inf ellipses
  // The names of zones, areas, routes and failures, moved here once placed, so that no route or marker drawn
  // after their own layer crosses them. Not chosen by itself: it holds what the chosen layers label.
  labels,
  scale_bar,
  legend,
  title,
};

inline constexpr int layer_count = static_cast<int>(LayerId::title) + 1;

std::string_view layer_name(LayerId id);

// A set of layers. The default shows everything but the field-of-view circles and the lanes.
class LayerSet {
 public:
  static LayerSet all();
  static LayerSet none() { return {}; }
  static LayerSet defaults();

  bool has(LayerId id) const { return on_[static_cast<int>(id)]; }
  LayerSet& set(LayerId id, bool on = true) {
    on_[static_cast<int>(id)] = on;
    return *this;
  }
  friend bool operator==(const LayerSet&, const LayerSet&) = default;

 private:
  std::array<bool, layer_count> on_{};
};

// Parses a comma list of layer names. Plain names replace the default set; "+name" and "-name" change
// the default set; "all", "none" and "default" are sets ("all,-grid"). "grid" also covers the scale bar.
// Throws waymark::Error naming an unknown layer and listing the known ones.
LayerSet parse_layers(std::string_view list);

}  // namespace waymark::scene
