#include "ui/document/file_list.hpp"

#include <algorithm>
#include <cctype>

namespace waymark::document {

std::vector<FileEntry> list_directory(const std::filesystem::path& dir, const std::vector<std::string>& extensions) {
  std::vector<FileEntry> out;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code ec2;
    const bool is_dir = it->is_directory(ec2);
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!is_dir && !extensions.empty() && std::find(extensions.begin(), extensions.end(), ext) == extensions.end())
      continue;
    out.push_back({name, is_dir});
  }
  std::sort(out.begin(), out.end(), [](const FileEntry& a, const FileEntry& b) {
    return a.directory != b.directory ? a.directory : a.name < b.name;
  });
  return out;
}

}  // namespace waymark::document
