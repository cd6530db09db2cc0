// waymark render: not built yet (registers nothing).
#include "app/commands.hpp"

namespace waymark::app {
void register_render(CLI::App&) {}
}  // namespace waymark::app
