#pragma once
// The coverage map of a free-navigation area (docs/model.md, Free navigation, Coverage): square cells of the
// area's lane spacing over its outline's box, each with the worst guarantee ratio over the lane steps that
// fall in it, and marked blind where some such step has fewer than min_visible landmarks in view.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/estimation/analysis.hpp"

namespace waymark::estimation {

struct CoverageMap {
  std::string area;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // the lower left corner of cell (0, 0)
  double cell = 1.0;                                 // m
  int nx = 0, ny = 0;
  // Per cell (row-major from the lower left): the largest bound / d_max of its lane steps (the lane's a_t,
  // or where the filter leaves the entry covariance the bound that says so); NaN: no lane step in it.
  std::vector<float> worst;
  std::vector<unsigned char> blind;  // 1: a step with fewer than min_visible landmarks in view
  float at(int ix, int iy) const { return worst[static_cast<size_t>(iy) * nx + ix]; }
  bool blind_at(int ix, int iy) const { return blind[static_cast<size_t>(iy) * nx + ix] != 0; }
  Eigen::Vector2d corner(int ix, int iy) const { return origin + cell * Eigen::Vector2d(ix, iy); }
  int covered() const;  // cells with a lane step
  int failing() const;  // of them, those with a ratio above 1 or blind
};

// One map per project area, from an analysis of the project (its lanes).
std::vector<CoverageMap> coverage_maps(const project::Project& p, const ProjectAnalysis& a);

}  // namespace waymark::estimation
