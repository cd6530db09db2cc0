// Issue 48 point 3: one rule in one place. `waymark validate` says the editor's verdict-panel words for the same
// plan (jobs::verdict_rows, computed here in-process with the settings the command resolves), both front ends
// resolve the episode count by project::episode_settings, and a repair is the same job in both.
#include <gtest/gtest.h>

#include <sstream>

#include "cli/cli_run.hpp"
#include "core/estimation/analysis.hpp"
#include "core/jobs/verdict.hpp"
#include "core/montecarlo/montecarlo.hpp"
#include "core/project/project_file.hpp"
#include "core/session/editor_jobs.hpp"

using namespace waymark;

namespace {
// validate's output on `p` (saved), and the verdict panel's text for the same plan and settings.
std::pair<std::string, std::string> validate_and_panel(const project::Project& p, int episodes, int seed) {
  const auto in = test_cli::scratch("plan.json");
  project::save_project(p, in);
  const auto r = test_cli::run_waymark("validate " + in.string() + " --episodes " + std::to_string(episodes) +
                                       " --seed " + std::to_string(seed));
  EXPECT_NE(r.rc, -1) << r.err;
  const auto loaded = project::load_project(in.string()).project;
  auto s = project::episode_settings(loaded.montecarlo, project::EpisodeChoice::fixed(episodes),
                                     project::EpisodeChoice::automatic());
  s.seed = static_cast<std::uint64_t>(seed);
  const auto mc = montecarlo::validate(loaded, s);
  const auto analysis = estimation::analyze(loaded);
  return {r.out, jobs::verdict_text(jobs::verdict_rows(loaded, &analysis, &mc), false)};
}

void expect_every_line_in(const std::string& words, const std::string& out) {
  std::istringstream lines(words);
  int compared = 0;
  for (std::string line; std::getline(lines, line); ++compared)
    EXPECT_NE(out.find(line + "\n"), std::string::npos) << "missing from validate's output: " << line << "\n" << out;
  EXPECT_GE(compared, 4);  // overall and the route, a priori and real loop each
}
}  // namespace

TEST(VerdictWords, ValidateSaysWhatTheEditorsVerdictPanelSays) {
  auto p = project::load_project(test_cli::example("t1-figure-eight-range-bearing.json")).project;
  // As placed, 20 episodes leave the real loop undecided: the panel's why (how many more would decide) is printed.
  const auto [out, words] = validate_and_panel(p, 20, 4);
  EXPECT_NE(words.find(": why: undecided"), std::string::npos) << words;
  expect_every_line_in(words, out);
  // With its third landmark gone the a-priori check fails at a place, in the same words.
  ASSERT_GT(p.landmarks.size(), 3u);
  p.landmarks.erase(p.landmarks.begin() + 2);
  const auto [thinned_out, thinned_words] = validate_and_panel(p, 60, 4);
  EXPECT_NE(thinned_words.find("a priori: FAILS at t "), std::string::npos) << thinned_words;
  expect_every_line_in(thinned_words, thinned_out);
}

TEST(VerdictWords, OneEpisodeRuleForTheCommandLineAndTheEditor) {
  project::MonteCarloSection section;
  section.settings.episodes = 321;
  section.episodes_given = true;
  const std::optional<project::MonteCarloSection> named = section, none;
  using project::EpisodeChoice;
  // The project's count stands unless the front end asks; without one, the fallback (validate and the editor: auto).
  EXPECT_EQ(project::episode_settings(named, {}, EpisodeChoice::automatic()).episodes, 321);
  EXPECT_FALSE(project::episode_settings(named, {}, EpisodeChoice::automatic()).until_decided);
  const auto automatic = project::episode_settings(none, {}, EpisodeChoice::automatic());
  EXPECT_TRUE(automatic.until_decided);
  EXPECT_EQ(automatic.episodes, project::default_max_episodes);
  EXPECT_EQ(project::episode_settings(none, {}, EpisodeChoice::fixed(1000)).episodes, 1000);  // compare's fallback
  // Asked for: a count or auto, whatever the project says; a given cap bounds every automatic run.
  EXPECT_EQ(project::episode_settings(named, EpisodeChoice::fixed(7), EpisodeChoice::automatic()).episodes, 7);
  EXPECT_EQ(project::episode_settings(named, EpisodeChoice::automatic(), EpisodeChoice::automatic(), 5000).episodes,
            5000);
  section.settings.until_decided = true, section.settings.episodes = 900;
  EXPECT_EQ(project::episode_settings(section, {}, EpisodeChoice::fixed(1000), 400).episodes, 400);
  // The command line reaches the same settings through its flags.
  const auto r = test_cli::run_waymark("validate " + test_cli::example("t5-pick-place-range.json") +
                                       " --episodes 40 --json -");
  EXPECT_NE(r.out.find("\"episodes\": 40"), std::string::npos) << r.out.substr(0, 400);
}

// "Repair" means one thing (issue 48 point 3): the editor's Repair here runs session::RepairJob, which is
// jobs::validate_and_repair as `place --extend --validate` runs it, and both say its rounds and outcome in the
// words of jobs::repair_round_text and repair_outcome_text.
TEST(VerdictWords, RepairIsOneThingInBothFrontEnds) {
  auto p = project::load_project(test_cli::example("t1-figure-eight-range-bearing.json")).project;
  ASSERT_GT(p.landmarks.size(), 3u);
  p.landmarks.erase(p.landmarks.begin() + 2);
  const auto in = test_cli::scratch("to-repair.json");
  project::save_project(p, in);
  const auto r = test_cli::run_waymark("place " + in.string() + " --extend --validate --episodes 200 --threads 2");
  ASSERT_NE(r.rc, -1) << r.err;

  const auto loaded = project::load_project(in.string()).project;
  jobs::RepairOptions o;
  o.placement.extend = true;
  o.placement.threads = 2;
  o.validation = project::episode_settings(loaded.montecarlo, project::EpisodeChoice::fixed(200),
                                           project::EpisodeChoice::automatic());
  o.validation.threads = 2;
  auto snap = std::make_shared<session::Snapshot>();
  snap->project = loaded;
  session::RepairJob job(snap, o);
  std::vector<std::string> rounds;
  session::JobContext context;
  context.progress = [&](const base::Progress& pr) {
    if (pr.stage == "repair") rounds.push_back(pr.detail);
  };
  job.run(context);
  ASSERT_TRUE(job.result());
  ASSERT_FALSE(rounds.empty());
  for (const auto& line : rounds) EXPECT_NE(r.out.find(line + "\n"), std::string::npos) << line << "\n" << r.out;
  EXPECT_NE(r.out.find(jobs::repair_outcome_text(*job.result()) + "\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.rc == 0, job.result()->reached);
}
