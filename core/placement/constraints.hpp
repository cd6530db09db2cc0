#pragma once
// Where a landmark may be mounted: inside the hall and the allowed area, outside forbidden zones,
// at least min_spacing from every other landmark; with mounting surfaces, only at their candidate points.
#include <algorithm>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/estimation/point_grid.hpp"
#include "core/model/occluders.hpp"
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
  // The zones whose box meets each cell of a grid over the hall (row-major, `forbidden_cell` m square, from the
  // hall's corner), so that a test reads only the zones near it; empty: every zone is tested.
  std::vector<std::vector<int>> forbidden_cells;
  int forbidden_columns = 0;
  double forbidden_cell = 1.0;
  // With a linearization radius: no landmark within it of any desired state, where the real robot would pass
  // it close enough to break its filter whether or not the plan counts it there (docs/model.md).
  estimation::PointGrid path;  // the desired positions of every route, radius the clearance
  double path_clearance = 0.0;
  // The floor plan's racks, columns and occupied cells: no landmark stands in them (issue 33 point 8).
  std::shared_ptr<const model::Occluders> occupied;

  // Mounting surfaces (docs/model.md, Line of sight): when `surface` is not empty, a landmark goes only at
  // one of these points, in a grid whose radius is the field of view.
  std::vector<Eigen::Vector2d> surface;
  estimation::PointGrid surface_grid;
  std::vector<std::string> surface_layers;  // the layers they lie along

  static Constraints of(const project::Project& p);
  // forbidden_boxes and forbidden_cells from `forbidden` and `bounds`.
  void index_forbidden();
  // The project's surface candidates for routes through `states`, seen from `reach` at most; `occluders`
  // (may be null): the analysis's, so that no candidate falls inside a footprint.
  void add_surfaces(const project::Project& p, std::span<const Eigen::Vector2d> states, double reach,
                    const model::Occluders* occluders);
  bool on_surfaces() const { return !surface.empty(); }
  // Admissible places to try within r of c: a square grid of side h, or on surfaces one point per h-cell.
  std::vector<Eigen::Vector2d> spots(const Eigen::Vector2d& c, double r, double h,
                                     std::span<const Eigen::Vector2d> others) const;
  // On surfaces: admissible points within h of `l` (l excluded), at most `most`, spread along the surface.
  std::vector<Eigen::Vector2d> surface_near(const Eigen::Vector2d& l, double h, std::span<const Eigen::Vector2d> others,
                                            int most) const;
  // Position alone (hall, allowed area, forbidden zones, occupied material, the path's clearance).
  bool mountable(const Eigen::Vector2d& l) const;
  // Whether l is inside a forbidden zone.
  bool in_forbidden(const Eigen::Vector2d& l) const;
  // The cell of forbidden_cells holding x (a column) or y (a row), clamped to the grid.
  int forbidden_column(double x) const;
  int forbidden_row(double y) const;
  // Why `l` is not mountable, with the project's JSON pointer where one applies ("inside forbidden zone 2
  // (/mounting/forbidden/1)"); empty when it is.
  std::string why_not(const Eigen::Vector2d& l) const;
  // The distance admissible keeps between two landmarks: min_spacing, and never 0 (two landmarks at one spot are
  // one landmark).
  double spacing() const { return std::max(min_spacing, 1e-3); }
  // Position and spacing to the landmarks already there.
  bool admissible(const Eigen::Vector2d& l, std::span<const Eigen::Vector2d> others) const;
  // The landmarks of `others` that can be too near a point within r of c: the only ones admissible needs there
  // (a search of many points tests the set once).
  std::vector<Eigen::Vector2d> spacing_neighbours(const Eigen::Vector2d& c, double r,
                                                  std::span<const Eigen::Vector2d> others) const;
};

// What placement will do that the user may not expect from the project: a surface-mounted profile (reflectors)
// with no surface to mount on places at free spots, on the routes themselves included.
std::vector<std::string> mounting_warnings(const project::Project& p);

// The markers an extension (place --extend, the editor's Keep and add and Repair here) keeps although they break a
// mounting constraint, one warning each ("/landmarks/I: kept marker ID at (x, y) is WHY; ..."), and the line that
// counts them (empty when none does): the same words in both front ends.
struct KeptMarkerWarnings {
  std::vector<std::string> each;
  std::string summary;
};
KeptMarkerWarnings kept_marker_warnings(const project::Project& p);

}  // namespace waymark::placement
