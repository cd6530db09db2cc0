#pragma once
// The document: the project being edited, its file, the dirty flag and undo/redo. Free of ImGui and GL,
// so it is tested without a window.
//
// Every change is a named command. A command keeps the project before and after (a project is a few
// kilobytes, so whole copies are cheaper and safer than hand-written inverses for every edit);
// consecutive edits with the same merge key (a drag) merge into one step until end_merge().
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "core/project/project.hpp"
#include "ui/document/selection.hpp"

namespace waymark::document {

struct Command {
  std::string name;       // "Move waypoint", shown as "Undo Move waypoint"
  std::string merge_key;  // empty: never merges
  project::Project before, after;
  Selection selection_before, selection_after;
  std::uint64_t state_before = 0, state_after = 0;  // ids of the document states, for the dirty flag
};

class Document {
 public:
  static constexpr size_t default_history = 500;  // the issue asks for at least 200 steps

  Document();
  explicit Document(project::Project p, std::filesystem::path path = {});

  const project::Project& project() const { return project_; }
  const std::filesystem::path& path() const { return path_; }
  std::string title() const;  // "name - file.json *"
  bool dirty() const { return state_ != saved_state_; }
  // Increases with every change of the project, undo and redo included: the worker's revision.
  std::uint64_t revision() const { return revision_; }
  // Increases when another project is opened, created or restored (messages about the last one go).
  std::uint64_t generation() const { return generation_; }

  // One undoable step. `change` edits a copy; nothing happens when it leaves the project equal.
  // A non-empty merge_key equal to the last step's (and no end_merge in between) extends that step.
  void edit(std::string_view name, const std::function<void(project::Project&)>& change, std::string merge_key = {});
  void end_merge() { merge_open_ = false; }  // mouse released: the next drag is a new step

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  std::string undo_name() const { return undo_.empty() ? std::string() : undo_.back().name; }
  std::string redo_name() const { return redo_.empty() ? std::string() : redo_.back().name; }
  bool undo();
  bool redo();
  size_t undo_depth() const { return undo_.size(); }
  void set_history_limit(size_t n) { limit_ = n; }

  // File operations; all throw waymark::Error with a message for the user and leave the document as it was.
  void new_project();
  void open(const std::filesystem::path& path);
  void save();  // throws when there is no path yet (the UI asks for one first)
  void save_as(const std::filesystem::path& path);
  // Replaces the project from a recovery file: dirty, with the original path, history cleared.
  void restore(project::Project p, std::filesystem::path original_path);

  Selection selection;

 private:
  void reset(project::Project p, std::filesystem::path path, bool clean);
  bool same(const project::Project& a, const project::Project& b) const;

  project::Project project_;
  std::filesystem::path path_;
  std::deque<Command> undo_, redo_;
  size_t limit_ = default_history;
  bool merge_open_ = false;
  std::uint64_t revision_ = 1;
  std::uint64_t generation_ = 0;
  std::uint64_t state_ = 1, saved_state_ = 1, next_state_ = 2;
};

// A new, empty project: the reference robot, a 10 m x 8 m hall, no trajectories.
project::Project blank_project();

}  // namespace waymark::document
