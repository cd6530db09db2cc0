#pragma once
// The in-app open / save-as dialog's state (file_browser.cpp draws it).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ui/document/file_list.hpp"

namespace waymark::panels {

struct FileBrowser {
  bool open = false;
  bool saving = false;  // save-as: a name field; open: pick a file
  std::filesystem::path directory;
  std::vector<document::FileEntry> entries;
  char name[256] = {};
  std::string error;
  // Picking a path for another dialog (floor plan, export) instead of opening or saving the project.
  std::string title;
  std::function<void(const std::filesystem::path&)> on_pick;  // null: the project's own open / save as
  std::function<void()> on_cancel;
  std::vector<std::string> extensions{".json"};  // what it lists (lower case); empty: every file
};

}  // namespace waymark::panels
