#include "ui/panels/dialog.hpp"

#include <imgui.h>

#include <algorithm>

namespace waymark::panels {

bool begin_dialog(const char* title, bool open) {
  if (open && !ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  return ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
}

void close_and_end(bool& open, bool busy) {
  if (!busy) {
    ImGui::SameLine();
    if (ImGui::Button("Close")) open = false;
  }
  if (!open) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void error_line(const std::string& e) {
  if (!e.empty()) ImGui::TextColored(ImVec4(0.85f, 0.1f, 0.1f, 1), "%s", e.c_str());
}

std::filesystem::path project_file(const EditorState& s) {
  std::error_code ec;
  return s.doc.path().empty() ? std::filesystem::current_path(ec) / "untitled.json" : s.doc.path();
}

bool has_extension(const std::filesystem::path& p, const std::vector<std::string>& lower_case_extensions) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::find(lower_case_extensions.begin(), lower_case_extensions.end(), e) != lower_case_extensions.end();
}

}  // namespace waymark::panels
