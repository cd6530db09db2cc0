#pragma once
// What the File menu's dialogs share: the modal's frame, its error line, a Browse button that hands the
// modal to the file browser and back, and the project file a dialog's paths are relative to.
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <imgui.h>

#include "ui/panels/panels.hpp"

namespace waymark::panels {

// Opens the modal while its dialog is open; true until close_and_end.
bool begin_dialog(const char* title, bool open);
// A Close button after the dialog's action (unless a task is running), then the popup's end, closing it
// when the dialog was closed by either.
void close_and_end(bool& open, bool busy);
void error_line(const std::string& e);

// A question's answer: two ways on, or Cancel. `first_item`, `second_item`: the names the UI tests press.
enum class Answer { none, first, second, cancel };
Answer two_ways_or_cancel(const char* first, const char* first_item, const char* second, const char* second_item);
// The project's file, or "untitled.json" in the working folder for a project never saved.
std::filesystem::path project_file(const EditorState& s);
bool has_extension(const std::filesystem::path& p, const std::vector<std::string>& lower_case_extensions);

// One modal at a time: the dialog closes for the browser and comes back when the pick is done or cancelled.
template <std::size_t N>
void browse(EditorState& s, bool& dialog_open, char (&path)[N], const char* title, bool saving,
            std::vector<std::string> extensions = {}) {
  dialog_open = false;
  ImGui::CloseCurrentPopup();
  pick_file(
      s, title, saving, path,
      [&dialog_open, &path](const std::filesystem::path& p) {
        std::snprintf(path, N, "%s", p.string().c_str());
        dialog_open = true;
      },
      [&dialog_open] { dialog_open = true; }, std::move(extensions));
}

// The dialog's file field with its Browse button.
template <std::size_t N>
void file_field(EditorState& s, bool& dialog_open, char (&path)[N], const char* title, bool saving,
                std::vector<std::string> extensions = {}) {
  ImGui::InputText("File", path, N);
  ImGui::SameLine();
  if (ImGui::Button("Browse...")) browse(s, dialog_open, path, title, saving, std::move(extensions));
}

}  // namespace waymark::panels
