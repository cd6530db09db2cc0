// waymark compare: not built yet (registers nothing).
#include "app/commands.hpp"

namespace waymark::app {
void register_compare(CLI::App&) {}
}  // namespace waymark::app
