#include "ui/panels/dialog.hpp"

#include <imgui.h>

#include <algorithm>

#include "ui/panels/probe.hpp"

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

Answer two_ways_or_cancel(const char* first, const char* first_item, const char* second, const char* second_item) {
  const bool a = ImGui::Button(first);
  record_item(first_item);
  ImGui::SameLine();
  const bool b = ImGui::Button(second);
  record_item(second_item);
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel");
  return a ? Answer::first : b ? Answer::second : cancel ? Answer::cancel : Answer::none;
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
