// waymark place: not built yet (registers nothing).
#include "app/commands.hpp"

namespace waymark::app {
void register_place(CLI::App&) {}
}  // namespace waymark::app
