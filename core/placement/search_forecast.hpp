#pragma once
// How long pruning's local search has left, for the placement's time left (jobs::PlaceClock), from what it has
// measured: its full analyses (the usefulness order of each round, the check from scratch at the end), timed at
// the first; its candidates' trials, a removal made possible by a move, timed one by one. Those that find a move
// cost more (a whole check): the first round's candidates are taken at the mean of all, a later round's, which
// retries only landmarks near the moves, at a failed trial's cost, and as many as the first round's moves reach
// (three landmarks change with each) where the round's own count is not known yet.
// Internal to core/placement.
#include <algorithm>

namespace waymark::placement {

class SearchForecast {
 public:
  // A full analysis (a reset or a usefulness count) of `landmarks` took `s` seconds.
  void analysis(double s, int landmarks) {
    per_landmark_analysis_ = s / std::max(landmarks, 1);
    analysis_known_ = true;
  }
  // A candidate's trial took `s` seconds and found a move (a removal made possible) or not.
  void candidate(double s, bool moved) {
    (moved ? moved_s_ : failed_s_) += s;
    ++(moved ? moved_ : failed_);
  }
  // Seconds left of a local search on `landmarks` placed: `first_left` candidates of its first round still to try,
  // `later_left` of its later rounds (negative: as many as the moves say), `analyses_left` full analyses. Negative
  // while no candidate is timed.
  double left(int landmarks, int first_left, int later_left, int analyses_left) const;

 private:
  double per_landmark_analysis_ = 0.0;
  bool analysis_known_ = false;
  double moved_s_ = 0.0, failed_s_ = 0.0;
  int moved_ = 0, failed_ = 0;
};

}  // namespace waymark::placement
