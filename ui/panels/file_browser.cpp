#include <imgui.h>

#include <cstdio>
#include <utility>

#include "ui/document/file_list.hpp"
#include "ui/panels/panels.hpp"

namespace waymark::panels {

void open_file_browser(panels::EditorState& s, bool saving) {
  auto& b = s.browser;
  b.open = true;
  b.saving = saving;
  b.error.clear();
  b.title = saving ? "Save project as" : "Open project";
  b.on_pick = nullptr;
  b.on_cancel = nullptr;
  std::error_code ec;
  if (!s.doc.path().empty())
    b.directory = std::filesystem::absolute(s.doc.path(), ec).parent_path();
  else if (!s.settings.last_directory.empty())
    b.directory = s.settings.last_directory;
  else
    b.directory = std::filesystem::current_path(ec);
  b.extensions = {".json"};
  b.entries = document::list_directory(b.directory, b.extensions);
  std::snprintf(b.name, sizeof b.name, "%s",
                s.doc.path().empty() ? "project.json" : s.doc.path().filename().string().c_str());
}

void pick_file(panels::EditorState& s, std::string title, bool saving, const std::filesystem::path& start,
               std::function<void(const std::filesystem::path&)> done, std::function<void()> cancelled,
               std::vector<std::string> extensions) {
  open_file_browser(s, saving);
  auto& b = s.browser;
  b.extensions = std::move(extensions);
  b.entries = document::list_directory(b.directory, b.extensions);
  b.title = std::move(title);
  b.on_pick = std::move(done);
  b.on_cancel = std::move(cancelled);
  std::error_code ec;
  if (!start.empty() && std::filesystem::is_directory(std::filesystem::absolute(start, ec).parent_path(), ec)) {
    b.directory = std::filesystem::absolute(start, ec).parent_path();
    b.entries = document::list_directory(b.directory, b.extensions);
  }
  std::snprintf(b.name, sizeof b.name, "%s", start.filename().string().c_str());
}

void draw_file_browser(panels::EditorState& s) {
  auto& b = s.browser;
  const char* title = b.title.c_str();
  if (b.open && !ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  ImGui::SetNextWindowSize(ImVec2(560 * s.ui_scale, 440 * s.ui_scale), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title, nullptr)) return;
  ImGui::TextWrapped("%s", b.directory.string().c_str());
  if (!b.extensions.empty()) {
    std::string shown;
    for (const auto& e : b.extensions) shown += (shown.empty() ? "" : " ") + e;
    ImGui::TextDisabled("showing %s", shown.c_str());
  }
  auto go = [&](const std::filesystem::path& d) {
    b.directory = d.lexically_normal();
    b.entries = document::list_directory(b.directory, b.extensions);
  };
  if (ImGui::Button("Up")) go(b.directory.parent_path());
  ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 2.5f), true);
  for (const auto& e : b.entries) {
    const std::string label = (e.directory ? "[dir] " : "      ") + e.name;
    if (ImGui::Selectable(label.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick)) {
      if (e.directory) {
        go(b.directory / e.name);
        break;
      }
      std::snprintf(b.name, sizeof b.name, "%s", e.name.c_str());
    }
  }
  ImGui::EndChild();
  ImGui::SetNextItemWidth(-160 * s.ui_scale);
  const bool enter = ImGui::InputText("##name", b.name, sizeof b.name, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  const bool ok = ImGui::Button(b.saving ? "Save" : "Open") || enter;
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel");
  if (!b.error.empty()) ImGui::TextColored(ImVec4(0.85f, 0.1f, 0.1f, 1), "%s", b.error.c_str());
  if (ok && b.name[0]) {
    std::filesystem::path target = b.directory / b.name;
    if (b.saving && !b.on_pick && target.extension().empty()) target += ".json";
    try {
      const bool picking = static_cast<bool>(b.on_pick);
      if (picking) {
        const auto pick = std::exchange(b.on_pick, nullptr);
        b.on_cancel = nullptr;
        pick(target);
      } else if (b.saving) {
        s.doc.save_as(target);
        if (s.autosave) s.autosave->clear();
        panels::notify(s, "saved " + target.string());
      } else {
        panels::open_project(s, target);
      }
      if (!picking) document::add_recent(s.settings, target);
      s.settings.last_directory = b.directory.string();
      b.open = false;
      ImGui::CloseCurrentPopup();
    } catch (const std::exception& e) {
      b.error = e.what();  // shown in the dialog; the document is unchanged
    }
  }
  if (cancel || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    b.open = false;
    b.on_pick = nullptr;
    if (auto f = std::exchange(b.on_cancel, nullptr)) f();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace waymark::panels
