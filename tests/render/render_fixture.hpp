#pragma once
// One headless renderer (EGL) shared by the render tests: starting GL costs more than a frame.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "core/scene/color.hpp"
#include "ui/render/offscreen.hpp"

namespace waymark::test {

inline render::OffscreenRenderer& headless_renderer() {
  static std::unique_ptr<render::OffscreenRenderer> r = [] {
    render::RenderOptions o;
    o.backend = render::Backend::egl;  // CI has no display and no GPU: Mesa's surfaceless EGL
    return std::make_unique<render::OffscreenRenderer>(o);
  }();
  return *r;
}

inline int channel_distance(scene::Color a, scene::Color b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

}  // namespace waymark::test
