#pragma once
// The editor's own input queue (issue 33). Dear ImGui 1.86 has none: its GLFW backend writes each event
// straight into io, so at 100-300 ms a frame a key tapped within one frame is down and up before ImGui
// looks (a quick Ctrl+Z did nothing), and a press followed by a move is seen at the end of the move (the
// marker under the press was missed). The window's GLFW callbacks push events here instead, and each
// frame takes the events up to the first that would undo a change the frame already holds: a release of
// what was pressed, any key release after a key press (the press is seen with the keys held when it
// happened), a second button change, a move or scroll after a button change, the release of a
// button held through a move of this frame. A tap or a
// press-and-move in one slow frame then acts over the next frames as it would at 60 fps.
#include <imgui.h>

#include <array>
#include <deque>

namespace waymark::editor {

struct InputEvent {
  enum class Kind { key, button, move, scroll, character, leave, unfocus };  // unfocus: every key and button up
  Kind kind = Kind::move;
  int code = 0;  // GLFW key, mouse button (0..4) or the character
  bool down = false;
  float x = 0.0f, y = 0.0f;  // move: the cursor in window coordinates; scroll: the offsets
};

class InputQueue {
 public:
  // Consecutive moves are one (the last): a drag at 300 ms a frame queues no backlog.
  void push(const InputEvent& e);
  // One frame's events into io (after the backend's NewFrame, before ImGui::NewFrame): the mouse, buttons,
  // keys, modifiers, wheel and characters as of the last event taken.
  void apply(ImGuiIO& io);
  bool empty() const { return q_.empty(); }
  size_t size() const { return q_.size(); }

 private:
  std::deque<InputEvent> q_;
  std::array<bool, 512> keys_{};  // io.KeysDown's size in 1.86
  std::array<bool, 5> buttons_{};
  ImVec2 pos_{-FLT_MAX, -FLT_MAX};
};

}  // namespace waymark::editor
