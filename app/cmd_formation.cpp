// waymark formation PROJECT [--optimize] [--seed S] [--starts K] [--time-limit S] [--ekf] [-o OUT] [--json OUT]
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/progress.hpp"
#include "core/base/error.hpp"
#include "core/base/format.hpp"
#include "core/base/input_files.hpp"
#include "core/formation/ekf_check.hpp"
#include "core/formation/formation_json.hpp"
#include "core/formation/optimizer.hpp"
#include "core/formation/steady_state.hpp"
#include "core/model/angles.hpp"
#include "core/project/project_file.hpp"

namespace waymark::app {

namespace {

void print_formation(std::ostream& os, const formation::Team& t, const formation::SteadyState& ss) {
  os << base::format("trace(P_inf) = %.6e m^2 (%zu RPMG edges%s)\n", ss.trace, ss.edges.size(),
                     ss.by_iteration ? ", by the Riccati iteration" : "");
  os << base::format("  %-12s %10s %10s %12s %12s %12s\n", "robot", "x [m]", "y [m]", "sd_x [m]", "sd_y [m]",
                     "sigma_alpha");
  for (int r = 0; r < t.size(); ++r) {
    const auto& rb = t.robots[r];
    const Eigen::Matrix2d B = ss.block(r);
    os << base::format("  %-12s %10.4f %10.4f %12.6f %12.6f ", rb.id.c_str(), rb.position.x(), rb.position.y(),
                       std::sqrt(B(0, 0)), std::sqrt(B(1, 1)));
    if (rb.sigma_alpha) {
      os << base::format("%12.4g\n", *rb.sigma_alpha);
    } else {
      os << "           -\n";
    }
  }
}

struct FormationArgs {
  std::string path, json_out, out;
  bool optimize = false, ekf = false;
  std::optional<std::uint64_t> seed;
  std::optional<int> starts;
  std::optional<double> time_limit;
};

void add_formation_options(CLI::App* sub, FormationArgs& a) {
  sub->add_option("project", a.path, "Project file (.json) with a \"formation\" section")->required();
  sub->add_flag("--optimize", a.optimize, "Search the formation with the least trace(P_inf), every pair >= d_min");
  sub->add_option("--seed", a.seed, "Seed of the formation search (default: the project's, else 1)")
      ->check(whole_number);
  sub->add_option("--starts", a.starts, "Number of multistart seeds (default: the project's, else 16 + 8 N)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--time-limit", a.time_limit,
                  "--optimize: stop after this many seconds with the best formation so far (default "
                  "formation.optimizer.time_limit_s; 0: none, within the work limit)")
      ->check(CLI::Range(0.0, 86400.0));
  sub->add_flag("--ekf", a.ekf, "Also run the team's EKF (003 Fig. 2) and compare trace(P_k) with trace(P_inf)");
  sub->add_option("-o,--output", a.out, "Write the project (with the optimized formation) here, atomically");
  sub->add_option("--json", a.json_out, "Write the result (waymark_formation 1) here; '-' for stdout");
}

// The project's formation section with the command line's settings over it, the work of what was asked
// checked before anything is printed.
formation::FormationSection formation_section(const FormationArgs& a, const project::Project& p) {
  if (!p.formation) throw Error(a.path + ": the project has no \"formation\" section");
  formation::FormationSection section = *p.formation;
  formation::validate_section(section, a.path);
  if (a.optimize) {
    if (a.seed) section.optimizer.seed = *a.seed;
    if (a.starts) section.optimizer.starts = *a.starts;
    if (a.time_limit) section.optimizer.time_limit_s = *a.time_limit;
  }
  if (a.ekf) formation::check_ekf_work(section.team.size(), section.ekf);
  if (a.optimize) try {
      formation::check_optimize_work(section.team.size(), section.optimizer);
    } catch (const Error& e) {
      // A limit given on the command line is named as the option the user typed.
      const std::string what = e.what(), key = "/formation/optimizer/time_limit_s";
      if (!a.time_limit || what.rfind(key, 0) != 0) throw;
      throw Error("--time-limit" + what.substr(key.size()));
    }
  return section;
}

// Replaces the section's team by the optimized one; prints it and how it compares with the one given.
formation::SteadyState optimize_and_print(std::ostream& os, formation::FormationSection& section,
                                          const std::optional<formation::SteadyState>& given,
                                          const base::CancelToken* cancel) {
  formation::Team& team = section.team;
  const auto opt = formation::optimize_formation(team, section.optimizer, {}, cancel);
  team = opt.team;
  formation::SteadyState result = formation::steady_state(team);
  os << base::format("optimized (seed %llu, %d starts, %d evaluations, %.2f s), closest pair %.4f m:\n",
                     static_cast<unsigned long long>(section.optimizer.seed), opt.starts, opt.evaluations, opt.seconds,
                     opt.min_distance);
  print_formation(os, team, result);
  if (given) {
    os << base::format("trace(P_inf) %.6e -> %.6e m^2 (%+.2f %%)\n", given->trace, result.trace,
                       100.0 * (result.trace / given->trace - 1.0));
  }
  return result;
}

void print_ekf_check(std::ostream& os, const formation::Team& team, const formation::EkfCheckOptions& ekf,
                     const base::CancelToken* cancel) {
  char buf[256];
  const auto check = formation::ekf_check(team, ekf, cancel);
  std::snprintf(buf, sizeof buf,
                "EKF check (%d steps, seed %llu): trace(P_k) settles at %.6e m^2, trace(P_inf) %.6e m^2 (%+.2f %%); "
                "mean squared error %.6e m^2\n",
                ekf.steps, static_cast<unsigned long long>(ekf.seed), check.settled_trace, check.trace_P_inf,
                100.0 * check.relative_difference, check.settled_squared_error);
  os << buf;
}

int run_formation(const FormationArgs& a) {
  base::allow_in_place(a.path);  // -o may be the project itself, like every writer of a project
  claim_outputs({{"-o", a.out}, {"--json", a.json_out}});
  const InterruptToCancel interrupt;
  auto loaded = load_project_reporting(a.path);
  auto& p = loaded.project;
  formation::FormationSection section = formation_section(a, p);
  std::ostream& os = a.json_out == "-" ? std::cerr : std::cout;
  formation::Team& team = section.team;
  os << base::format("formation: %d robots, RPMG %s, V_o %.3g m/s, phi_o %.3g deg, dt %.3g s, d_min %.3g m\n",
                     team.size(), formation::preset_name(team.rpmg.preset).c_str(), team.motion.V_o,
                     model::rad_to_deg(team.motion.phi_o), team.motion.dt, team.d_min);

  std::optional<formation::SteadyState> given;
  try {
    given = formation::steady_state(team);
  } catch (const Error& e) {
    if (!a.optimize) throw;
    std::cerr << "note: the formation as given: " << e.what() << "\n";
  }
  if (given) {
    os << (a.optimize ? "as given:\n" : "");
    print_formation(os, team, *given);
  }
  formation::SteadyState result = given ? *given : formation::SteadyState{};
  if (a.optimize) result = optimize_and_print(os, section, given, interrupt.token());
  if (a.ekf) print_ekf_check(os, team, section.ekf, interrupt.token());
  if (!a.json_out.empty()) write_json_output(a.json_out, formation::formation_result_json(team, result));
  if (!a.out.empty()) {
    p.formation = section;
    project::save_project(p, a.out);
    std::cerr << "wrote " << a.out << "\n";
  }
  return exit_ok;
}

}  // namespace

void register_formation(CLI::App& app) {
  auto* sub =
      app.add_subcommand("formation", "003: steady-state covariance of a robot team in formation, optimized formation");
  auto a = std::make_shared<FormationArgs>();
  add_formation_options(sub, *a);
  add_command(app, sub, [a]() { return run_formation(*a); });
}

}  // namespace waymark::app
