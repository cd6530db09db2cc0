// Headless rendering through EGL: real pixels of real scenes.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/estimation/analysis.hpp"
#include "core/project/project_file.hpp"
#include "core/scene/build.hpp"
#include "core/scene/geometry.hpp"
#include "render_fixture.hpp"

#include "support/examples.hpp"
#include "support/t4_fixture.hpp"

using namespace waymark;
using namespace waymark::scene;
using waymark::test::channel_distance;
using waymark::test::headless_renderer;

namespace {

using test_support::t4_with_landmarks;

long count_not(const render::Image& img, Color bg) {
  long n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += channel_distance(img.at(x, y), bg) > 8;
  return n;
}

}  // namespace

TEST(RenderPixels, EveryExampleHeadlessWithBackgroundCorners) {
  int rendered = 0;
  for (const auto& entry : std::filesystem::directory_iterator(waymark::test_support::examples_dir)) {
    if (entry.path().extension() != ".json") continue;
    const auto p = project::load_project(entry.path()).project;
    const auto a = estimation::analyze(p);
    const auto in = input_from_project(p, &a);
    const auto layers = LayerSet::defaults();
    const View v = default_view(in, layers, {}, 960, 540);
    const auto s = build_scene(in, v, layers);
    const auto img = headless_renderer().render(s, v);
    ASSERT_EQ(img.width, 960) << entry.path();
    ASSERT_EQ(img.height, 540) << entry.path();
    for (auto [x, y] : {std::pair{0, 0}, {959, 0}, {0, 539}, {959, 539}})
      EXPECT_EQ(img.at(x, y), s.background) << entry.path() << " corner " << x << "," << y;
    // The hall, paths, ellipses and text put real ink on the page.
    EXPECT_GT(count_not(img, s.background), 960L * 540 / 100) << entry.path();
    ++rendered;
  }
  EXPECT_GE(rendered, 15);
}

TEST(RenderPixels, LandmarkColourAtItsWorldPosition) {
  const auto p = t4_with_landmarks();
  const auto a = estimation::analyze(p);
  const auto in = input_from_project(p, &a);
  const auto layers = LayerSet::defaults();
  const View v = default_view(in, layers, {}, 1280, 720);
  const auto s = build_scene(in, v, layers);
  const auto img = headless_renderer().render(s, v);
  const Color landmark = rgb(20, 20, 20);  // build_detail.hpp's landmark colour
  for (const auto& l : p.landmarks) {
    const Eigen::Vector2d px = v.to_pixel(l.position());
    const int x = static_cast<int>(px.x()), y = static_cast<int>(px.y());
    EXPECT_LE(channel_distance(img.at(x, y), landmark), 6) << l.id << " at pixel " << x << "," << y;
  }
}

TEST(RenderPixels, EllipseOutlineCrossesTheExpectedRows) {
  // A real a-priori ellipse of T4, zoomed so that it spans about 300 px; only that ellipse is drawn.
  const auto p = t4_with_landmarks();
  const auto a = estimation::analyze(p);
  const auto& ta = a.trajectories[0];
  const int t = ta.trajectory.T() / 2;
  const double c = estimation::confidence_scale(p.p_min);
  Ellipse e = covariance_ellipse(ta.trajectory.x[t].head<2>(), ta.apriori.S[t].topLeftCorner<2, 2>(), c);
  e.outline = Stroke{rgb(200, 0, 30), 2.0f};
  Scene s;
  s.layers.push_back({LayerId::ellipses, {e}});
  View v;
  v.width = v.height = 400;
  v.centre = e.centre;
  v.px_per_m = 150.0 / e.semi_major;
  const auto img = headless_renderer().render(s, v);
  // On the vertical line through the centre the outline sits at +-1/sqrt(sin^2/a^2 + cos^2/b^2).
  const double sa = std::sin(e.angle), ca = std::cos(e.angle);
  const double half =
      1.0 / std::sqrt(sa * sa / (e.semi_major * e.semi_major) + ca * ca / (e.semi_minor * e.semi_minor));
  const double half_px = half * v.px_per_m;
  const int cx = 200;
  auto ink_near = [&](double row) {
    for (int y = static_cast<int>(std::floor(row - 2)); y <= static_cast<int>(std::ceil(row + 2)); ++y)
      if (channel_distance(img.at(cx, y), s.background) > 60) return true;
    return false;
  };
  EXPECT_TRUE(ink_near(200.0 - half_px)) << "upper crossing at row " << 200.0 - half_px;
  EXPECT_TRUE(ink_near(200.0 + half_px)) << "lower crossing at row " << 200.0 + half_px;
  // Inside and outside the outline the column is background.
  for (int y = 0; y < 400; ++y) {
    if (std::abs(std::abs(y + 0.5 - 200.0) - half_px) < 4.0) continue;
    EXPECT_EQ(img.at(cx, y), s.background) << "row " << y;
  }
}

TEST(RenderPixels, ImageHasTheRequestedSize) {
  const auto p = t4_with_landmarks();
  const auto in = input_from_project(p, nullptr);
  for (auto [w, h] : {std::pair{320, 200}, {1001, 333}}) {
    const View v = View::fit(p.bounds, w, h, 10);
    const auto img = headless_renderer().render(build_scene(in, v, LayerSet::defaults()), v);
    EXPECT_EQ(img.width, w);
    EXPECT_EQ(img.height, h);
    EXPECT_EQ(img.rgba.size(), static_cast<size_t>(w) * h * 4);
  }
}

TEST(RenderPixels, SameInputGivesTheSameImage) {
  const auto p = t4_with_landmarks();
  const auto a = estimation::analyze(p);
  const auto in = input_from_project(p, &a);
  const auto layers = LayerSet::all();
  const View v = default_view(in, layers, {}, 800, 600);
  const auto s = build_scene(in, v, layers);
  const auto first = headless_renderer().render(s, v);
  const auto other = headless_renderer().render(s, View::fit(p.bounds, 640, 480));  // another size between
  (void)other;
  const auto second = headless_renderer().render(s, v);
  EXPECT_TRUE(first.rgba == second.rgba);
}

TEST(RenderPixels, LayersChangeThePicture) {
  const auto p = t4_with_landmarks();
  const auto a = estimation::analyze(p);
  const auto in = input_from_project(p, &a);
  const View v = View::fit(p.bounds, 500, 500, 10);
  const auto bare = headless_renderer().render(build_scene(in, v, parse_layers("floorplan")), v);
  const auto full = headless_renderer().render(build_scene(in, v, parse_layers("floorplan,ellipses")), v);
  EXPECT_GT(count_not(full, rgb(255, 255, 255)), count_not(bare, rgb(255, 255, 255)) + 1000);
}
