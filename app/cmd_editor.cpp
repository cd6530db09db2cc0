// waymark editor: not built yet (registers nothing).
#include "app/commands.hpp"

namespace waymark::app {
void register_editor(CLI::App&) {}
}  // namespace waymark::app
