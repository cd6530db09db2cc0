#pragma once
// The settings of a Monte Carlo run and the project's "montecarlo" section, which that feature owns:
//   "montecarlo": { "episodes": 1000 | "auto", "max_episodes": 100000, "seed": 1, "threads": 0, "batch": 0,
//                   "guarantee": "steps" | "run", "control_variate": true }
// The type lives in the project layer because the project file holds it, parsed once at load; the
// Monte Carlo code (core/montecarlo) names it montecarlo::Settings. A run another tool recorded in the
// section ("result") is kept verbatim and read once, typed, for the sinks that show it.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/project/verdict.hpp"

namespace waymark::project {

inline constexpr std::int64_t max_episodes = 10'000'000;

inline constexpr std::int64_t default_max_episodes = 100'000;
inline constexpr int auto_batch = 250;  // episodes per batch of an automatic run

// Which measure must meet p_min (docs/model.md, Confidence): "steps", p_MC, the share of (episode, t) pairs
// inside d_max (000 V-B); or "run", p_run, the share of whole episodes never outside d_max (stricter, not in
// the papers).
enum class Guarantee { steps, run };
std::string_view to_string(Guarantee g);
Guarantee guarantee_from_string(std::string_view text);  // throws waymark::Error

struct MonteCarloSettings {
  std::int64_t episodes = 1000;  // per trajectory; 000 VI-C uses 1000; the cap when until_decided
  std::uint64_t seed = 1;
  int threads = 0;  // 0: all cores; the result does not depend on it
  int batch = 0;    // episodes per reported batch; 0: about 1/20 of the run (auto_batch when until_decided)
  // "episodes": "auto": stop after the first batch whose verdict is decided at the 99% level
  // (docs/model.md, Confidence). Batches are fixed, so the stop does not depend on the thread count.
  bool until_decided = false;
  // With until_decided: stop only once every route is decided, not as soon as the overall verdict is (one
  // failing route decides "fails" while the others are still undecided). The editor's live run; not in
  // the project file.
  bool every_route = false;
  Guarantee guarantee = Guarantee::steps;  // the verdict that decides (and stops an automatic run)
  // p_MC by the control variate (docs/model.md, Control variate): the same expectation, a narrower interval.
  bool control_variate = true;
};

// Throws waymark::Error naming the bad setting.
void validate(const MonteCarloSettings& s);

// Reads the section; missing keys keep their defaults; unknown keys go to `warnings`.
// Throws waymark::Error "<source>: /montecarlo/<key>: <problem>".
MonteCarloSettings read_montecarlo_settings(const nlohmann::json& section, const std::string& source,
                                            std::vector<std::string>* warnings);

nlohmann::json montecarlo_settings_json(const MonteCarloSettings& s);

// The section as the project holds it: the settings, and every key they do not use (a result another
// tool recorded there, say), kept verbatim so that a save writes them back.
struct MonteCarloSection {
  MonteCarloSettings settings;
  nlohmann::json extra = nlohmann::json::object();
  bool episodes_given = false;                // the file names "episodes" (a number or "auto")
  std::optional<MonteCarloSummary> recorded;  // read from `extra` ("p_mc", or "result": { "p_mc", ... })
};

MonteCarloSection read_montecarlo_section(const nlohmann::json& section, const std::string& source,
                                          std::vector<std::string>* warnings);

// An episode count as a front end asks for it: the project's, an automatic run, or a fixed count.
struct EpisodeChoice {
  enum class Kind { project, automatic, count };
  Kind kind = Kind::project;
  std::int64_t count = 0;
  static EpisodeChoice automatic() { return {Kind::automatic, 0}; }
  static EpisodeChoice fixed(std::int64_t n) { return {Kind::count, n}; }
};

// The one rule for how many episodes a run makes (validate, place --validate, compare and the editor's live
// check): what the front end asks, else the section's "episodes" where the file names them, else `fallback`.
// An automatic run goes in batches until decided, up to `max_episodes` (default_max_episodes when not given); a
// given `max_episodes` caps every automatic run, the project's own included. The section's other settings stay.
MonteCarloSettings episode_settings(const std::optional<MonteCarloSection>& section, EpisodeChoice asked,
                                    EpisodeChoice fallback, std::optional<std::int64_t> max_episodes = std::nullopt);
nlohmann::json montecarlo_section_json(const MonteCarloSection& s);

}  // namespace waymark::project
