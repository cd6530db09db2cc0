// waymark analyze PROJECT [--json OUT]
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "core/estimation/analysis.hpp"
#include "core/exports/analysis_json.hpp"
#include "core/project/project_file.hpp"

namespace waymark::app {

void register_analyze(CLI::App& app) {
  auto* sub = app.add_subcommand("analyze", "The a-priori guarantee per trajectory: T, length, t_max, worst a_t/d_max");
  struct Options {
    std::string path, json_out;
    bool strict = false;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("project", o->path, "Project file (.json)")->required();
  sub->add_option("--json", o->json_out, "Write the full analysis (waymark_analysis 1) here; '-' for stdout");
  sub->add_flag("--strict", o->strict, "Exit 3 when the guarantee fails on some trajectory");
  add_command(app, sub, [o]() {
    const auto loaded = load_project_reporting(o->path);
    const auto& p = loaded.project;
    const auto analysis = estimation::analyze(p);
    if (!o->json_out.empty()) write_json_output(o->json_out, exports::analysis_json(p, analysis));
    if (o->json_out != "-") print_analysis_summary(std::cout, p, analysis);
    return (o->strict && !analysis.guarantee_holds()) ? exit_guarantee : exit_ok;
  });
}

}  // namespace waymark::app
