#pragma once
// Where a panel drew a control, for the headless UI tests: their harness installs a recorder and presses
// what it was told about. Without a recorder (the editor) nothing is kept and nothing is shared.
#include <array>
#include <functional>
#include <string>

namespace waymark::panels {

using ItemRect = std::array<float, 4>;  // x0, y0, x1, y1 on the screen
using ItemRecorder = std::function<void(const std::string& name, const ItemRect& rect)>;

void set_item_recorder(ItemRecorder recorder);  // null: off
// Reports ImGui's last item under `name`, in the order drawn.
void record_item(const std::string& name);

}  // namespace waymark::panels
