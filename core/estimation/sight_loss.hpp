#pragma once
// What a plan made without line of sight loses in the building: analysed as if walls and racks were glass,
// how often it counts a landmark that an occluder hides (docs/model.md, Line of sight).
#include <vector>

#include "core/estimation/analysis.hpp"

namespace waymark::estimation {

struct SightLoss {
  long steps = 0;            // steps of every route (t >= 1)
  long steps_hidden = 0;     // of them, those that count at least one hidden landmark
  long counted = 0;          // (step, landmark) pairs counted
  long counted_hidden = 0;   // of them, those the exact hull rule rejects
  int landmarks_hidden = 0;  // landmarks counted somewhere through an occluder
};

// The project analysed with its occluders ignored (`glass`, returned for the summary), and each counted
// landmark tested with the hull rule against the occluders at that step's S_t.
SightLoss sight_loss(const project::Project& p, ProjectAnalysis* glass = nullptr);

// The project as if nothing blocked the view: its floor-plan layers occlude nothing.
project::Project without_occluders(project::Project p);

}  // namespace waymark::estimation
