#include "ui/panels/state.hpp"

namespace waymark::panels {

void StatusMessage::set(std::string t, bool is_error, std::uint64_t doc_generation, std::uint64_t doc_revision) {
  text = std::move(t);
  error = is_error;
  generation = doc_generation;
  revision = doc_revision;
  shown_s = -1.0;
}

void StatusMessage::expire(std::uint64_t doc_generation, std::uint64_t doc_revision, double now_s) {
  if (text.empty()) return;
  if (shown_s < 0.0) shown_s = now_s;
  const bool stale = revision != doc_revision && generation == doc_generation;
  if (stale || (!error && now_s - shown_s > notice_seconds)) clear();
}

void notify(EditorState& s, std::string text, bool error) {
  s.status.set(std::move(text), error, s.doc.generation(), s.doc.revision());
}

void expire_messages(EditorState& s, double now_s) { s.status.expire(s.doc.generation(), s.doc.revision(), now_s); }

void forget_other_projects_messages(EditorState& s) {
  if (s.seen_generation == s.doc.generation()) return;
  s.seen_generation = s.doc.generation();
  if (s.status.generation != s.doc.generation()) s.status.clear();
  s.profile_error.clear();
  s.floorplan.error.clear();
  s.layout.error.clear();
  s.exporter.error.clear();
  s.exporter.done.clear();
}

void open_project(EditorState& s, const std::filesystem::path& path) {
  s.doc.open(path);
  add_recent(s.settings, path);
  s.settings.last_directory = std::filesystem::absolute(path).parent_path().string();
  s.canvas.fit();
  // A tool armed for the last file does not act on this one.
  s.canvas.tool = canvas::Tool::select;
  s.canvas.active_trajectory = -1;
  s.canvas.polygon.clear();
  s.live.clear_history();
  // The status bar names the file just opened, whichever way it was opened (Open, Open recent, a file given).
  notify(s, "opened " + path.string());
}

}  // namespace waymark::panels
