#include "ui/panels/state.hpp"

namespace waymark::editor {

void notify(EditorState& s, std::string text, bool error) {
  s.message = std::move(text);
  s.message_is_error = error;
  s.message_generation = s.doc.generation();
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

}  // namespace waymark::editor
