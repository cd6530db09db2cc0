#pragma once
// Each subcommand registers itself on the CLI11 app and returns the exit code through `run`.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace waymark::app {

// Exit codes: 0 success, 1 bad input or failed computation, 2 usage, 3 the guarantee does not hold
// (validate: p_min fails), 4 rendering failure, 5 validate: not yet decided (more episodes needed);
// asbuilt, before 3: 6 markers carry a code not theirs (swapped or wrong), 7 a code is on two markers the
// plan gives it to one, 8 a marker not in the plan carries a planned code.
enum ExitCode {
  exit_ok = 0,
  exit_error = 1,
  exit_usage = 2,
  exit_guarantee = 3,
  exit_render = 4,
  exit_undecided = 5,
  exit_code_mismatch = 6,
  exit_duplicate_code = 7,
  exit_stray_code = 8
};

using Runner = std::function<int()>;

// A whole number 0..2^64-1 written in decimal digits (a seed): "-1" is refused, not wrapped, and the
// message names the range in words CLI11's numeric validators would print as 309 digits.
inline const CLI::Validator whole_number(
    [](std::string& s) -> std::string {
      const bool digits = !s.empty() && s.size() <= 20 && s.find_first_not_of("0123456789") == std::string::npos;
      if (digits && (s.size() < 20 || s <= "18446744073709551615")) return {};
      return "expected a whole number from 0 to 18446744073709551615, got '" + s + "'";
    },
    "UINT64");

// Registers a subcommand; `run` is called when it was chosen.
void add_command(CLI::App& app, CLI::App* sub, Runner run);
// Every subcommand and --version on `app` (forgetting those of an earlier app).
void register_all(CLI::App& app);
// `waymark FILE [options]` means `waymark editor FILE [options]`: the words to parse, or an exit code when
// the first word is neither a subcommand nor a file.
std::variant<std::vector<std::string>, int> editor_shorthand(const CLI::App& app, int argc, char** argv);
// Runs the subcommand `app` parsed (the editor when none): its exit code, errors printed as messages.
int run_parsed(CLI::App& app);

void register_analyze(CLI::App& app);
void register_place(CLI::App& app);
void register_renumber(CLI::App& app);
void register_compare(CLI::App& app);
void register_validate(CLI::App& app);
void register_formation(CLI::App& app);
void register_render(CLI::App& app);
void register_export(CLI::App& app);
void register_editor(CLI::App& app);
void register_facility(CLI::App& app);  // import-floorplan, asbuilt
void register_import_layout(CLI::App& app);

}  // namespace waymark::app
