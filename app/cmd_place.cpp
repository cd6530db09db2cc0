// waymark place PROJECT [-o OUT] [--method greedy|on-trajectory|on-grid|random] [--no-prune] [--threads N]
// waymark renumber PROJECT -o OUT: marker numbers 1..n along the routes (core/project/numbering.hpp)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "app/montecarlo_flags.hpp"
#include "app/output.hpp"
#include "app/progress.hpp"
#include "core/base/error.hpp"
#include "core/base/format.hpp"
#include "core/base/input_files.hpp"
#include "core/base/progress.hpp"
#include "core/jobs/place.hpp"
#include "core/jobs/repair.hpp"
#include "core/placement/constraints.hpp"
#include "core/placement/placement.hpp"
#include "core/project/numbering.hpp"
#include "core/project/project_file.hpp"

namespace waymark::app {

void print_placement(std::ostream& os, const placement::Result& r, placement::Method method) {
  os << base::format("method %s: %d landmarks placed (%d before pruning), %d fixed, %.3f s, %s\n",
                     std::string(placement::to_string(method)).c_str(), r.placed_count, r.greedy_count, r.fixed_count,
                     r.seconds, r.valid ? "guarantee holds on every trajectory" : "NO valid set");
  if (r.surface_candidates > 0) {
    std::string layers;
    for (const auto& l : r.surface_layers) layers += (layers.empty() ? "" : ", ") + l;
    os << base::format("mounting surfaces: %d candidates along %s\n", r.surface_candidates, layers.c_str());
  }
  for (const auto& t : r.trajectories) {
    os << base::format("  %-24s t_max %6d / T %6d\n", quoted_name(t.name).c_str(), t.t_max, t.T);
  }
  if (r.infeasible) os << "  infeasible: " << r.infeasible->message << "\n";
  if (!r.fallback.empty())
    os << "  the greedy gave up (" << r.greedy_gave_up << "); the " << r.fallback
       << " baseline found a set, pruned to the count above\n";
}

namespace {

struct PlaceArgs {
  std::string path, out, method = "greedy";
  bool no_prune = false, redundant = false, validate = false, extend = false;
  MonteCarloFlags mc;
  int rounds = 6;
  int threads = 0, cap = 0;
  double tolerance = 0.005;
  std::string linearization_radius = "auto";
  std::uint64_t seed = 1;
};

void add_place_options(CLI::App* sub, PlaceArgs& a) {
  sub->add_option("project", a.path, "Project file (.json)")->required();
  sub->add_option("-o,--output", a.out, "Write the project with its landmarks here (atomic)");
  sub->add_option("--method", a.method, "greedy | on-trajectory | on-grid | random")
      ->check(CLI::IsMember({"greedy", "on-trajectory", "on-grid", "random"}));
  sub->add_flag("--no-prune", a.no_prune, "Skip the pruning pass and local search after the greedy");
  sub->add_flag("--redundant", a.redundant, "The guarantee must hold with any one landmark missing");
  sub->add_flag("--extend", a.extend,
                "Re-plan a changed site: keep every existing landmark (installed markers cannot move) and add the "
                "fewest new ones where the guarantee now fails");
  sub->add_option("--threads", a.threads, "Worker threads (0: all cores); results do not depend on it")
      ->check(CLI::Range(0, 4096));
  sub->add_option("--max-landmarks", a.cap, "Stop after N placed landmarks (default: no cap)")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--install-tolerance", a.tolerance,
                  "Metres a marker may be installed from its planned spot and still be seen wherever the plan "
                  "counts on it (default 0.005)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--linearization-radius", a.linearization_radius,
                  "auto: measure in a short pilot of the real loop the distance below which the filter's updates "
                  "break it, and keep bearing and planar-range landmarks that far from the deviation ellipse; or "
                  "metres (0: 000's plain rule)")
      ->default_str("auto");
  sub->add_option("--seed", a.seed, "Seed of the random baseline and the Monte Carlo episodes")->check(whole_number);
  auto* validate = sub->add_flag(
      "--validate", a.validate,
      "Validate by Monte Carlo (000 V-B) and repair until the verdict is meets p_min: tighten the internal "
      "target, add landmarks");
  a.mc.add_to(sub, "auto");  // with --validate: every round's Monte Carlo run
  for (auto* flag : {a.mc.episodes_option, a.mc.max_episodes_option, a.mc.guarantee_option}) flag->needs(validate);
  sub->add_option("--rounds", a.rounds, "Repair rounds at most, the plain plan included (with --validate)")
      ->check(CLI::Range(1, 100));
}

// "auto" (nullopt) or metres in [0, 10].
std::optional<double> parse_radius(const std::string& text) {
  if (text == "auto") return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v < 0.0 || v > 10.0)
    throw Error("--linearization-radius: expected 'auto' or metres in 0..10, got '" + text + "'");
  return v;
}

void print_linearization_radius(std::ostream& os, const jobs::RadiusReport& r) {
  char buf[512];
  if (!r.note.empty()) {
    os << "linearization radius: " << r.note << "\n";
    return;
  }
  if (!r.applies) {
    os << "linearization radius: not needed (no measurement row is undefined at r = 0)\n";
    return;
  }
  const auto& pilot = r.pilot;
  if (r.given) {
    std::snprintf(buf, sizeof buf, "linearization radius %.2f m (given)\n", r.radius);
  } else if (!pilot) {
    std::snprintf(buf, sizeof buf, "linearization radius: no pilot (the plain plan does not hold a priori)\n");
  } else if (r.radius > 0.0) {
    std::snprintf(buf, sizeof buf,
                  "linearization radius %.2f m, from a pilot of the real loop (%lld episodes per route on the plain "
                  "plan of %d landmarks, before its local search): updates nearer than it broke a consistent filter at %.3f%%, those in the "
                  "outer half of the view at %.3f%%; placed again with it, no landmark that near any route (%.1f s for "
                  "the pilot)\n",
                  r.radius, static_cast<long long>(pilot->episodes), r.plain_landmarks, 100.0 * pilot->near_rate,
                  100.0 * pilot->baseline_rate, pilot->seconds);
  } else {
    std::snprintf(buf, sizeof buf,
                  "linearization radius 0: a pilot of the real loop (%lld episodes per route) found no distance at "
                  "which the filter's updates break it more often than in the outer half of the view (%.3f%%)\n",
                  static_cast<long long>(pilot->episodes), 100.0 * pilot->baseline_rate);
  }
  os << buf;
}

// Where the time went, on stderr: a message, not a result.
void print_stage_times(std::ostream& os, const jobs::PlacedPlan& plan) {
  const auto& r = plan.result;
  std::string line = base::format("time: greedy %.2f s, removals %.2f s, local search %.2f s", r.greedy_seconds,
                                  r.removal_seconds, r.local_search_seconds);
  if (plan.radius.pilot) line += base::format(", real-loop pilot %.2f s", plan.radius.pilot->seconds);
  if (plan.radius.plain_seconds != r.seconds && plan.radius.pilot && plan.radius.radius > 0.0)
    line += base::format(" (the plan without the radius before it %.2f s)", plan.radius.plain_seconds);
  os << line << "\n";
}

int place_validated(project::Project p, const placement::Options& opt, std::optional<double> radius,
                    const PlaceArgs& a) {
  jobs::RepairOptions ro;
  ro.placement = opt;
  ro.linearization_radius = radius;
  ro.cancel = opt.cancel;  // Ctrl-C stops the Monte Carlo rounds too
  ro.validation = a.mc.apply(p);
  ro.validation.seed = a.seed;
  ro.validation.threads = a.threads;
  ro.max_rounds = a.rounds;
  ro.max_landmarks = a.cap;
  ro.on_round = [](const jobs::RepairRound& r) { std::cout << jobs::repair_round_text(r) << "\n" << std::flush; };
  const auto r = jobs::validate_and_repair(p, ro);
  print_linearization_radius(std::cout, r.radius);
  std::cout << jobs::repair_outcome_text(r) << "\n";
  if (!a.out.empty() && !r.reached) {
    std::cerr << a.out << ": not written: the plan does not meet p_min by Monte Carlo (the file, if any, is as it "
              << "was)\n";
  } else if (!a.out.empty()) {
    p.landmarks = r.landmarks;
    project::save_project(p, a.out);
    std::cerr << "wrote " << a.out << "\n";
  }
  if (r.reached) return exit_ok;
  return r.validation.decisive() == montecarlo::Verdict::undecided ? exit_undecided : exit_guarantee;
}

placement::Options placement_options(const PlaceArgs& a, const base::CancelToken* cancel) {
  placement::Options opt;
  opt.extend = a.extend;
  opt.method = placement::method_from_string(a.method);
  opt.prune = !a.no_prune;
  opt.redundancy = a.redundant;
  opt.threads = a.threads;
  opt.max_landmarks = a.cap;
  opt.seed = a.seed;
  opt.install_tolerance = a.tolerance;
  opt.cancel = cancel;
  return opt;
}

// --extend keeps every marker as it is: say which of them break a mounting constraint.
void print_kept_markers(const PlaceArgs& a, const project::Project& p, const placement::Result& r) {
  std::cout << "extended: " << r.placed_count << " landmarks added to " << r.fixed_count << " kept\n";
  const auto kept = placement::kept_marker_warnings(p);
  for (const auto& w : kept.each) std::cerr << "warning: " << a.path << ": " << w << "\n";
  if (!kept.summary.empty()) std::cout << kept.summary << "\n";
}

int run_place(const PlaceArgs& a) {
  // Ctrl-C cancels the placement (from here on, loading included): the exception ends the command
  // before anything is written.
  const InterruptToCancel interrupt;
  base::allow_in_place(a.path);  // -o may be the project itself (documented)
  auto loaded = load_project_reporting(a.path);
  placement::Options opt = placement_options(a, interrupt.token());
  auto line = std::make_shared<ProgressLine>();
  opt.progress = [line](const base::Progress& p) { (*line)(p); };
  for (const auto& w : placement::mounting_warnings(loaded.project))
    std::cerr << "warning: " << with_subject(w) << "\n";
  const auto radius = parse_radius(a.linearization_radius);
  if (a.validate) return place_validated(loaded.project, opt, radius, a);
  const auto plan = jobs::place(loaded.project, {opt, radius, a.seed});
  const auto& r = plan.result;
  line->finish();
  print_placement(std::cout, r, opt.method);
  print_linearization_radius(std::cout, plan.radius);
  print_stage_times(std::cerr, plan);
  if (a.extend) print_kept_markers(a, loaded.project, r);
  if (!a.out.empty() && !r.valid) {
    // An incomplete plan never replaces a file: with -o equal to the input it would wipe the markers.
    std::cerr << a.out << ": not written: the guarantee does not hold with this placement (the file, if any, is "
              << "as it was)\n";
  } else if (!a.out.empty()) {
    loaded.project.landmarks = r.landmarks;
    project::save_project(loaded.project, a.out);
    std::cerr << "wrote " << a.out << "\n";
  }
  return r.valid ? exit_ok : exit_guarantee;
}

}  // namespace

void register_place(CLI::App& app) {
  auto* sub = app.add_subcommand("place", "Place landmarks so the guarantee holds on every trajectory (000 Alg. 1)");
  auto a = std::make_shared<PlaceArgs>();
  add_place_options(sub, *a);
  add_command(app, sub, [a]() -> int { return run_place(*a); });
}

void register_renumber(CLI::App& app) {
  auto* sub = app.add_subcommand("renumber",
                                 "Number the markers 1..n in the order an installer walks the routes, closing gaps");
  struct Options {
    std::string project, out;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("project", o->project, "Project file (.json)")->required();
  sub->add_option("-o,--output", o->out, "Write the renumbered project here (may be PROJECT itself)")->required();
  add_command(app, sub, [o]() {
    base::allow_in_place(o->project);  // -o may be the project itself (documented)
    auto loaded = load_project_reporting(o->project);
    project::Project& p = loaded.project;
    std::vector<int> before;
    for (const auto& l : p.landmarks) before.push_back(l.number);
    const int changed = project::renumber_landmarks(p);
    project::save_project(p, o->out);
    // stdout: the new numbering, one marker a line, for a crew's list of what changed.
    for (int i : project::walk_order(p)) {
      const auto& l = p.landmarks[i];
      std::cout << l.number << "\t" << l.id << "\t"
                << (before[i] == l.number ? "unchanged"
                    : before[i] > 0       ? "was " + std::to_string(before[i])
                                          : "new")
                << "\n";
    }
    std::cerr << o->out << ": " << p.landmarks.size() << " markers, " << changed << " renumbered\n";
    return exit_ok;
  });
}

}  // namespace waymark::app
