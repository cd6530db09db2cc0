#include "ui/render/texture_cache.hpp"

#include <cstdint>

#include "ui/render/gl.hpp"

namespace waymark::render {

TextureCache::~TextureCache() {
  for (auto& [key, e] : entries_) glDeleteTextures(1, &e.id);
}

ImTextureID TextureCache::get(const std::shared_ptr<const scene::Pixels>& pixels) {
  if (!pixels || pixels->width <= 0 || pixels->height <= 0) return nullptr;
  // Pixels that are gone free their texture (and their address may be reused by new pixels).
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (it->second.pixels.expired()) {
      glDeleteTextures(1, &it->second.id);
      it = entries_.erase(it);
    } else {
      ++it;
    }
  }
  auto& e = entries_[pixels.get()];
  if (e.id == 0) {
    e.pixels = pixels;
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    glGenTextures(1, &e.id);
    glBindTexture(GL_TEXTURE_2D, e.id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, pixels->width, pixels->height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 pixels->rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);  // a whole hall on screen shows the plan much smaller than it is
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
  }
  return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(e.id));
}

}  // namespace waymark::render
