#pragma once
// A scene: layers of primitives in drawing order. Every sink (the GL renderer, cairo, dxflib) draws
// exactly this, so the editor canvas, the PNG, the printed plan and the DXF agree.
#include <Eigen/Core>
#include <vector>

#include "core/scene/color.hpp"
#include "core/scene/layers.hpp"
#include "core/scene/primitives.hpp"

namespace waymark::scene {

struct Layer {
  LayerId id = LayerId::floorplan;
  std::vector<Item> items;
};

struct Scene {
  Color background = rgb(255, 255, 255);
  std::vector<Layer> layers;                          // drawn first to last
  Eigen::Vector4d content = Eigen::Vector4d::Zero();  // world x0, y0, x1, y1 of the drawn content
  int labels_left_out = 0;  // labels the placer left out where they would overlap (label_placer.hpp)

  const Layer* find(LayerId id) const {
    for (const auto& l : layers)
      if (l.id == id) return &l;
    return nullptr;
  }
  size_t item_count() const {
    size_t n = 0;
    for (const auto& l : layers) n += l.items.size();
    return n;
  }
};

}  // namespace waymark::scene
