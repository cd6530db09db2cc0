#pragma once
// The settings of a Monte Carlo run and the project's "montecarlo" section, which this feature owns:
//   "montecarlo": { "episodes": 1000, "seed": 1, "threads": 0, "batch": 0 }
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace waymark::montecarlo {

inline constexpr std::int64_t max_episodes = 10'000'000;

struct Settings {
  std::int64_t episodes = 1000;  // per trajectory; 000 VI-C uses 1000
  std::uint64_t seed = 1;
  int threads = 0;  // 0: all cores; the result does not depend on it
  int batch = 0;    // episodes per reported batch; 0: about 1/20 of the run; the result does not depend on it
};

// Throws waymark::Error naming the bad setting.
void validate(const Settings& s);

// Reads the section; missing keys keep their defaults; unknown keys go to `warnings`.
// Throws waymark::Error "<source>: /montecarlo/<key>: <problem>".
Settings read_settings(const nlohmann::json& section, const std::string& source, std::vector<std::string>* warnings);

nlohmann::json to_json(const Settings& s);

}  // namespace waymark::montecarlo
