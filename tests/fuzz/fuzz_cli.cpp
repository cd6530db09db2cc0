// libFuzzer target: the command line's argument parser (every subcommand, option and validator of the
// real app). The input is split into words at NUL and newline; parsing must accept them or refuse them
// with a CLI11 error, never crash or throw anything else. Nothing is run.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/commands.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words(1);
  for (std::size_t i = 0; i < size && words.size() <= 64; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\0' || c == '\n')
      words.emplace_back();
    else
      words.back() += c;
  }
  CLI::App app{"waymark"};
  waymark::app::register_all(app);
  std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11 takes them in reverse order
  try {
    app.parse(reversed);
  } catch (const CLI::Error&) {
  } catch (...) {
    std::abort();
  }
  return 0;
}
