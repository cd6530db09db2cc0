#pragma once
// Verdicts, typed and worded once. The Monte Carlo verdict against p_min (docs/model.md, Confidence) and
// the summary of a run that every sink shows (the editor's canvas and panels, the scene's title panel, the
// plan sheet, the configuration export) live here, below every layer that shows them, and so do the words
// of every front end: "meets p_min", "FAILS p_min", "undecided (more episodes needed)", the a priori
// "holds" / "FAILS". No sink words a verdict itself or compares one as a string.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace waymark::project {

enum class Verdict { meets, fails, undecided };
// The token files carry ("meets", "fails", "undecided"); from_string throws waymark::Error on another.
std::string_view to_string(Verdict v);
Verdict verdict_from_string(std::string_view text);

// A Monte Carlo run (000 V-B) as the sinks show it: p_MC with its 95% interval, p_run, the verdict of the
// guarantee that decides.
struct MonteCarloSummary {
  double p_mc = 0.0;
  std::optional<Eigen::Vector2d> interval;  // lower, upper (95%, over episodes)
  long long episodes = 0;                   // 0: unknown
  std::optional<double> p_run;              // the share of episodes never outside d_max
  std::optional<Eigen::Vector2d> p_run_interval;
  std::optional<Verdict> verdict;  // of the guarantee that decides; empty: not known
  bool run_guarantee = false;      // the verdict is p_run's (whole runs), not p_MC's
  friend bool operator==(const MonteCarloSummary&, const MonteCarloSummary&) = default;
};

// A run another tool recorded: `waymark validate --json`, or a "result" of the project's montecarlo
// section: "p_mc" (also under "result" or "results"), "interval" (or "ci") [lo, hi], "episodes", "p_run",
// "p_run_interval", "verdict", and "guarantee": "run" with its "run_verdict". Empty without a p_mc.
std::optional<MonteCarloSummary> read_montecarlo_summary(const nlohmann::json& j);

// The words.
const char* verdict_word(Verdict v);    // "meets", "FAILS", "undecided"
const char* verdict_mark(Verdict v);    // "ok", "FAIL", "?" (table cells)
const char* verdict_phrase(Verdict v);  // "meets p_min", "FAILS p_min", "undecided (more episodes needed)"
const char* apriori_word(bool holds);   // "holds", "FAILS"
// Why a run that meets p_min stopped, for the guarantee that decides.
const char* meets_reason(bool run_guarantee);
// What every sink prints of a summary, in two lines: the verdict ("Monte Carlo meets p_min, 1000 episodes")
// and the numbers ("p_MC 0.9934 [0.9912, 0.9951], p_run 0.962 [0.950, 0.972]").
std::string montecarlo_verdict_line(const MonteCarloSummary& m);
std::string montecarlo_numbers_line(const MonteCarloSummary& m);

}  // namespace waymark::project
