// waymark: the command line (subcommands) and the editor start-up.
#include <iostream>
#include <vector>

#include "app/commands.hpp"
#include "core/error.hpp"

namespace waymark::app {
namespace {
std::vector<std::pair<CLI::App*, Runner>>& runners() {
  static std::vector<std::pair<CLI::App*, Runner>> r;
  return r;
}
}  // namespace

void add_command(CLI::App&, CLI::App* sub, Runner run) { runners().emplace_back(sub, std::move(run)); }

}  // namespace waymark::app

int main(int argc, char** argv) {
  using namespace waymark::app;
  CLI::App app{"Waymark: where to put landmarks so a robot stays on its path, and how to arrange a robot team."};
  app.set_version_flag("--version", std::string("waymark ") + WAYMARK_VERSION);
  app.require_subcommand(0, 1);
  register_analyze(app);
  register_place(app);
  register_compare(app);
  register_validate(app);
  register_formation(app);
  register_render(app);
  register_export(app);
  register_editor(app);
  register_facility(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e, std::cout, std::cerr) == 0 ? exit_ok : exit_usage;
  }
  try {
    for (auto& [sub, run] : runners())
      if (sub->parsed()) return run();
    // No subcommand: the main job.
    for (auto& [sub, run] : runners())
      if (sub->get_name() == "editor") return run();
    std::cerr << app.help();
    return exit_usage;
  } catch (const waymark::Error& e) {
    std::cerr << "waymark: " << e.what() << "\n";
    return exit_error;
  } catch (const std::exception& e) {
    std::cerr << "waymark: internal error: " << e.what() << "\n";
    return exit_error;
  }
}
