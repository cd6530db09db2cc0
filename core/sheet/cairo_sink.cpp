#include "core/sheet/cairo_sink.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/scene/marker_geometry.hpp"

namespace waymark::sheet {
namespace {

using scene::Point;
using scene::Space;

void set_color(cairo_t* cr, scene::Color c) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

Point to_page(const scene::View& v, const Point& p, Space s) { return s == Space::world ? v.to_pixel(p) : p; }

// Fill, then outline, of the current path (kept between the two).
void paint(cairo_t* cr, scene::Color fill, const scene::Stroke& outline) {
  if (scene::visible(fill)) {
    set_color(cr, fill);
    if (scene::visible(outline.color))
      cairo_fill_preserve(cr);
    else
      cairo_fill(cr);
  }
  if (scene::visible(outline.color)) {
    set_color(cr, outline.color);
    cairo_set_line_width(cr, outline.width);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void path(cairo_t* cr, const std::vector<Point>& pts, const scene::View& v, Space s, bool closed) {
  cairo_new_path(cr);
  for (size_t i = 0; i < pts.size(); ++i) {
    const Point q = to_page(v, pts[i], s);
    if (i == 0)
      cairo_move_to(cr, q.x(), q.y());
    else
      cairo_line_to(cr, q.x(), q.y());
  }
  if (closed) cairo_close_path(cr);
}

void draw(cairo_t* cr, const scene::Polyline& l, const scene::View& v) {
  if (l.points.size() < 2) return;
  path(cr, l.points, v, l.space, l.closed);
  paint(cr, scene::none, l.stroke);
}

void draw(cairo_t* cr, const scene::Polygon& g, const scene::View& v) {
  if (g.points.size() < 3) return;
  path(cr, g.points, v, g.space, true);
  paint(cr, g.fill, g.outline);
}

void draw(cairo_t* cr, const scene::Ellipse& e, const scene::View& v) {
  const Point c = v.to_pixel(e.centre);
  const double a = e.semi_major * v.px_per_m, b = e.semi_minor * v.px_per_m;
  if (!(a > 0) || !(b > 0)) return;
  cairo_save(cr);
  cairo_translate(cr, c.x(), c.y());
  cairo_rotate(cr, -e.angle);  // page y points down: counter-clockwise in the world is clockwise here
  cairo_scale(cr, a, b);
  cairo_new_path(cr);
  cairo_arc(cr, 0, 0, 1, 0, 2 * std::numbers::pi);
  cairo_restore(cr);  // the path stays; the stroke width is then in page units, not stretched
  paint(cr, e.fill, e.outline);
}

void draw(cairo_t* cr, const scene::Circle& c, const scene::View& v) {
  const Point p = to_page(v, c.centre, c.space);
  const double r = c.space == Space::world ? c.radius * v.px_per_m : c.radius;
  cairo_new_path(cr);
  cairo_arc(cr, p.x(), p.y(), r, 0, 2 * std::numbers::pi);
  paint(cr, c.fill, c.outline);
}

void draw(cairo_t* cr, const scene::Marker& m, const scene::View& v) {
  const auto g = scene::marker_geometry(m, to_page(v, m.position, m.space));
  cairo_new_path(cr);
  switch (g.kind) {
    case scene::MarkerGeometry::Kind::polygon:
      for (size_t i = 0; i < g.points.size(); ++i)
        (i ? cairo_line_to : cairo_move_to)(cr, g.points[i].x(), g.points[i].y());
      cairo_close_path(cr);
      break;
    case scene::MarkerGeometry::Kind::circle:
      cairo_arc(cr, g.centre.x(), g.centre.y(), g.radius, 0, 2 * std::numbers::pi);
      break;
    case scene::MarkerGeometry::Kind::strokes:
      for (size_t i = 0; i + 1 < g.points.size(); i += 2) {
        cairo_move_to(cr, g.points[i].x(), g.points[i].y());
        cairo_line_to(cr, g.points[i + 1].x(), g.points[i + 1].y());
      }
      break;
  }
  paint(cr, g.fill, g.outline);
}

// The font every sheet prints in; `size` is the line height, and DejaVu's line is about 1.16 em.
void set_font(cairo_t* cr, float size) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size / 1.16);
}

// Where a text's box goes: its top-left, width and height, and the baseline's offset below the top.
struct Placed {
  double x, y, w, h, ascent;
};

// The text's advance, line height and ascent in its font.
Eigen::Vector3d metrics(cairo_t* cr, const std::string& s, float size) {
  set_font(cr, size);
  cairo_text_extents_t te;
  cairo_font_extents_t fe;
  cairo_text_extents(cr, s.c_str(), &te);
  cairo_font_extents(cr, &fe);
  return {te.x_advance, fe.ascent + fe.descent, fe.ascent};
}

Placed place(const scene::Text& t, const scene::View& v, const Eigen::Vector3d& m) {
  const Point p = to_page(v, t.position, t.space) + t.offset.cast<double>();
  Placed b{p.x(), p.y(), m[0], m[1], m[2]};
  using A = scene::Anchor;
  switch (t.anchor) {
    case A::top:
    case A::centre:
    case A::bottom: b.x -= 0.5 * b.w; break;
    case A::top_right:
    case A::right:
    case A::bottom_right: b.x -= b.w; break;
    default: break;
  }
  switch (t.anchor) {
    case A::left:
    case A::centre:
    case A::right: b.y -= 0.5 * b.h; break;
    case A::bottom_left:
    case A::bottom:
    case A::bottom_right: b.y -= b.h; break;
    default: break;
  }
  return b;
}

void draw(cairo_t* cr, const scene::Text& t, const scene::View& v) {
  if (t.text.empty()) return;
  const Placed b = place(t, v, metrics(cr, t.text, t.size));
  if (scene::visible(t.background)) {
    const double pad = 0.15 * t.size;
    cairo_rectangle(cr, b.x - pad, b.y - 0.5 * pad, b.w + 2 * pad, b.h + pad);
    set_color(cr, t.background);
    cairo_fill(cr);
  }
  set_color(cr, t.color);
  cairo_move_to(cr, b.x, b.y + b.ascent);
  cairo_show_text(cr, t.text.c_str());
  cairo_new_path(cr);
}

// The image mapped by the affine transform that sends its pixel corners (0,0), (w,0), (0,h) to the page.
void draw(cairo_t* cr, const scene::Picture& pic, const scene::View& v) {
  if (!pic.pixels || pic.pixels->width <= 0 || pic.pixels->height <= 0) return;
  const auto& px = *pic.pixels;
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, px.width, px.height);
  if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(img);
    return;
  }
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int y = 0; y < px.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < px.width; ++x) {
      const std::uint8_t* s = &px.rgba[(static_cast<size_t>(y) * px.width + x) * 4];
      const std::uint32_t a = s[3];
      // ARGB32 is premultiplied, native-endian.
      row[x] = a << 24 | (s[0] * a / 255) << 16 | (s[1] * a / 255) << 8 | (s[2] * a / 255);
    }
  }
  cairo_surface_mark_dirty(img);
  const Point o = v.to_pixel(pic.corners[0]);
  const Point ex = (v.to_pixel(pic.corners[1]) - o) / px.width;   // page step per image column
  const Point ey = (v.to_pixel(pic.corners[3]) - o) / px.height;  // per image row
  cairo_save(cr);
  cairo_matrix_t m;
  cairo_matrix_init(&m, ex.x(), ex.y(), ey.x(), ey.y(), o.x(), o.y());
  cairo_transform(cr, &m);
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_paint_with_alpha(cr, std::clamp(static_cast<double>(pic.opacity), 0.0, 1.0));
  cairo_restore(cr);
  cairo_surface_destroy(img);
}

}  // namespace

void draw_items(cairo_t* cr, const std::vector<scene::Item>& items, const scene::View& view) {
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const auto& item : items) std::visit([&](const auto& x) { draw(cr, x, view); }, item);
}

void draw_scene(cairo_t* cr, const scene::Scene& s, const scene::View& view) {
  for (const auto& layer : s.layers) draw_items(cr, layer.items, view);
}

TextMeasure::TextMeasure() : surface_(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1)), cr_(cairo_create(surface_)) {}

TextMeasure::~TextMeasure() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

const Eigen::Vector3d& TextMeasure::metrics_of(const std::string& s, float size) const {
  auto key = std::make_pair(s, size);
  if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
  return cache_.emplace(std::move(key), metrics(cr_, s, size)).first->second;
}

double TextMeasure::width(const std::string& s, float size) const { return metrics_of(s, size)[0]; }

Eigen::Vector4d TextMeasure::box(const scene::Text& t, const scene::View& v) const {
  const Placed b = place(t, v, metrics_of(t.text, t.size));
  return {b.x, b.y, b.x + b.w, b.y + b.h};
}

}  // namespace waymark::sheet
