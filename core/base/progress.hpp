#pragma once
// Progress of a long computation. It goes to a callback that must not touch UI state (the editor hands
// results over to its UI thread itself).
#include <functional>
#include <string>

namespace waymark::base {

struct Progress {
  std::string stage;      // "placing", "pruning", "validating", ...
  double fraction = 0.0;  // 0..1 when known, negative when not
  std::string detail;     // one line for a status bar
  // A job that times itself (placement: jobs::PlaceClock) sets `timed` and gives the seconds left of the whole job,
  // negative while it cannot tell yet; for the others a front end times the stage (base::StageClock).
  bool timed = false;
  double left_s = -1.0;
};

using ProgressFn = std::function<void(const Progress&)>;

}  // namespace waymark::base
