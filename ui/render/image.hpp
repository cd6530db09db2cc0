#pragma once
// An RGBA8 image read back from a framebuffer, top row first.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/scene/color.hpp"

namespace waymark::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4

  scene::Color at(int x, int y) const {
    const auto* p = &rgba[(static_cast<size_t>(y) * width + x) * 4];
    return scene::rgb(p[0], p[1], p[2], p[3]);
  }
};

// PNG through stb_image_write, written atomically (a temporary file renamed over `path`).
// Throws waymark::Error when encoding or writing fails.
void write_png(const Image& img, const std::filesystem::path& path);

}  // namespace waymark::render
