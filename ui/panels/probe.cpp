#include "ui/panels/probe.hpp"

#include <imgui.h>

namespace waymark::panels {
namespace {
ItemRecorder& recorder() {
  static ItemRecorder r;  // the UI thread's alone
  return r;
}
}  // namespace

void set_item_recorder(ItemRecorder r) { recorder() = std::move(r); }

void record_item(const std::string& name) {
  if (!recorder()) return;
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  recorder()(name, {a.x, a.y, b.x, b.y});
}

}  // namespace waymark::panels
