#pragma once
// Autosave to a recovery file every 30 s while there are unsaved changes. The file is removed on save and
// on a clean quit, so finding one at start-up means the last session ended without either: a crash.
#include <filesystem>
#include <optional>
#include <string>

#include "core/project/project.hpp"
#include "ui/document/document.hpp"

namespace waymark::document {

struct Recovery {
  project::Project project;
  std::filesystem::path original_path;  // empty: it was never saved
  std::string saved_at;                 // local time, for the prompt
};

class Autosave {
 public:
  explicit Autosave(std::filesystem::path file, double interval_s = 30.0)
      : file_(std::move(file)), interval_s_(interval_s) {}

  // Call every frame with a monotonic clock; writes when dirty, changed since the last write and due.
  // Returns true when it wrote. Write errors are kept for the status bar, never thrown.
  bool tick(double now_s, const Document& doc);
  void clear();  // after a save or a clean quit
  const std::filesystem::path& file() const { return file_; }
  const std::string& last_error() const { return error_; }

  static std::optional<Recovery> find(const std::filesystem::path& file);

 private:
  std::filesystem::path file_;
  double interval_s_;
  double last_write_s_ = -1.0;
  std::uint64_t written_revision_ = 0;
  std::string error_;
};

std::filesystem::path default_recovery_path();

}  // namespace waymark::document
