#pragma once
// An offscreen framebuffer: a multisampled colour buffer (MSAA) resolved into a single-sampled one,
// then read back. Needs a current GL context; the editor's screenshot uses it as well.
#include "ui/render/image.hpp"

namespace waymark::render {

class Framebuffer {
 public:
  // samples <= 1: no multisampling; clamped to what the driver offers. Throws RenderError.
  Framebuffer(int width, int height, int samples);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // Binds it as the draw target with a matching viewport.
  void bind() const;
  // Resolves the samples and reads the pixels (top row first).
  Image read() const;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  int width_, height_, samples_;
  unsigned msaa_fbo_ = 0, msaa_color_ = 0;  // when samples_ > 1
  unsigned fbo_ = 0, color_ = 0;            // resolve target, read back from
};

}  // namespace waymark::render
