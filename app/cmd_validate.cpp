// waymark validate: not built yet (registers nothing).
#include "app/commands.hpp"

namespace waymark::app {
void register_validate(CLI::App&) {}
}  // namespace waymark::app
