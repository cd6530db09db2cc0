// The command line's composition: every subcommand registered on one CLI11 app, and what runs the chosen one.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <variant>
#include <vector>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "core/base/cancel.hpp"
#include "core/base/error.hpp"
#include "core/base/input_files.hpp"

namespace waymark::app {
namespace {
std::vector<std::pair<CLI::App*, Runner>>& runners() {
  static std::vector<std::pair<CLI::App*, Runner>> r;
  return r;
}
}  // namespace

void add_command(CLI::App&, CLI::App* sub, Runner run) { runners().emplace_back(sub, std::move(run)); }

namespace {

// Every number an option takes is finite: CLI::Range lets NaN through, as every comparison with it is false.
void refuse_non_finite(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& s) {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (end != s.c_str() && *end == '\0' && !std::isfinite(v)) return "\"" + s + "\" is not a finite number";
        return std::string();
      },
      "", "finite");
  for (CLI::Option* opt : app.get_options())
    if (opt->get_type_name().find("FLOAT") != std::string::npos) opt->check(finite);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) refuse_non_finite(*sub);
}

}  // namespace

void register_all(CLI::App& app) {
  runners().clear();
  app.set_version_flag("--version", std::string("waymark ") + WAYMARK_VERSION);
  app.require_subcommand(0, 1);
  register_analyze(app);
  register_place(app);
  register_renumber(app);
  register_compare(app);
  register_validate(app);
  register_formation(app);
  register_render(app);
  register_export(app);
  register_editor(app);
  register_facility(app);
  register_import_layout(app);
  refuse_non_finite(app);
}

// `waymark FILE [options]`, like any desktop program given a file, means `waymark editor FILE [options]`.
// Returns the arguments to parse, or an exit code when the first word is neither a subcommand nor a file.
std::variant<std::vector<std::string>, int> editor_shorthand(const CLI::App& app, int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0].empty() || args[0][0] == '-') return args;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->check_name(args[0])) return args;
  const std::filesystem::path file = args[0];
  std::error_code ec;
  if (std::filesystem::is_regular_file(file, ec)) {
    args.insert(args.begin(), "editor");
    return args;
  }
  if (std::filesystem::exists(file, ec)) {
    std::cerr << "waymark: " << file.string() << ": not a regular file\n";
    return exit_error;
  }
  const bool looks_like_file = file.has_extension() || file.string().find('/') != std::string::npos;
  if (looks_like_file) {
    std::cerr << "waymark: " << file.string() << ": no such file\n";
    return exit_error;
  }
  std::cerr << "waymark: '" << args[0] << "' is neither a subcommand nor a project file (see 'waymark --help')\n";
  return exit_usage;
}

int run_parsed(CLI::App& app) {
  try {
    for (auto& [sub, run] : runners())
      if (sub->parsed()) {
        // An output never replaces an input (core/base/input_files.hpp); the editor saves what it opened.
        waymark::base::watch_inputs(sub->get_name() != "editor");
        const int code = run();
        // Results go to stdout: a full disk or a closed pipe there is a failed command, not a success.
        std::cout.flush();
        if (!std::cout) throw waymark::Error("writing the results to stdout failed (a full disk or a closed pipe)");
        return code;
      }
    // No subcommand: the main job.
    for (auto& [sub, run] : runners())
      if (sub->get_name() == "editor") return run();
    std::cerr << app.help();
    return exit_usage;
  } catch (const waymark::base::Cancelled&) {
    std::cerr << "waymark: interrupted; nothing was written\n";
    return 130;  // the shell's code for a SIGINT
  } catch (const waymark::Error& e) {
    std::cerr << "waymark: " << with_subject(e.what()) << "\n";
    return exit_error;
  } catch (const std::exception& e) {
    std::cerr << "waymark: internal error: " << e.what() << "\n";
    return exit_error;
  }
}

}  // namespace waymark::app
