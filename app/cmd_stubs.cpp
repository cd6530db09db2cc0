// Subcommands not built yet register nothing.
#include "app/commands.hpp"

namespace waymark::app {
void register_place(CLI::App&) {}
void register_compare(CLI::App&) {}
void register_validate(CLI::App&) {}
void register_formation(CLI::App&) {}
void register_render(CLI::App&) {}
void register_editor(CLI::App&) {}
}  // namespace waymark::app
