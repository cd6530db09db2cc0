#pragma once
// Placement that the real loop confirms (docs/model.md, Linearization radius): 000's Algorithm 1, then a
// short pilot of the real non-linear loop on that plan measures the distance below which the EKF's updates
// break the filter, and where there is one the plan is made again with landmarks kept at least that far from
// every point of the deviation ellipse. The editor's auto-place, `place` and the repair loop all place
// through here.
#include <cstdint>
#include <optional>
#include <string>

#include "core/montecarlo/linearization_radius.hpp"
#include "core/placement/placement.hpp"

namespace waymark::jobs {

struct PlaceOptions {
  placement::Options placement;
  // nullopt: measure it in a pilot of the real loop; a value: use it as it is (0: 000's plain rule).
  std::optional<double> linearization_radius;
  std::uint64_t pilot_seed = 1;
};

// How the plan's linearization radius came about, for the front ends to say.
struct RadiusReport {
  double radius = 0.0;  // the one the plan was made with
  bool applies = true;  // false: no landmark row is undefined straight overhead (camera, slant range)
  bool given = false;   // the caller gave the radius (no pilot ran)
  std::optional<montecarlo::LinearizationRadius> pilot;  // what the pilot measured, when it ran
  std::string note;                                      // why the radius plan was not taken, when it was not
  int plain_landmarks = 0;                               // the first plan's size, before the radius
  double plain_seconds = 0.0;                            // the first plan's time
};

struct PlacedPlan {
  placement::Result result;  // the plan (the second one where the pilot found a radius)
  RadiusReport radius;
};

// Throws base::Cancelled, waymark::Error.
PlacedPlan place(const project::Project& p, const PlaceOptions& options);

}  // namespace waymark::jobs
