// One marker geometry for every sink: the same scene drawn through GL (the editor, PNG) and through cairo
// (SVG, PDF) gives symbols of the same extent, centred on the same pixel.
#include <cairo.h>
#include <gtest/gtest.h>

#include <numbers>

#include "core/scene/marker_geometry.hpp"
#include "core/sheet/cairo_sink.hpp"
#include "render/render_fixture.hpp"

using namespace waymark;

namespace {

constexpr int W = 240, H = 80;

// The box of the pixels darker than mid-grey: x0, y0, x1, y1 (inclusive), or empty when there are none.
struct Box {
  int x0 = W, y0 = H, x1 = -1, y1 = -1;
  double cx() const { return 0.5 * (x0 + x1); }
  double cy() const { return 0.5 * (y0 + y1); }
  int w() const { return x1 - x0 + 1; }
  int h() const { return y1 - y0 + 1; }
};

template <class Dark>
Box dark_box(int x_from, int x_to, const Dark& dark) {
  Box b;
  for (int y = 0; y < H; ++y)
    for (int x = x_from; x < x_to; ++x)
      if (dark(x, y)) b = {std::min(b.x0, x), std::min(b.y0, y), std::max(b.x1, x), std::max(b.y1, y)};
  return b;
}

std::vector<scene::Item> symbols() {
  std::vector<scene::Item> items;
  const scene::MarkerShape shapes[] = {scene::MarkerShape::triangle, scene::MarkerShape::arrow,
                                       scene::MarkerShape::square, scene::MarkerShape::cross};
  for (int k = 0; k < 4; ++k) {
    scene::Marker m;
    m.space = scene::Space::screen;
    m.position = {30.0 + 60.0 * k, 40.0};
    m.shape = shapes[k];
    m.size = 40.0f;
    m.angle = std::numbers::pi / 2;  // the arrow points up the page
    m.fill = scene::rgb(0, 0, 0);
    items.push_back(m);
  }
  return items;
}

}  // namespace

TEST(MarkerSinks, GlAndCairoDrawTheSameSymbols) {
  scene::Scene s;
  s.layers.push_back({scene::LayerId::landmarks, symbols()});
  const auto view = scene::View::fit({0, 0, 1, 1}, W, H);
  const auto gl = test::headless_renderer().render(s, view);

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  sheet::draw_items(cr, s.layers[0].items, view);
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  auto cairo_dark = [&](int x, int y) { return data[y * stride + x * 4 + 1] < 128; };  // BGRx: green
  auto gl_dark = [&](int x, int y) { return gl.at(x, y).g < 128; };

  for (int k = 0; k < 4; ++k) {
    const Box a = dark_box(60 * k, 60 * k + 60, gl_dark), b = dark_box(60 * k, 60 * k + 60, cairo_dark);
    ASSERT_GT(a.w(), 0) << "symbol " << k;
    ASSERT_GT(b.w(), 0) << "symbol " << k;
    EXPECT_NEAR(a.w(), b.w(), 2) << "symbol " << k;
    EXPECT_NEAR(a.h(), b.h(), 2) << "symbol " << k;
    EXPECT_NEAR(a.cx(), b.cx(), 1.5) << "symbol " << k;
    EXPECT_NEAR(a.cy(), b.cy(), 1.5) << "symbol " << k;
  }
  // And both agree with the geometry: the triangle spans 40 px tall circumscribed, 0.75 * 40 tall.
  const Box tri = dark_box(0, 60, gl_dark);
  EXPECT_NEAR(tri.h(), 30, 2);
  EXPECT_NEAR(tri.w(), 40 * std::sqrt(3.0) / 2, 2);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
}
