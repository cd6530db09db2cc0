#pragma once
// The canvas drawn once and shown many times: its draw list is rendered into a texture only when the scene,
// the view or the canvas size changed, and every other frame copies that texture to the screen. On a
// software renderer a scene of a thousand ellipses costs tens of milliseconds to rasterise and a copy
// almost nothing, so the editor keeps its frame rate while the Monte Carlo results stream in.
//
// Both steps run inside ImGui_ImplOpenGL3_RenderDrawData as draw callbacks: the render in the background
// draw list (drawn first, and holding nothing else, so the nested RenderDrawData cannot disturb vertex data
// the outer one still needs), the copy in the canvas window's draw list where the canvas sits.
#include <imgui.h>

#include <cstdint>

namespace waymark::render {

class CanvasCache {
 public:
  CanvasCache() = default;
  ~CanvasCache();  // frees the GL objects on the current context
  CanvasCache(const CanvasCache&) = delete;
  CanvasCache& operator=(const CanvasCache&) = delete;

  // Whether the texture holds the picture of `key` at this rectangle; false: call begin() and redraw.
  bool holds(std::uint64_t key, ImVec2 origin, ImVec2 size) const;
  // Starts a redraw: the returned list takes the canvas's primitives in screen coordinates, as the window's
  // list would. `clear` fills the texture first. Between ImGui::NewFrame and ImGui::Render.
  ImDrawList* begin(std::uint64_t key, ImVec2 origin, ImVec2 size, ImU32 clear);
  // Shows the texture at its rectangle in `dl` (renders it first if begin() was called this frame).
  void show(ImDrawList* dl);
  // Shows the last picture stretched onto [lo, hi] (screen coordinates, may reach past the canvas), the
  // rest of the canvas cleared: what a pan or zoom shows until the redraw once the view has settled.
  void show_moved(ImDrawList* dl, ImVec2 lo, ImVec2 hi);
  bool has_picture() const { return valid_ && w_ > 0; }

  std::uint64_t renders() const { return renders_; }  // how many times the texture was redrawn

 private:
  static void render_callback(const ImDrawList*, const ImDrawCmd* cmd);
  static void copy_callback(const ImDrawList*, const ImDrawCmd* cmd);
  static void moved_callback(const ImDrawList*, const ImDrawCmd* cmd);
  void render();
  void copy() const;
  void copy_moved() const;
  void ensure_target(int w, int h);

  ImDrawList* list_ = nullptr;
  bool pending_ = false;
  std::uint64_t key_ = 0;
  bool valid_ = false;
  ImVec2 origin_{0, 0}, size_{0, 0};
  ImVec2 scale_{1, 1};  // framebuffer pixels per ImGui unit when last drawn
  ImU32 clear_ = 0;
  ImVec2 moved_lo_{0, 0}, moved_hi_{0, 0};
  unsigned fbo_ = 0, texture_ = 0;
  int w_ = 0, h_ = 0;
  std::uint64_t renders_ = 0;
};

}  // namespace waymark::render
