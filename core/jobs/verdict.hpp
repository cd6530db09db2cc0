#pragma once
// The plan's verdict as the editor's verdict panel and the plans show it: per route and overall, the
// a-priori guarantee (holds, or fails at a place) and the Monte Carlo verdict (meets, fails, undecided,
// with p_min and both intervals), and one line of why when the two disagree. Every comparison is printed
// with as many digits as it takes to be visibly true ("0.5003 > 0.5000 m", never "0.50 > 0.50 m").
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/estimation/analysis.hpp"
#include "core/montecarlo/montecarlo.hpp"
#include "core/project/project.hpp"

namespace waymark::jobs {

enum class Tone { good, bad, open, unknown };  // green, red, amber, grey

struct VerdictRow {
  std::string scope;    // "overall" or the route's name
  int trajectory = -1;  // -1: overall or an area; else the route's index (an area's lanes get no row of their own)
  int area = -1;        // a free-navigation area's row: its index; scope is its name
  Tone apriori_tone = Tone::unknown;
  std::string apriori;  // "holds (worst a_t / d_max 0.83)" or "fails at t 344 (x 3.20, y 4.10): a 0.5003 > 0.5000 m"
  std::optional<Eigen::Vector2d> fails_at;  // where to look: the first failing step's position
  int fails_t = -1;
  bool broken = false;  // the route cannot be analysed: the panel offers to finish or delete it
  Tone montecarlo_tone = Tone::unknown;
  std::string montecarlo;  // "meets p_min 0.99: p_MC 0.9934 [0.9912, 0.9951], p_run 0.962 [0.950, 0.972]"
  std::string why;         // when a priori and Monte Carlo disagree: one line of why, and where to look
  std::optional<Eigen::Vector2d> look_at;  // the stretch `why` names
  // Where the route crosses a wall, rack or occupied cell of the floor plan: "crosses WALLS at t 140 (x 8.00,
  // y 5.00), 3 crossings: no robot drives it as drawn"; empty when it crosses none.
  std::string crossing;
  std::optional<Eigen::Vector2d> crossing_at;
};

// `analysis`, `mc` may be null (not computed yet).
std::vector<VerdictRow> verdict_rows(const project::Project& p, const estimation::ProjectAnalysis* analysis,
                                     const montecarlo::Result* mc);

// The rows as `waymark validate` prints them, in the words of the editor's verdict panel: per row its a-priori
// check, its real-loop verdict, where it crosses the floor plan and why the two disagree, one line each
// ("  overall: a priori: holds on all 3 of 3 routes"). Area rows are left out where `areas` is false (validate
// prints their missions itself).
std::string verdict_text(const std::vector<VerdictRow>& rows, bool areas = true);

}  // namespace waymark::jobs
