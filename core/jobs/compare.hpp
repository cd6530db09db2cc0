#pragma once
// The comparison of placement methods across projects, in the shape of 000 Table I.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/montecarlo/montecarlo.hpp"
#include "core/placement/placement.hpp"

namespace waymark::jobs {

struct CompareOptions {
  int threads = 0;
  std::uint64_t seed = 1;
  bool run_montecarlo = true;       // false: counts only
  montecarlo::Settings validation;  // of every valid plan (its seed and threads are the two above)
  const base::CancelToken* cancel = nullptr;  // stops every placement and run (base::Cancelled)
};

struct CompareCell {
  bool valid = false;
  int landmarks = 0;
  double seconds = 0.0;
  std::optional<double> p_mc;  // with its 95% interval over episodes
  double p_mc_low = 0.0, p_mc_high = 0.0;
  double p_run = 0.0, p_run_low = 0.0, p_run_high = 0.0;
  montecarlo::Verdict verdict = montecarlo::Verdict::undecided;      // p_MC against p_min
  montecarlo::Verdict run_verdict = montecarlo::Verdict::undecided;  // p_run against p_min
  std::int64_t episodes = 0;
};

struct CompareTable {
  std::vector<std::string> projects;            // column titles
  std::vector<placement::Method> methods;       // rows
  std::vector<std::vector<CompareCell>> cells;  // [method][project]
  std::int64_t episodes = 0;                    // 0: no Monte Carlo
  bool until_decided = false;                   // episodes is the cap of automatic runs
};

CompareTable compare_methods(const std::vector<project::Project>& projects, const CompareOptions& options);
std::string compare_text(const CompareTable& t);
nlohmann::json compare_json(const CompareTable& t);

}  // namespace waymark::jobs
