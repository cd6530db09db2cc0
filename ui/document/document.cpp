#include "ui/document/document.hpp"

#include "core/base/error.hpp"
#include "core/project/project_file.hpp"

namespace waymark::document {

project::Project blank_project() {
  project::Project p;
  p.name = "Untitled";
  p.robot = model::reference_profile();
  p.bounds = {0.0, 0.0, 10.0, 8.0};
  return p;
}

Document::Document() : project_(blank_project()) {}

Document::Document(project::Project p, std::filesystem::path path) : project_(std::move(p)), path_(std::move(path)) {}

std::string Document::title() const {
  std::string t = project_.name.empty() ? "Untitled" : project_.name;
  if (!path_.empty()) t += " - " + path_.filename().string();
  if (dirty()) t += " *";
  return t;
}

bool Document::same(const project::Project& a, const project::Project& b) const {
  // The file's form is the definition of "equal" that matters to the user (and covers every field).
  return project::to_json(a) == project::to_json(b);
}

void Document::edit(std::string_view name, const std::function<void(project::Project&)>& change,
                    std::string merge_key) {
  project::Project next = project_;
  change(next);
  if (same(next, project_)) return;
  const bool merge = merge_open_ && !merge_key.empty() && !undo_.empty() && undo_.back().merge_key == merge_key;
  if (merge) {
    Command& c = undo_.back();
    c.after = next;
    c.selection_after = selection;
    c.state_after = next_state_++;
    state_ = c.state_after;
  } else {
    Command c;
    c.name = std::string(name);
    c.merge_key = std::move(merge_key);
    c.before = project_;
    c.after = next;
    c.selection_before = c.selection_after = selection;
    c.state_before = state_;
    c.state_after = next_state_++;
    state_ = c.state_after;
    undo_.push_back(std::move(c));
    while (undo_.size() > limit_) undo_.pop_front();
    merge_open_ = !undo_.back().merge_key.empty();
  }
  redo_.clear();
  project_ = std::move(next);
  ++revision_;
}

bool Document::undo() {
  if (undo_.empty()) return false;
  Command c = std::move(undo_.back());
  undo_.pop_back();
  project_ = c.before;
  selection = c.selection_before;
  state_ = c.state_before;
  redo_.push_back(std::move(c));
  merge_open_ = false;
  ++revision_;
  return true;
}

bool Document::redo() {
  if (redo_.empty()) return false;
  Command c = std::move(redo_.back());
  redo_.pop_back();
  project_ = c.after;
  selection = c.selection_after;
  state_ = c.state_after;
  undo_.push_back(std::move(c));
  merge_open_ = false;
  ++revision_;
  return true;
}

void Document::reset(project::Project p, std::filesystem::path path, bool clean) {
  project_ = std::move(p);
  path_ = std::move(path);
  undo_.clear();
  redo_.clear();
  merge_open_ = false;
  selection = {};
  state_ = next_state_++;
  saved_state_ = clean ? state_ : 0;
  ++revision_;
  ++generation_;
}

void Document::new_project() { reset(blank_project(), {}, true); }

void Document::open(const std::filesystem::path& path) {
  auto loaded = project::load_project(path);  // throws before anything changes
  reset(std::move(loaded.project), path, true);
}

void Document::save() {
  if (path_.empty()) throw Error("the project has no file yet: use Save as");
  project::save_project(project_, path_);
  saved_state_ = state_;
}

void Document::save_as(const std::filesystem::path& path) {
  // A project still called "Untitled" takes its file's name, as the plans it prints carry the name.
  if (project_.name.empty() || project_.name == "Untitled") {
    const std::string stem = path.stem().string();
    edit("Name the project", [&](project::Project& p) { p.name = stem; });
  }
  project::save_project(project_, path);
  path_ = path;
  saved_state_ = state_;
}

void Document::restore(project::Project p, std::filesystem::path original_path) {
  reset(std::move(p), std::move(original_path), false);
}

}  // namespace waymark::document
