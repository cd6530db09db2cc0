#pragma once
// The view: which world rectangle lands on which pixels. One uniform scale (px per m), world y up,
// pixel y down; pixel (i, j) covers [i, i+1) x [j, j+1) of the continuous pixel coordinates.
#include <Eigen/Core>
#include <string>
#include <string_view>

namespace waymark::scene {

struct View {
  Eigen::Vector2d centre{0.0, 0.0};  // world point at the middle of the viewport
  double px_per_m = 50.0;
  int width = 800, height = 600;  // viewport, px

  Eigen::Vector2d to_pixel(const Eigen::Vector2d& w) const {
    return {0.5 * width + (w.x() - centre.x()) * px_per_m, 0.5 * height - (w.y() - centre.y()) * px_per_m};
  }
  Eigen::Vector2d to_world(const Eigen::Vector2d& px) const {
    return {centre.x() + (px.x() - 0.5 * width) / px_per_m, centre.y() - (px.y() - 0.5 * height) / px_per_m};
  }
  // The visible world rectangle x0, y0, x1, y1.
  Eigen::Vector4d world_rect() const;

  // The largest scale that shows `rect` (x0, y0, x1, y1) whole inside the viewport less `margin_px` on
  // every side and `reserve_right_px` on the right (room for a legend), centred in what is left.
  static View fit(const Eigen::Vector4d& rect, int width, int height, double margin_px = 0.0,
                  double reserve_right_px = 0.0);
  // `rect`'s centre at the middle of the usable area at a given scale.
  static View at_scale(const Eigen::Vector4d& rect, double px_per_m, int width, int height,
                       double reserve_right_px = 0.0);
};

// "--view": "fit" or "x0,y0,x1,y1" (metres, x1 > x0, y1 > y0).
struct ViewSpec {
  bool fit = true;
  Eigen::Vector4d rect = Eigen::Vector4d::Zero();
};
// Throws waymark::Error with what was expected.
ViewSpec parse_view_spec(std::string_view s);
// "--size": "WxH", each in 16..16384, at most max_image_pixels in all.
Eigen::Vector2i parse_size(std::string_view s);
// 8192 x 8192: 256 MB of RGBA and about 2 GB while drawing it multisampled.
inline constexpr long long max_image_pixels = 8192LL * 8192LL;
// Throws waymark::Error, starting with `what`, for an image over max_image_pixels.
void check_pixels(const Eigen::Vector2i& size, const std::string& what);

}  // namespace waymark::scene
