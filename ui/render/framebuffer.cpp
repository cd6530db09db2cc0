#include "ui/render/framebuffer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "ui/render/gl.hpp"
#include "ui/render/render_error.hpp"

namespace waymark::render {
namespace {

void check_complete(const char* what, int w, int h) {
  const GLenum s = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (s == GL_FRAMEBUFFER_COMPLETE) return;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "the OpenGL driver could not make a %dx%d %s image (framebuffer status 0x%x; most often out of "
                "memory): use a smaller --size",
                w, h, what, static_cast<unsigned>(s));
  throw RenderError(buf);
}

unsigned make_color_buffer(int w, int h, int samples) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  if (samples > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  return rb;
}

}  // namespace

Framebuffer::Framebuffer(int width, int height, int samples) : width_(width), height_(height) {
  GLint max_size = 0, max_samples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (width <= 0 || height <= 0 || width > max_size || height > max_size)
    throw RenderError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is outside what this OpenGL driver renders (1 to " + std::to_string(max_size) + ")");
  samples_ = samples > 1 ? std::min(samples, std::max(1, static_cast<int>(max_samples))) : 1;
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  color_ = make_color_buffer(width, height, 1);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  check_complete("colour", width, height);
  if (samples_ > 1) {
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    msaa_color_ = make_color_buffer(width, height, samples_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
    check_complete("multisampled", width, height);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Framebuffer::~Framebuffer() {
  if (msaa_fbo_) glDeleteFramebuffers(1, &msaa_fbo_);
  if (msaa_color_) glDeleteRenderbuffers(1, &msaa_color_);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &color_);
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : fbo_);
  glViewport(0, 0, width_, height_);
}

Image Framebuffer::read() const {
  if (samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgba.resize(static_cast<size_t>(width_) * height_ * 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    throw RenderError("reading the framebuffer back failed: GL error 0x" + std::to_string(e));
  // GL's rows run bottom-up; images run top-down.
  const size_t row = static_cast<size_t>(width_) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < height_ / 2; ++y) {
    auto* a = img.rgba.data() + y * row;
    auto* b = img.rgba.data() + (height_ - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  return img;
}

}  // namespace waymark::render
