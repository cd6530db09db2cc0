#pragma once
// A site change for the re-planning tests: a new 53 m aisle loop in the 60 m x 40 m warehouse example,
// across the bottom of blocks 3-6 where no marker sees all of it.
#include <utility>

#include "core/model/trajectory.hpp"

namespace waymark::test_support {

inline model::TrajectorySpec new_aisle() {
  model::TrajectorySpec aisle;
  aisle.name = "new aisle";
  aisle.closed = true;
  for (const auto& [x, y] : {std::pair{20.0, 8.0}, {44.0, 8.0}, {44.0, 10.5}, {20.0, 10.5}})
    aisle.waypoints.push_back({model::Point(x, y), 0.0});
  return aisle;
}

}  // namespace waymark::test_support
