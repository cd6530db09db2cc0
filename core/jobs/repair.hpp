#pragma once
// The repair loop 000 V-B leaves open: when the Monte Carlo p_MC falls short of p_min, re-run the placement
// with a tightened internal target (a_t <= s * d_max, and optionally a larger internal p_min), keeping the
// landmarks placed so far, validate again, and stop when the verdict is "meets" (of p_MC, or of p_run for
// the run guarantee), at a landmark cap or a round limit.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/jobs/place.hpp"
#include "core/montecarlo/montecarlo.hpp"
#include "core/placement/placement.hpp"

namespace waymark::jobs {

struct RepairRound {
  int round = 0;                 // 0: the plain plan
  int landmarks = 0;             // in the set validated this round (fixed ones included)
  int added = 0;                 // placed this round
  double target_scale = 1.0;     // the internal target a_t <= target_scale * d_max used this round
  double p_min_internal = 0.0;   // the internal p_min used this round
  bool placement_valid = false;  // the placement reached its (tightened) target
  double p_mc = 0.0;             // overall
  montecarlo::Interval interval;
  double p_run = 0.0;  // overall
  montecarlo::Interval p_run_interval;
  montecarlo::Verdict verdict = montecarlo::Verdict::undecided;  // of the validation's guarantee
  double worst_p_mc = 0.0;                                       // of the worst trajectory
  std::string worst_trajectory;
};

struct RepairOptions {
  placement::Options placement;     // round 0's placement; method, threads, cap and cancel are used throughout
  montecarlo::Settings validation;  // every round's Monte Carlo run (same seed each round); its guarantee decides
  bool place_first = true;          // false: round 0 validates the project's landmarks as they are
  // Round 0's placement measures it in a pilot of the real loop (jobs::place) unless it is given; every
  // later round places with the same radius.
  std::optional<double> linearization_radius;
  bool keep_placed = true;     // later rounds keep all landmarks so far and only add (else: re-plan)
  int max_rounds = 6;          // rounds in all, round 0 included
  int max_landmarks = 0;       // stop when a round's set reaches this (0: no cap)
  double scale_factor = 0.85;  // target_scale *= this per repair round
  double miss_factor = 1.0;    // (1 - p_min_internal) *= this per repair round; 1 keeps p_min
  std::function<void(const RepairRound&)> on_round;  // after each round, from the calling thread
  const base::CancelToken* cancel = nullptr;
};

struct RepairResult {
  std::vector<project::Landmark> landmarks;  // the final set; the project's fixed flags as they were
  placement::Result placement;               // the last round's placement (empty when none ran)
  montecarlo::Result validation;             // the last round's Monte Carlo result
  std::vector<RepairRound> rounds;
  RadiusReport radius;   // from the first placing round; every later one places with the same radius
  bool reached = false;  // the validation's verdict is "meets" (p_MC, or p_run for the run guarantee)
  std::string stop_reason;
};

// Placement + validation + repair. Throws base::Cancelled, waymark::Error.
RepairResult validate_and_repair(const project::Project& p, const RepairOptions& options);

// The words both front ends say of a repair: one line per round ("round 1: 52 landmarks (+6), target 0.850 x
// d_max, p_MC ..."), and its outcome ("meets p_min ..." or "p_min not met: round limit of 6 reached").
std::string repair_round_text(const RepairRound& r);
std::string repair_outcome_text(const RepairResult& r);

}  // namespace waymark::jobs
