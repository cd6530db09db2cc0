#include "app/montecarlo_flags.hpp"

#include "core/base/error.hpp"

namespace waymark::app {

std::int64_t parse_count(const std::string& text, const char* flag, std::int64_t most) {
  std::size_t used = 0;
  long long n = 0;
  try {
    n = std::stoll(text, &used, 10);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || n < 1 || n > most)
    throw Error(std::string(flag) + ": expected 'auto' or a whole number in 1.." + std::to_string(most) + ", got '" +
                text + "'");
  return n;
}

void MonteCarloFlags::add_to(CLI::App* sub, const std::string& fallback) {
  fallback_ = fallback;
  episodes_option = sub->add_option("--episodes", episodes,
                                    "Episodes per trajectory, or 'auto': batches until the verdict is decided at the "
                                    "99% level (default: the project's, else " +
                                        fallback + ")");
  max_episodes_option = sub->add_option("--max-episodes", max_episodes, "The cap of an automatic run")
                            ->check(CLI::Range(std::int64_t{1}, montecarlo::max_episodes));
  guarantee_option = sub->add_option("--guarantee", guarantee,
                                     "What must meet p_min: steps (p_MC, 000 V-B) or run (p_run: whole episodes never "
                                     "outside d_max); default: the project's, else steps")
                         ->check(CLI::IsMember({"steps", "run"}));
  no_cv_option = sub->add_flag("--no-control-variate", no_control_variate,
                               "The plain estimate of p_MC: without the linearized loop beside each episode (the "
                               "same expectation, a wider interval, more episodes to decide)");
}

montecarlo::Settings MonteCarloFlags::apply(const project::Project& p) const {
  auto choice = [](const std::string& text) {
    return text == "auto" ? project::EpisodeChoice::automatic()
                          : project::EpisodeChoice::fixed(parse_count(text, "--episodes", montecarlo::max_episodes));
  };
  const bool given = episodes_option && episodes_option->count();
  auto s = project::episode_settings(
      p.montecarlo, given ? choice(episodes) : project::EpisodeChoice{}, choice(fallback_),
      max_episodes_option && max_episodes_option->count() ? std::optional<std::int64_t>(max_episodes) : std::nullopt);
  if (guarantee_option && guarantee_option->count()) s.guarantee = montecarlo::guarantee_from_string(guarantee);
  if (no_control_variate) s.control_variate = false;
  return s;
}

}  // namespace waymark::app
