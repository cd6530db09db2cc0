// waymark: the command line (subcommands) and the editor start-up.
#include <algorithm>
#include <csignal>
#include <iostream>
#include <string>
#include <variant>
#include <vector>

#include "app/commands.hpp"

int main(int argc, char** argv) {
  using namespace waymark::app;
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which every writer reports and cleans up
  // after, instead of killing the process and leaving a temporary behind.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"Waymark: where to put landmarks so a robot stays on its path, and how to arrange a robot team."};
  register_all(app);
  auto args = editor_shorthand(app, argc, argv);
  if (const int* code = std::get_if<int>(&args)) return *code;
  auto& words = std::get<std::vector<std::string>>(args);
  std::reverse(words.begin(), words.end());  // CLI11 takes the arguments in reverse order
  try {
    app.parse(words);
  } catch (const CLI::ParseError& e) {
    return app.exit(e, std::cout, std::cerr) == 0 ? exit_ok : exit_usage;
  }
  return run_parsed(app);
}
