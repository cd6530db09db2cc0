#pragma once
// Where a landmark may be mounted: inside the hall and the allowed area, outside forbidden zones,
// at least min_spacing from every other landmark.
#include <span>
#include <vector>

#include "core/estimation/point_grid.hpp"
#include "core/project/project.hpp"

namespace waymark::placement {

struct Constraints {
  Eigen::Vector4d bounds{0, 0, 15, 15};
  std::vector<model::Polygon> allowed;  // empty: the whole hall
  std::vector<model::Polygon> forbidden;
  double min_spacing = 0.0;
  // Bounding boxes (x0, y0, x1, y1) of `forbidden`, so most zones are passed by four comparisons: a
  // distribution centre has hundreds of lights and sprinklers.
  std::vector<Eigen::Vector4d> forbidden_boxes;
  // With a linearization radius: no landmark within it of any desired state, where the real robot would pass
  // it close enough to break its filter whether or not the plan counts it there (docs/model.md).
  estimation::PointGrid path;  // the desired positions of every route, radius the clearance
  double path_clearance = 0.0;

  static Constraints of(const project::Project& p);
  // Position alone (hall, allowed area, forbidden zones, the path's clearance).
  bool mountable(const Eigen::Vector2d& l) const;
  // Position and spacing to the landmarks already there.
  bool admissible(const Eigen::Vector2d& l, std::span<const Eigen::Vector2d> others) const;
};

}  // namespace waymark::placement
