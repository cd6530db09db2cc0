#pragma once
// Line of sight from the deviation ellipse (docs/model.md, Line of sight): a landmark counts at t only if
// its sight line is unblocked from EVERY point of the c-ellipse E of S_t^pos around x*_t^pos. For one edge of
// height h_o, the sight lines run below h_o over a range [s1, s2] of the fraction s of the way to the landmark
// l, and the part of them below h_o projects exactly onto conv(E_s1 u E_s2), E_s = (1 - s) E + s l. The
// landmark is blocked iff an edge meets that hull, a crossing within 1 mm of l excepted. The test is exact:
// in the frame where E is the unit disc, E_s is the disc of radius 1 - s about s l, and the hull of two
// discs is the two discs and the quadrilateral of their outer tangent points.
#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "core/model/occluders.hpp"

namespace waymark::estimation {

// The range of s in [0, 1] over which the sight line from height h_s to a landmark at l_z runs below h_o;
// empty where it passes above.
std::optional<std::pair<double, double>> below_range(double h_s, double l_z, double h_o);

class SightTest {
 public:
  // One step: the c-ellipse of S_pos around `centre`, the sensor at h_s. `occluders` must outlive the test.
  SightTest(const model::Occluders& occluders, const Eigen::Matrix2d& S_pos, const Eigen::Vector2d& centre, double c,
            double h_s);
  // Whether some point of the ellipse sees the landmark at (l, l_z) through an occluder.
  bool blocked(const Eigen::Vector2d& l, double l_z) const;

 private:
  Eigen::Vector2d to_disc(const Eigen::Vector2d& x) const { return T_ * (x - centre_); }
  const model::Occluders& occ_;
  Eigen::Vector2d centre_;
  double h_s_;
  Eigen::Matrix2d T_;                               // world -> the frame where E is the unit disc about the origin
  double major_ = 0.0;                              // E's major semi-axis: the sight lines' corridor
  mutable std::optional<std::vector<int>> inside_;  // the footprints that contain the centre
};

// The clearance of one sight line, from which the test above follows for most ellipses without looking at
// an edge (docs/model.md, Line of sight, "Clearances"). Negative: the line from `centre` (the sensor at h_s)
// to the landmark at (l, l_z) crosses an edge below that edge's height, so the test is blocked for every
// ellipse around `centre` (the line's point at s lies in E_s). Otherwise the largest radius r, at most `cap`,
// for which no edge meets the hull that the disc D(centre, r) gives, to within 1% below it: E lies in the disc of its major
// semi-axis rho, so E's hull lies in that disc's, and an ellipse with rho below the clearance sees the landmark.
double sight_clearance(const model::Occluders& occluders, const Eigen::Vector2d& centre, double h_s,
                       const Eigen::Vector2d& l, double l_z, double cap);
// A clearance kept as a float, rounded down: never more than it is.
float clearance_as_float(double clearance);

// Exact: whether the segment a -> b meets conv(D(c1, r1) u D(c2, r2)).
bool segment_meets_disc_hull(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c1, double r1,
                             const Eigen::Vector2d& c2, double r2);

}  // namespace waymark::estimation
