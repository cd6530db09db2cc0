// waymark formation: not built yet (registers nothing).
#include "app/commands.hpp"

namespace waymark::app {
void register_formation(CLI::App&) {}
}  // namespace waymark::app
