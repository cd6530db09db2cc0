// waymark validate PROJECT [--episodes N|auto] [--max-episodes N] [--guarantee steps|run] [--seed S] [--threads N]
//                         [--json OUT]
// Monte Carlo validation of the project's landmarks in the true non-linear loop (000 V-B), with intervals
// over episodes and a verdict against p_min (docs/model.md, Confidence). Exit 0 meets, 3 fails, 5 undecided.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/montecarlo_flags.hpp"
#include "app/output.hpp"
#include "app/progress.hpp"
#include "core/base/error.hpp"
#include "core/base/format.hpp"
#include "core/jobs/missions.hpp"
#include "core/jobs/verdict.hpp"
#include "core/montecarlo/diagnosis.hpp"
#include "core/montecarlo/montecarlo.hpp"
#include "core/montecarlo/result_json.hpp"
#include "core/project/project_file.hpp"

namespace waymark::app {
namespace {

void print_validation(std::ostream& os, const project::Project& p, const montecarlo::Result& r,
                      const montecarlo::Settings& s) {
  os << base::format("project %s: sensor %s, p_min %.4g, %zu landmarks, %lld episodes%s, seed %llu\n", p.name.c_str(),
                     std::string(model::to_string(p.sensor)).c_str(), p.p_min, p.landmarks.size(),
                     static_cast<long long>(r.episodes_done),
                     s.until_decided ? (r.stopped_early ? " (auto: decided)" : " (auto: reached the cap)") : "",
                     static_cast<unsigned long long>(s.seed));
  // What the real loop assumed of the detector and the walls (docs/model.md, Line of sight).
  const auto occluders = p.floorplan ? p.floorplan->occluders().size() : 0u;
  os << base::format("detections: p_detect %.4g (a landmark in view missed %.2f%% of the time); %zu %s\n",
                     p.robot.p_detect, 100.0 * (1.0 - p.robot.p_detect), occluders,
                     occluders == 1 ? "occluder blocks sight lines" : "occluders block sight lines");
  for (const auto& t : r.trajectories) {
    const auto& w = t.worst;
    os << base::format(
        "  %-24s T %6d  p_MC %.5f [%.5f, %.5f] %s  p_run %.4f [%.4f, %.4f] %s  variance reduction %.1f\n"
        "  %-24s worst stretch t %d..%d (%.2f, %.2f) -> (%.2f, %.2f), %.2f m: %.2f%% of episodes "
        "outside d_max (peak %.2f%% at t %d)\n",
        quoted_name(t.name).c_str(), t.T, t.p_mc, t.interval.lo, t.interval.hi,
        std::string(montecarlo::to_string(t.verdict)).c_str(), t.p_run, t.p_run_interval.lo, t.p_run_interval.hi,
        std::string(montecarlo::to_string(t.run_verdict)).c_str(), t.variance_reduction, "", w.t_begin, w.t_end,
        w.from[0], w.from[1], w.to[0], w.to[1], w.length, 100.0 * w.mean_miss, 100.0 * w.peak_miss, w.peak_t);
    if (t.diverged > 0) {
      os << base::format("  %-24s %lld episodes diverged (counted as misses), first: episode %lld\n", "",
                         static_cast<long long>(t.diverged), static_cast<long long>(t.first_diverged));
    }
  }
  const double episodes = static_cast<double>(r.episodes_done) * static_cast<double>(r.trajectories.size());
  os << base::format(
      "overall p_MC %.5f [%.5f, %.5f] %s, p_run %.4f [%.4f, %.4f] %s (95%%, over episodes)\n"
      "control variate: %s (plain p_MC %.5f [%.5f, %.5f], variance reduction %.1f)\n"
      "verdict (%s): %s\n"
      "time %.3f s, %.0f episodes/s, %d threads\n",
      r.p_mc, r.interval.lo, r.interval.hi, std::string(montecarlo::to_string(r.verdict)).c_str(), r.p_run,
      r.p_run_interval.lo, r.p_run_interval.hi, std::string(montecarlo::to_string(r.run_verdict)).c_str(),
      s.control_variate ? "the linearized loop on the same draws" : "off", r.p_mc_plain, r.interval_plain.lo,
      r.interval_plain.hi, r.variance_reduction,
      r.guarantee == montecarlo::Guarantee::run ? "guarantee run: p_run against p_min"
                                                : "guarantee steps: p_MC against p_min",
      project::verdict_phrase(r.decisive()), r.seconds, r.seconds > 0.0 ? episodes / r.seconds : 0.0, r.threads);
}

void print_diagnosis(std::ostream& os, const montecarlo::Diagnosis& d) {
  char buf[1536];
  os << base::format(
      "diagnosis over the first %lld episodes of each route (seed %llu): shares of the steps outside d_max\n",
      static_cast<long long>(d.episodes), static_cast<unsigned long long>(d.seed));
  for (const auto& t : d.trajectories) {
    os << base::format(
        "  %-24s outside %lld of %lld steps: blind %.1f%% (the plan counts a landmark at %.1f%%), NEES over "
        "the 99.9%% quantile %.1f%% (inside: blind %.2f%%, NEES %.2f%%)\n"
        "  %-24s mean NEES %.2f in the first quarter, %.2f in the last (3 when consistent); rms heading "
        "error %.2f deg inside, %.2f deg outside\n"
        "  %-24s %lld excursions, %lld came back, %.0f steps each on average; the plan's best landmark "
        "has a slack of %.2f m (median), under d_max at %.1f%% of the steps\n",
        quoted_name(t.name).c_str(), static_cast<long long>(t.outside), static_cast<long long>(t.steps),
        100.0 * t.outside_blind, 100.0 * t.outside_planned_blind, 100.0 * t.outside_inconsistent,
        100.0 * t.inside_blind, 100.0 * t.inside_inconsistent, "", t.mean_nees_first_quarter, t.mean_nees_last_quarter,
        t.rms_heading_inside_deg, t.rms_heading_outside_deg, "", static_cast<long long>(t.exits),
        static_cast<long long>(t.recovered), t.mean_excursion_steps, t.slack_median, 100.0 * t.steps_slack_below_d_max);
    std::string line = "  " + std::string(24, ' ') + " updates that broke the filter, by the landmark's distance:";
    for (size_t b = 0; b < t.updates_by_range.size(); ++b) {
      if (t.updates_by_range[b] == 0) continue;
      std::snprintf(buf, sizeof buf, " %.2f-%.2f m %lld/%lld", b * montecarlo::range_bin,
                    (b + 1) * montecarlo::range_bin, static_cast<long long>(t.breaks_by_range[b]),
                    static_cast<long long>(t.updates_by_range[b]));
      line += buf;
    }
    os << line << "\n";
  }
}

void print_areas(std::ostream& os, const std::vector<jobs::AreaMissions>& areas) {
  for (const auto& a : areas) {
    const auto& r = a.result;
    os << base::format(
        "area %s: %zu random missions, %lld episodes each: p_MC %.5f [%.5f, %.5f] %s, p_run %.4f [%.4f, %.4f] %s\n",
        quoted_name(a.area).c_str(), a.missions.size(), static_cast<long long>(r.episodes_done), r.p_mc, r.interval.lo,
        r.interval.hi, std::string(montecarlo::to_string(r.verdict)).c_str(), r.p_run, r.p_run_interval.lo,
        r.p_run_interval.hi, std::string(montecarlo::to_string(r.run_verdict)).c_str());
    std::string worst;
    for (const auto& name : a.worst())
      for (const auto& t : r.trajectories)
        if (t.name == name)
          worst += base::format("%s%s p_MC %.5f, p_run %.4f, worst stretch at (%.2f, %.2f)", worst.empty() ? "" : "; ",
                                quoted_name(name).c_str(), t.p_mc, t.p_run, t.worst.from[0], t.worst.from[1]);
    os << "  worst missions: " << worst << "\n";
  }
}

struct ValidateArgs {
  std::string path, json_out;
  MonteCarloFlags mc;
  std::uint64_t seed = 0;
  int threads = 0;
  bool strict = false;
  std::int64_t diagnose = 0;
  int missions = jobs::default_missions;
  std::string missions_out;
  CLI::Option* seed_option = nullptr;
  CLI::Option* threads_option = nullptr;
};

void add_validate_options(CLI::App* sub, ValidateArgs& a) {
  sub->add_option("project", a.path, "Project file (.json)")->required();
  a.mc.add_to(sub, "auto");
  a.seed_option = sub->add_option("--seed", a.seed, "Seed (default: the project's, else 1)")->check(whole_number);
  a.threads_option =
      sub->add_option("--threads", a.threads, "Worker threads (0: all cores); results do not depend on it")
          ->check(CLI::Range(0, 4096));
  sub->add_option("--json", a.json_out, "Write the result (waymark_validation 2) here; '-' for stdout");
  sub->add_option("--diagnose", a.diagnose,
                  "After the verdict, instrument the first N episodes of each route and say why they leave d_max "
                  "(blind, filter inconsistent, heading, the plan's slack)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000}));
  sub->add_option("--missions", a.missions,
                  "Random missions per free-navigation area, driven by the real loop (docs/model.md, Free navigation)")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--missions-out", a.missions_out,
                  "Write the areas' missions as a project with them as routes, to replay them (atomic)");
  sub->add_flag("--strict", a.strict, "Accepted for old scripts: the exit code always carries the verdict");
}

montecarlo::Settings validation_settings(const ValidateArgs& a, const project::Project& p) {
  auto s = a.mc.apply(p);
  if (a.seed_option->count()) s.seed = a.seed;
  if (a.threads_option->count()) s.threads = a.threads;
  return s;
}

// The batches so far on a terminal's stderr, redrawn in place; nothing in a log.
montecarlo::BatchFn validation_progress(bool auto_run) {
  if (!isatty(2)) return {};
  return [auto_run](const montecarlo::Result& b) {
    std::fprintf(stderr, "\rvalidating: %lld %s %lld episodes, p_MC %.5f [%.5f, %.5f], %s\033[K",
                 static_cast<long long>(b.episodes_done), auto_run ? "of at most" : "/",
                 static_cast<long long>(b.episodes_total), b.p_mc, b.interval.lo, b.interval.hi,
                 std::string(montecarlo::to_string(b.decisive())).c_str());
  };
}

nlohmann::json validation_json(const project::Project& p, const std::optional<montecarlo::Result>& routes,
                               const montecarlo::Settings& s, const std::vector<jobs::AreaMissions>& areas,
                               montecarlo::Verdict verdict) {
  nlohmann::json j =
      routes ? montecarlo::result_json(*routes, s) : nlohmann::json{{"waymark_validation", 2}, {"p_min", p.p_min}};
  if (!areas.empty()) {
    j["areas"] = jobs::missions_json(areas);
    j["overall_verdict"] = std::string(montecarlo::to_string(verdict));
  }
  return j;
}

void print_verdicts(std::ostream& os, const project::Project& p, const std::optional<montecarlo::Result>& routes,
                    const montecarlo::Settings& s, const std::vector<jobs::AreaMissions>& areas,
                    montecarlo::Verdict verdict) {
  if (routes) {
    print_validation(os, p, *routes, s);
    // The editor's verdict panel in the same words (jobs::verdict_rows): the a-priori check beside the real
    // loop, and why they disagree where they do.
    const auto analysis = estimation::analyze(p);
    os << "the verdict per route, as the editor's verdict panel says it:\n"
       << jobs::verdict_text(jobs::verdict_rows(p, &analysis, &*routes), false);
  }
  print_areas(os, areas);
  if (!areas.empty())
    os << "verdict over the routes and the areas' missions: " << project::verdict_phrase(verdict) << "\n";
}

int verdict_exit(montecarlo::Verdict verdict) {
  switch (verdict) {
    case montecarlo::Verdict::meets: return exit_ok;
    case montecarlo::Verdict::fails: return exit_guarantee;
    case montecarlo::Verdict::undecided: return exit_undecided;
  }
  return exit_undecided;
}

int run_validate(const ValidateArgs& a) {
  claim_outputs({{"--json", a.json_out}, {"--missions-out", a.missions_out}});
  const InterruptToCancel interrupt;
  const auto loaded = load_project_reporting(a.path);
  const auto& p = loaded.project;
  if (p.trajectories.empty() && p.areas.empty())
    throw Error(a.path + ": /trajectories: there is no trajectory or area to validate");
  std::shared_ptr<const montecarlo::Task> diagnosis_task;
  if (a.diagnose > 0 && !p.trajectories.empty()) {  // its limit before anything runs
    diagnosis_task = montecarlo::make_task(p);
    montecarlo::check_diagnose_work(*diagnosis_task, a.diagnose);
  }
  const auto s = validation_settings(a, p);
  const auto progress = validation_progress(s.until_decided);
  std::optional<montecarlo::Result> routes;
  if (!p.trajectories.empty()) routes = montecarlo::validate(p, s, progress, interrupt.token());
  const auto areas = jobs::validate_areas(p, s, a.missions, progress, interrupt.token());
  if (isatty(2)) std::cerr << "\r\033[K";
  const auto verdict = jobs::overall_verdict(routes ? &*routes : nullptr, areas);
  if (!a.json_out.empty()) write_json_output(a.json_out, validation_json(p, routes, s, areas, verdict));
  if (!a.missions_out.empty()) project::save_project(jobs::missions_project(p, areas), a.missions_out);
  if (a.json_out != "-") print_verdicts(std::cout, p, routes, s, areas, verdict);
  if (a.diagnose > 0 && a.json_out != "-" && routes)
    print_diagnosis(std::cout, montecarlo::diagnose(diagnosis_task, a.diagnose, s.seed, s.threads, interrupt.token()));
  return verdict_exit(verdict);
}

}  // namespace

void register_validate(CLI::App& app) {
  auto* sub =
      app.add_subcommand("validate", "Monte Carlo p_MC of the landmark plan in the real non-linear loop (000 V-B)");
  auto a = std::make_shared<ValidateArgs>();
  add_validate_options(sub, *a);
  add_command(app, sub, [a]() { return run_validate(*a); });
}

}  // namespace waymark::app
