#include "ui/editor/input_queue.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <set>

namespace waymark::editor {

void InputQueue::push(const InputEvent& e) {
  if (e.kind == InputEvent::Kind::move && !q_.empty() && q_.back().kind == InputEvent::Kind::move) {
    q_.back() = e;
    return;
  }
  q_.push_back(e);
}

void InputQueue::apply(ImGuiIO& io) {
  std::set<int> keys_changed;
  bool button_changed = false, moved = false, key_pressed = false;
  float wheel = 0.0f, wheel_h = 0.0f;
  while (!q_.empty()) {
    const InputEvent& e = q_.front();
    using K = InputEvent::Kind;
    if (e.kind == K::key) {
      if (e.code < 0 || e.code >= static_cast<int>(keys_.size())) {
        q_.pop_front();
        continue;
      }
      // A key pressed this frame is seen with the keys held as it went down: a release after it waits (xdotool
      // lets go of Ctrl before Z, in the same instant; in one frame Ctrl+Z was a plain Z).
      if (keys_changed.count(e.code) || button_changed || (key_pressed && !e.down)) break;
      keys_[e.code] = e.down;
      keys_changed.insert(e.code);
      key_pressed = key_pressed || e.down;
    } else if (e.kind == K::button) {
      const bool held = e.code >= 0 && e.code < static_cast<int>(buttons_.size()) && buttons_[e.code];
      // A drag's move is seen before its release, and a move before the press that follows it: ImGui 1.86
      // presses the item it found hovered, so the pointer must arrive a frame first (a tab clicked on
      // arrival was missed).
      if (button_changed || (moved && (e.down || held))) break;
      if (e.code >= 0 && e.code < static_cast<int>(buttons_.size())) buttons_[e.code] = e.down;
      button_changed = true;
    } else if (e.kind == K::move || e.kind == K::leave) {
      if (button_changed) break;  // the press is seen where it happened, the move a frame later
      pos_ = e.kind == K::leave ? ImVec2(-FLT_MAX, -FLT_MAX) : ImVec2(e.x, e.y);
      moved = true;
    } else if (e.kind == K::scroll) {
      if (button_changed) break;
      wheel_h += e.x;
      wheel += e.y;
    } else if (e.kind == K::unfocus) {
      // The window lost the keyboard: what was held is released (GLFW may never send those releases).
      if (button_changed || !keys_changed.empty()) break;
      keys_.fill(false);
      buttons_.fill(false);
      button_changed = true;
    } else if (e.kind == K::character) {
      if (e.code > 0 && e.code < 0x10000) io.AddInputCharacter(static_cast<unsigned>(e.code));
    }
    q_.pop_front();
  }
  io.MousePos = pos_;
  for (size_t i = 0; i < buttons_.size(); ++i) io.MouseDown[i] = buttons_[i];
  for (size_t k = 0; k < keys_.size(); ++k) io.KeysDown[k] = keys_[k];
  io.KeyCtrl = keys_[GLFW_KEY_LEFT_CONTROL] || keys_[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = keys_[GLFW_KEY_LEFT_SHIFT] || keys_[GLFW_KEY_RIGHT_SHIFT];
  io.KeyAlt = keys_[GLFW_KEY_LEFT_ALT] || keys_[GLFW_KEY_RIGHT_ALT];
  io.KeySuper = keys_[GLFW_KEY_LEFT_SUPER] || keys_[GLFW_KEY_RIGHT_SUPER];
  io.MouseWheel += wheel;
  io.MouseWheelH += wheel_h;
}

}  // namespace waymark::editor
