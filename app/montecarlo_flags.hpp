#pragma once
// The Monte Carlo flags that validate, place --validate and compare share: --episodes N|auto,
// --max-episodes N and --guarantee steps|run, applied over the project's "montecarlo" section.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "core/montecarlo/montecarlo.hpp"
#include "core/project/project.hpp"

namespace waymark::app {

struct MonteCarloFlags {
  std::string episodes, guarantee;
  std::int64_t max_episodes = montecarlo::default_max_episodes;
  CLI::Option* episodes_option = nullptr;
  CLI::Option* max_episodes_option = nullptr;
  CLI::Option* guarantee_option = nullptr;
  bool no_control_variate = false;
  CLI::Option* no_cv_option = nullptr;

  // `fallback`: what --episodes means when neither the flag nor the project gives it ("auto" or a count).
  void add_to(CLI::App* sub, const std::string& fallback);
  // The project's settings with the flags over them. Throws waymark::Error for a bad --episodes.
  montecarlo::Settings apply(const project::Project& p) const;

  std::string fallback_ = "auto";
};

// "--episodes: expected 'auto' or a whole number in 1..N, got 'x'" unless `text` is such a number.
std::int64_t parse_count(const std::string& text, const char* flag, std::int64_t most);

}  // namespace waymark::app
