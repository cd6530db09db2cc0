#pragma once
// The directory listing behind the in-app file browser (no desktop portal needed). No ImGui here.
#include <filesystem>
#include <string>
#include <vector>

namespace waymark::document {

struct FileEntry {
  std::string name;
  bool directory = false;
};

// Directories first, then files ending in `extension` (empty: all), each sorted by name; hidden entries
// (leading dot) left out; unreadable directories give an empty list.
// Folders first, then the files whose extension (any case) is one of `extensions`; all files when empty.
std::vector<FileEntry> list_directory(const std::filesystem::path& dir,
                                      const std::vector<std::string>& extensions = {".json"});

}  // namespace waymark::document
