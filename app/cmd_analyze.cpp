// waymark analyze PROJECT [--json OUT] [--ignore-sight]
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "core/estimation/analysis.hpp"
#include "core/estimation/sight_loss.hpp"
#include "core/exports/analysis_json.hpp"
#include "core/project/project_file.hpp"

namespace waymark::app {

void register_analyze(CLI::App& app) {
  auto* sub = app.add_subcommand("analyze", "The a-priori guarantee per trajectory: T, length, t_max, worst a_t/d_max");
  struct Options {
    std::string path, json_out;
    bool strict = false, ignore_sight = false;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("project", o->path, "Project file (.json)")->required();
  sub->add_option("--json", o->json_out, "Write the full analysis (waymark_analysis 1) here; '-' for stdout");
  sub->add_flag("--strict", o->strict, "Exit 3 when the guarantee fails on some trajectory");
  sub->add_flag("--ignore-sight", o->ignore_sight,
                "Analyse as if walls and racks were glass, and print how often the plan then counts a landmark "
                "that an occluder hides");
  add_command(app, sub, [o]() {
    const auto loaded = load_project_reporting(o->path);
    const auto& p = loaded.project;
    estimation::ProjectAnalysis analysis;
    if (o->ignore_sight) {
      const auto loss = estimation::sight_loss(p, &analysis);
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "line of sight ignored: %ld of %ld steps (%.1f%%) count a landmark that an occluder hides; %ld of "
                    "%ld counted sightings (%.1f%%), %d landmarks\n",
                    loss.steps_hidden, loss.steps, loss.steps ? 100.0 * loss.steps_hidden / loss.steps : 0.0,
                    loss.counted_hidden, loss.counted, loss.counted ? 100.0 * loss.counted_hidden / loss.counted : 0.0,
                    loss.landmarks_hidden);
      if (o->json_out != "-") std::cout << buf;
    } else {
      analysis = estimation::analyze(p);
    }
    // The JSON and the summary describe what was analysed: with --ignore-sight, no occluders.
    const std::optional<project::Project> glass =
        o->ignore_sight ? std::optional(estimation::without_occluders(p)) : std::nullopt;
    const project::Project& analysed = glass ? *glass : p;
    if (!o->json_out.empty()) write_json_output(o->json_out, exports::analysis_json(analysed, analysis));
    if (o->json_out != "-") print_analysis_summary(std::cout, analysed, analysis);
    return (o->strict && !analysis.guarantee_holds()) ? exit_guarantee : exit_ok;
  });
}

}  // namespace waymark::app
