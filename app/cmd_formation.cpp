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

}  // namespace

void register_formation(CLI::App& app) {
  auto* sub =
      app.add_subcommand("formation", "003: steady-state covariance of a robot team in formation, optimized formation");
  struct Options {
    std::string path, json_out, out;
    bool optimize = false, ekf = false;
    std::optional<std::uint64_t> seed;
    std::optional<int> starts;
    std::optional<double> time_limit;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("project", o->path, "Project file (.json) with a \"formation\" section")->required();
  sub->add_flag("--optimize", o->optimize, "Search the formation with the least trace(P_inf), every pair >= d_min");
  sub->add_option("--seed", o->seed, "Seed of the formation search (default: the project's, else 1)")
      ->check(whole_number);
  sub->add_option("--starts", o->starts, "Number of multistart seeds (default: the project's, else 16 + 8 N)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--time-limit", o->time_limit,
                  "--optimize: stop after this many seconds with the best formation so far (default "
                  "formation.optimizer.time_limit_s; 0: none, within the work limit)")
      ->check(CLI::Range(0.0, 86400.0));
  sub->add_flag("--ekf", o->ekf, "Also run the team's EKF (003 Fig. 2) and compare trace(P_k) with trace(P_inf)");
  sub->add_option("-o,--output", o->out, "Write the project (with the optimized formation) here, atomically");
  sub->add_option("--json", o->json_out, "Write the result (waymark_formation 1) here; '-' for stdout");
  add_command(app, sub, [o]() {
    base::allow_in_place(o->path);  // -o may be the project itself, like every writer of a project
    claim_outputs({{"-o", o->out}, {"--json", o->json_out}});
    const InterruptToCancel interrupt;
    auto loaded = load_project_reporting(o->path);
    auto& p = loaded.project;
    if (!p.formation) throw Error(o->path + ": the project has no \"formation\" section");
    formation::FormationSection section = *p.formation;
    formation::validate_section(section, o->path);
    if (o->optimize) {
      if (o->seed) section.optimizer.seed = *o->seed;
      if (o->starts) section.optimizer.starts = *o->starts;
      if (o->time_limit) section.optimizer.time_limit_s = *o->time_limit;
    }
    // The work of what was asked, before anything is printed.
    if (o->ekf) formation::check_ekf_work(section.team.size(), section.ekf);
    if (o->optimize) try {
        formation::check_optimize_work(section.team.size(), section.optimizer);
      } catch (const Error& e) {
        // A limit given on the command line is named as the option the user typed.
        const std::string what = e.what(), key = "/formation/optimizer/time_limit_s";
        if (!o->time_limit || what.rfind(key, 0) != 0) throw;
        throw Error("--time-limit" + what.substr(key.size()));
      }
    std::ostream& os = o->json_out == "-" ? std::cerr : std::cout;
    formation::Team& team = section.team;
    char buf[256];
    os << base::format("formation: %d robots, RPMG %s, V_o %.3g m/s, phi_o %.3g deg, dt %.3g s, d_min %.3g m\n",
                       team.size(), formation::preset_name(team.rpmg.preset).c_str(), team.motion.V_o,
                       model::rad_to_deg(team.motion.phi_o), team.motion.dt, team.d_min);

    std::optional<formation::SteadyState> given;
    try {
      given = formation::steady_state(team);
    } catch (const Error& e) {
      if (!o->optimize) throw;
      std::cerr << "note: the formation as given: " << e.what() << "\n";
    }
    if (given) {
      os << (o->optimize ? "as given:\n" : "");
      print_formation(os, team, *given);
    }
    formation::SteadyState result = given ? *given : formation::SteadyState{};
    if (o->optimize) {
      const auto opt = formation::optimize_formation(team, section.optimizer, {}, interrupt.token());
      team = opt.team;
      result = formation::steady_state(team);
      os << base::format("optimized (seed %llu, %d starts, %d evaluations, %.2f s), closest pair %.4f m:\n",
                         static_cast<unsigned long long>(section.optimizer.seed), opt.starts, opt.evaluations,
                         opt.seconds, opt.min_distance);
      print_formation(os, team, result);
      if (given) {
        os << base::format("trace(P_inf) %.6e -> %.6e m^2 (%+.2f %%)\n", given->trace, result.trace,
                           100.0 * (result.trace / given->trace - 1.0));
      }
    }
    if (o->ekf) {
      const auto check = formation::ekf_check(team, section.ekf, interrupt.token());
      std::snprintf(
          buf, sizeof buf,
          "EKF check (%d steps, seed %llu): trace(P_k) settles at %.6e m^2, trace(P_inf) %.6e m^2 (%+.2f %%); "
          "mean squared error %.6e m^2\n",
          section.ekf.steps, static_cast<unsigned long long>(section.ekf.seed), check.settled_trace, check.trace_P_inf,
          100.0 * check.relative_difference, check.settled_squared_error);
      os << buf;
    }
    if (!o->json_out.empty()) write_json_output(o->json_out, formation::formation_result_json(team, result));
    if (!o->out.empty()) {
      p.formation = section;
      project::save_project(p, o->out);
      std::cerr << "wrote " << o->out << "\n";
    }
    return exit_ok;
  });
}

}  // namespace waymark::app
