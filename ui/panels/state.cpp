#include "ui/panels/state.hpp"

namespace waymark::panels {

void notify(EditorState& s, std::string text, bool error) {
  s.message = std::move(text);
  s.message_is_error = error;
  s.message_generation = s.doc.generation();
  s.message_revision = s.doc.revision();
  s.message_shown_s = -1.0;
}

void expire_messages(EditorState& s, double now_s) {
  if (s.message.empty()) return;
  if (s.message_shown_s < 0.0) s.message_shown_s = now_s;
  const bool stale = s.message_revision != s.doc.revision() && s.message_generation == s.doc.generation();
  if (stale || (!s.message_is_error && now_s - s.message_shown_s > notice_seconds))
    s.message.clear(), s.message_is_error = false;
}

void forget_other_projects_messages(EditorState& s) {
  if (s.seen_generation == s.doc.generation()) return;
  s.seen_generation = s.doc.generation();
  if (s.message_generation != s.doc.generation()) s.message.clear(), s.message_is_error = false;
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
