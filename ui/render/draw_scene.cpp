#include "ui/render/draw_scene.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/scene/geometry.hpp"
#include "core/scene/marker_geometry.hpp"
#include "ui/render/fonts.hpp"
#include "ui/render/gl.hpp"
#include "ui/render/texture_cache.hpp"

namespace waymark::render {
namespace {

ImU32 faded(scene::Color c, float alpha) {
  const int a = static_cast<int>(std::lround(c.a * std::clamp(alpha, 0.0f, 1.0f)));
  return IM_COL32(c.r, c.g, c.b, a);
}

// Segments for a curve of this on-screen radius: as few as keep the chord within 0.3 px of the true curve
// (sagitta r (1 - cos(pi / n))), 8 to 360. Vertex count is what the software renderer pays for.
int segments(double radius_px) {
  constexpr double tolerance_px = 0.3;
  if (radius_px <= tolerance_px) return 8;
  const double n = std::numbers::pi / std::acos(1.0 - tolerance_px / radius_px);
  return std::clamp(static_cast<int>(std::ceil(n)), 8, 360);
}

using scene::Point;
using scene::Space;

struct Painter {
  ImDrawList* dl;
  const scene::View& view;
  const DrawOptions& o;
  std::vector<ImVec2> buf;  // reused between primitives

  ImU32 col(scene::Color c) const { return faded(c, o.alpha); }
  ImVec2 map(const Point& p, Space s) const {
    if (s == Space::screen) return {o.origin.x + static_cast<float>(p.x()), o.origin.y + static_cast<float>(p.y())};
    const Eigen::Vector2d q = view.to_pixel(p);
    return {o.origin.x + static_cast<float>(q.x()), o.origin.y + static_cast<float>(q.y())};
  }
  // Whether a pixel-space box [lo, hi] can touch the viewport (culling far-off primitives).
  bool visible(ImVec2 lo, ImVec2 hi) const {
    return hi.x >= o.origin.x && hi.y >= o.origin.y && lo.x <= o.origin.x + view.width &&
           lo.y <= o.origin.y + view.height;
  }

  void stroke_path(bool closed, const scene::Stroke& s) {
    if (!scene::visible(s.color) || s.width <= 0 || buf.size() < 2) return;
    dl->AddPolyline(buf.data(), static_cast<int>(buf.size()), col(s.color), closed ? ImDrawFlags_Closed : 0, s.width);
  }

  void operator()(const scene::Polyline& l) {
    buf.clear();
    for (const auto& p : l.points) buf.push_back(map(p, l.space));
    stroke_path(l.closed, l.stroke);
  }

  static bool convex(const std::vector<ImVec2>& v) {
    int sign = 0;
    const size_t n = v.size();
    for (size_t i = 0; i < n; ++i) {
      const ImVec2 a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
      const float z = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
      if (std::abs(z) < 1e-6f) continue;
      const int s = z > 0 ? 1 : -1;
      if (sign && s != sign) return false;
      sign = s;
    }
    return true;
  }

  void operator()(const scene::Polygon& p) {
    buf.clear();
    for (const auto& q : p.points) buf.push_back(map(q, p.space));
    if (buf.size() < 3) return;
    if (scene::visible(p.fill)) {
      if (convex(buf)) {
        dl->AddConvexPolyFilled(buf.data(), static_cast<int>(buf.size()), col(p.fill));  // AA edges
      } else {
        for (const auto& t : p.triangles) dl->AddTriangleFilled(buf[t[0]], buf[t[1]], buf[t[2]], col(p.fill));
      }
    }
    stroke_path(true, p.outline);
  }

  void ellipse(const Point& centre_px, double a_px, double b_px, double angle_screen, scene::Color fill,
               const scene::Stroke& outline) {
    const ImVec2 lo(static_cast<float>(centre_px.x() - a_px), static_cast<float>(centre_px.y() - a_px));
    const ImVec2 hi(static_cast<float>(centre_px.x() + a_px), static_cast<float>(centre_px.y() + a_px));
    if (!visible(lo, hi)) return;
    const int n = segments(a_px);
    buf.clear();
    const double ca = std::cos(angle_screen), sa = std::sin(angle_screen);
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * std::numbers::pi * i / n;
      const double u = a_px * std::cos(t), v = b_px * std::sin(t);
      buf.emplace_back(static_cast<float>(centre_px.x() + ca * u - sa * v),
                       static_cast<float>(centre_px.y() + sa * u + ca * v));
    }
    const bool line = scene::visible(outline.color) && outline.width > 0;
    if (scene::visible(fill)) {
      // Under an outline the fill's anti-aliased fringe is hidden anyway: skip its extra triangles.
      const ImDrawListFlags flags = dl->Flags;
      if (line) dl->Flags &= ~ImDrawListFlags_AntiAliasedFill;
      dl->AddConvexPolyFilled(buf.data(), n, col(fill));
      dl->Flags = flags;
    }
    if (!line) return;
    // Whole-pixel widths let ImGui draw the outline from its baked line texture: 2 vertices a point, not 4.
    const scene::Stroke whole{outline.color, std::max(1.0f, std::round(outline.width))};
    stroke_path(true, whole);
  }

  void operator()(const scene::Ellipse& e) {
    const ImVec2 c = map(e.centre, Space::world);
    const double s = view.px_per_m;
    // World angles turn counter-clockwise with y up; on screen y points down.
    ellipse(Point(c.x, c.y), e.semi_major * s, e.semi_minor * s, -e.angle, e.fill, e.outline);
  }

  void operator()(const scene::Circle& ci) {
    const ImVec2 c = map(ci.centre, ci.space);
    const double r = ci.space == Space::world ? ci.radius * view.px_per_m : ci.radius;
    ellipse(Point(c.x, c.y), r, r, 0.0, ci.fill, ci.outline);
  }

  void operator()(const scene::Marker& m) {
    const ImVec2 c = map(m.position, m.space);
    if (!visible({c.x - m.size, c.y - m.size}, {c.x + m.size, c.y + m.size})) return;
    draw_marker(dl, m, c, o.alpha);
  }

  void operator()(const scene::Picture& pic) {
    std::array<ImVec2, 4> q;
    for (int i = 0; i < 4; ++i) q[i] = map(pic.corners[i], Space::world);
    const ImTextureID tex = o.textures ? o.textures->get(pic.pixels) : nullptr;
    if (!tex) {
      dl->AddQuad(q[0], q[1], q[2], q[3], col(scene::rgb(150, 150, 150)), 1.0f);
      return;
    }
    const int a = static_cast<int>(std::lround(255.0f * std::clamp(pic.opacity * o.alpha, 0.0f, 1.0f)));
    dl->AddImageQuad(tex, q[0], q[1], q[2], q[3], ImVec2(0, 0), ImVec2(1, 0), ImVec2(1, 1), ImVec2(0, 1),
                     IM_COL32(255, 255, 255, a));
  }

  void operator()(const scene::Text& t) {
    if (t.text.empty() || t.size <= 0) return;
    ImFont* font = pick_font(t.size);
    const char* b = t.text.data();
    const char* e = b + t.text.size();
    const ImVec2 size = font->CalcTextSizeA(t.size, FLT_MAX, 0.0f, b, e);
    ImVec2 p = map(t.position, t.space);
    p.x += t.offset.x();
    p.y += t.offset.y();
    using A = scene::Anchor;
    const int col_i = (t.anchor == A::top || t.anchor == A::centre || t.anchor == A::bottom)              ? 1
                      : (t.anchor == A::top_right || t.anchor == A::right || t.anchor == A::bottom_right) ? 2
                                                                                                          : 0;
    const int row_i = (t.anchor == A::left || t.anchor == A::centre || t.anchor == A::right)                 ? 1
                      : (t.anchor == A::bottom_left || t.anchor == A::bottom || t.anchor == A::bottom_right) ? 2
                                                                                                             : 0;
    p.x -= 0.5f * col_i * size.x;
    p.y -= 0.5f * row_i * size.y;
    // Whole pixels keep glyph edges crisp.
    p.x = std::round(p.x);
    p.y = std::round(p.y);
    if (!visible(p, {p.x + size.x, p.y + size.y})) return;
    if (scene::visible(t.background)) {
      // Small labels (marker numbers, by the thousand on a site) get square halos: a rounded one is an
      // anti-aliased polygon of some thirty points, which took the site's markers 25 ms to draw instead of 15.
      const float pad = std::max(2.0f, 0.18f * t.size);
      const float rounding = t.size >= 14.0f ? 0.25f * t.size : 0.0f;
      dl->AddRectFilled({p.x - pad, p.y - 0.5f * pad}, {p.x + size.x + pad, p.y + size.y + 0.5f * pad},
                        col(t.background), rounding);
    }
    dl->AddText(font, t.size, p, col(t.color), b, e);
  }
};

// Runs inside ImGui_ImplOpenGL3_RenderDrawData with its scissor test on; every later command sets its own
// scissor rectangle, so nothing needs restoring.
void clear_callback(const ImDrawList*, const ImDrawCmd* cmd) {
  const ImDrawData* dd = ImGui::GetDrawData();
  if (!dd) return;
  const ImVec2 s = dd->FramebufferScale;
  const float fb_h = dd->DisplaySize.y * s.y;
  const ImVec4 r = cmd->ClipRect;
  const int x0 = static_cast<int>(std::floor((r.x - dd->DisplayPos.x) * s.x));
  const int y0 = static_cast<int>(std::floor((r.y - dd->DisplayPos.y) * s.y));
  const int x1 = static_cast<int>(std::ceil((r.z - dd->DisplayPos.x) * s.x));
  const int y1 = static_cast<int>(std::ceil((r.w - dd->DisplayPos.y) * s.y));
  if (x1 <= x0 || y1 <= y0) return;
  const auto c = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(cmd->UserCallbackData));
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, static_cast<int>(fb_h) - y1, x1 - x0, y1 - y0);
  glClearColor((c & 0xFF) / 255.0f, ((c >> 8) & 0xFF) / 255.0f, ((c >> 16) & 0xFF) / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

}  // namespace

void draw_marker(ImDrawList* dl, const scene::Marker& m, ImVec2 centre, float alpha) {
  const auto g = scene::marker_geometry(m, {centre.x, centre.y});
  const bool fill = scene::visible(g.fill);
  const bool line = scene::visible(g.outline.color) && g.outline.width > 0;
  const ImU32 fc = faded(g.fill, alpha), lc = faded(g.outline.color, alpha);
  const float w = g.outline.width;
  std::vector<ImVec2> pts;
  for (const auto& p : g.points) pts.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  switch (g.kind) {
    case scene::MarkerGeometry::Kind::polygon:
      if (fill) {
        // As for ellipses: under an opaque outline of a pixel or more the fill's anti-aliased fringe is
        // hidden anyway.
        const ImDrawListFlags flags = dl->Flags;
        if (line && w >= 1.0f && g.outline.color.a == 255 && alpha >= 1.0f)
          dl->Flags &= ~ImDrawListFlags_AntiAliasedFill;
        dl->AddConvexPolyFilled(pts.data(), static_cast<int>(pts.size()), fc);
        dl->Flags = flags;
      }
      if (line) dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), lc, ImDrawFlags_Closed, w);
      break;
    case scene::MarkerGeometry::Kind::circle: {
      const ImVec2 c(static_cast<float>(g.centre.x()), static_cast<float>(g.centre.y()));
      const float r = static_cast<float>(g.radius);
      if (fill) dl->AddCircleFilled(c, r, fc, segments(r));
      if (line) dl->AddCircle(c, r, lc, segments(r), w);
      break;
    }
    case scene::MarkerGeometry::Kind::strokes:
      if (line)
        for (size_t i = 0; i + 1 < pts.size(); i += 2) dl->AddLine(pts[i], pts[i + 1], lc, w);
      break;
  }
}

void add_clear(ImDrawList* dl, ImVec2 lo, ImVec2 hi, scene::Color color) {
  dl->PushClipRect(lo, hi, true);
  const std::uintptr_t packed = IM_COL32(color.r, color.g, color.b, 255);
  dl->AddCallback(clear_callback, reinterpret_cast<void*>(packed));
  dl->PopClipRect();
}

void draw_layer(ImDrawList* dl, const scene::Layer& layer, const scene::View& view, const DrawOptions& options) {
  Painter painter{dl, view, options, {}};
  for (const auto& item : layer.items) std::visit(painter, item);
}

void draw_scene(ImDrawList* dl, const scene::Scene& s, const scene::View& view, const DrawOptions& options) {
  const ImVec2 lo = options.origin;
  const ImVec2 hi(lo.x + static_cast<float>(view.width), lo.y + static_cast<float>(view.height));
  dl->PushClipRect(lo, hi, true);
  if (options.background) {
    const auto& c = s.background;
    if (c.a == 255 && options.alpha >= 1.0f)
      add_clear(dl, lo, hi, c);
    else
      dl->AddRectFilled(lo, hi, IM_COL32(c.r, c.g, c.b, static_cast<int>(c.a * options.alpha)));
  }
  Painter painter{dl, view, options, {}};
  for (const auto& layer : s.layers)
    for (const auto& item : layer.items) std::visit(painter, item);
  dl->PopClipRect();
}

}  // namespace waymark::render
