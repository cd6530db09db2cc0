// waymark compare PROJECT... : 000 Table I, one column per project, one row per method.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/montecarlo_flags.hpp"
#include "app/output.hpp"
#include "app/progress.hpp"
#include "core/jobs/compare.hpp"
#include "core/placement/placement.hpp"

namespace waymark::app {

void register_compare(CLI::App& app) {
  auto* sub = app.add_subcommand("compare", "Landmark counts (and p_MC) of every placement method, as 000 Table I");
  struct Options {
    std::vector<std::string> paths;
    std::string json_out;
    int threads = 0;
    MonteCarloFlags mc;
    bool no_mc = false;
    std::uint64_t seed = 1;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("projects", o->paths, "Project files")->required();
  sub->add_option("--json", o->json_out, "Write the same figures as JSON here; '-' for stdout");
  sub->add_option("--threads", o->threads, "Worker threads (0: all cores)")->check(CLI::Range(0, 4096));
  o->mc.add_to(sub, "1000");
  sub->add_option("--seed", o->seed, "Seed of the random baseline and the Monte Carlo episodes")->check(whole_number);
  sub->add_flag("--no-mc", o->no_mc, "Counts only, no Monte Carlo validation");
  add_command(app, sub, [o]() {
    std::vector<project::Project> projects;
    // Every route drivable before any placement runs, so an error names its file.
    for (const auto& path : o->paths) {
      projects.push_back(load_project_reporting(path).project);
      estimation::linearize_project(projects.back(), nullptr);
    }
    const InterruptToCancel interrupt;
    jobs::CompareOptions opt;
    opt.cancel = interrupt.token();
    opt.threads = o->threads;
    opt.seed = o->seed;
    opt.run_montecarlo = !o->no_mc;
    // The same Monte Carlo settings for every plan: the flags over the defaults, not over any one project's.
    opt.validation = o->mc.apply(project::Project{});
    const auto table = jobs::compare_methods(projects, opt);
    if (!o->json_out.empty()) write_json_output(o->json_out, jobs::compare_json(table));
    if (o->json_out != "-") std::cout << jobs::compare_text(table);
    return exit_ok;
  });
}

}  // namespace waymark::app
