#pragma once
// GL textures for the scene's pictures (raster floor plans), made on first use and kept while their pixels
// live. One cache per GL context: textures are not shared between the editor's window and an offscreen
// renderer. Destroy it with its context current.
#include <imgui.h>

#include <map>
#include <memory>

#include "core/scene/primitives.hpp"

namespace waymark::render {

class TextureCache {
 public:
  TextureCache() = default;
  ~TextureCache();
  TextureCache(const TextureCache&) = delete;
  TextureCache& operator=(const TextureCache&) = delete;

  // The texture for these pixels on the current context (uploaded with mipmaps on first use).
  ImTextureID get(const std::shared_ptr<const scene::Pixels>& pixels);
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::weak_ptr<const scene::Pixels> pixels;
    unsigned id = 0;
  };
  std::map<const scene::Pixels*, Entry> entries_;
};

}  // namespace waymark::render
