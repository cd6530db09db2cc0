#include "core/scene/view.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/base/error.hpp"

namespace waymark::scene {
namespace {

bool parse_double(std::string_view s, double& out) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (s.empty()) return false;
  // std::from_chars for double: exact and locale-independent.
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

}  // namespace

Eigen::Vector4d View::world_rect() const {
  const Eigen::Vector2d a = to_world({0.0, static_cast<double>(height)});
  const Eigen::Vector2d b = to_world({static_cast<double>(width), 0.0});
  return {a.x(), a.y(), b.x(), b.y()};
}

View View::fit(const Eigen::Vector4d& rect, int width, int height, double margin_px, double reserve_right_px) {
  View v;
  v.width = width;
  v.height = height;
  const double uw = std::max(1.0, width - 2.0 * margin_px - reserve_right_px);
  const double uh = std::max(1.0, height - 2.0 * margin_px);
  const double dx = std::max(rect[2] - rect[0], 1e-6), dy = std::max(rect[3] - rect[1], 1e-6);
  v.px_per_m = std::min(uw / dx, uh / dy);
  // Centre the rectangle in the usable area (left of the reserved strip).
  const double usable_cx = margin_px + 0.5 * uw;
  const Eigen::Vector2d rc(0.5 * (rect[0] + rect[2]), 0.5 * (rect[1] + rect[3]));
  v.centre = {rc.x() - (usable_cx - 0.5 * width) / v.px_per_m, rc.y()};
  return v;
}

View View::at_scale(const Eigen::Vector4d& rect, double px_per_m, int width, int height, double reserve_right_px) {
  View v;
  v.width = width;
  v.height = height;
  v.px_per_m = px_per_m;
  const double usable_cx = 0.5 * std::max(1.0, width - reserve_right_px);
  const Eigen::Vector2d rc(0.5 * (rect[0] + rect[2]), 0.5 * (rect[1] + rect[3]));
  v.centre = {rc.x() - (usable_cx - 0.5 * width) / px_per_m, rc.y()};
  return v;
}

ViewSpec parse_view_spec(std::string_view s) {
  if (s == "fit" || s.empty()) return {};
  std::vector<double> v;
  while (true) {
    const auto comma = s.find(',');
    double d = 0.0;
    if (!parse_double(s.substr(0, comma), d)) break;
    v.push_back(d);
    if (comma == std::string_view::npos) {
      s = {};
      break;
    }
    s = s.substr(comma + 1);
  }
  if (v.size() != 4 || !s.empty() || !(v[2] > v[0]) || !(v[3] > v[1]))
    throw Error("--view: expected 'fit' or 'x0,y0,x1,y1' in metres with x1 > x0 and y1 > y0");
  return {false, Eigen::Vector4d(v[0], v[1], v[2], v[3])};
}

Eigen::Vector2i parse_size(std::string_view s) {
  const auto x = s.find_first_of("xX");
  int w = 0, h = 0;
  bool ok = x != std::string_view::npos;
  if (ok) {
    auto r1 = std::from_chars(s.data(), s.data() + x, w);
    auto r2 = std::from_chars(s.data() + x + 1, s.data() + s.size(), h);
    ok = r1.ec == std::errc() && r1.ptr == s.data() + x && r2.ec == std::errc() && r2.ptr == s.data() + s.size();
  }
  if (!ok || w < 16 || h < 16 || w > 16384 || h > 16384)
    throw Error("--size: expected WxH in pixels, each from 16 to 16384 (e.g. 1920x1080), got '" + std::string(s) + "'");
  check_pixels({w, h}, "--size");
  return {w, h};
}

void check_pixels(const Eigen::Vector2i& size, const std::string& what) {
  const long long pixels = static_cast<long long>(size.x()) * size.y();
  if (pixels <= max_image_pixels) return;
  char buf[240];
  std::snprintf(buf, sizeof buf,
                ": %dx%d is %.0f megapixels, more than the %.0f (8192x8192) an image may have; for a print "
                "at this size export a PDF or SVG",
                size.x(), size.y(), pixels / 1e6, max_image_pixels / 1e6);
  throw Error(what + buf);
}

}  // namespace waymark::scene
