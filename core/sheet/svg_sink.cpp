#include "core/sheet/svg_sink.hpp"

#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <numbers>

// Static, so it cannot clash with the editor's own copy; the functions this file does not call are unused.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#pragma GCC diagnostic pop

#include "core/base/text_escape.hpp"
#include "core/scene/layers.hpp"
#include "core/scene/marker_geometry.hpp"

namespace waymark::sheet {
namespace {

using scene::Point;
using scene::Space;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string paint(const char* what, scene::Color c) {
  if (!scene::visible(c)) return std::string(" ") + what + "=\"none\"";
  std::string s = std::string(" ") + what + "=\"rgb(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," +
                  std::to_string(c.b) + ")\"";
  if (c.a != 255) s += std::string(" ") + what + "-opacity=\"" + num(c.a / 255.0) + "\"";
  return s;
}

std::string style(scene::Color fill, const scene::Stroke& stroke) {
  std::string s = paint("fill", fill) + paint("stroke", stroke.color);
  if (scene::visible(stroke.color)) s += " stroke-width=\"" + num(stroke.width) + "\"";
  return s;
}

// The same font metrics the PDF uses (DejaVu Sans through cairo), so both place text alike.
struct Metrics {
  double width = 0.0, ascent = 0.0, height = 0.0;
};
Metrics measure(const std::string& text, double font_size) {
  static cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
  thread_local cairo_t* cr = cairo_create(surface);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font_size);
  cairo_text_extents_t te;
  cairo_font_extents_t fe;
  cairo_text_extents(cr, text.c_str(), &te);
  cairo_font_extents(cr, &fe);
  return {te.x_advance, fe.ascent, fe.ascent + fe.descent};
}

class Writer {
 public:
  explicit Writer(std::string& out) : o_(out) {}

  void items(const std::vector<scene::Item>& items, const scene::View& v) {
    for (const auto& it : items) std::visit([&](const auto& x) { put(x, v); }, it);
  }

 private:
  static Point at(const scene::View& v, const Point& p, Space s) { return s == Space::world ? v.to_pixel(p) : p; }
  std::string points(const std::vector<Point>& pts, const scene::View& v, Space s) {
    std::string r;
    for (const auto& p : pts) {
      const Point q = at(v, p, s);
      r += (r.empty() ? "" : " ") + num(q.x()) + "," + num(q.y());
    }
    return r;
  }
  void put(const scene::Polyline& l, const scene::View& v) {
    if (l.points.size() < 2) return;
    o_ += std::string("<") + (l.closed ? "polygon" : "polyline") + " points=\"" + points(l.points, v, l.space) + "\"" +
          style(scene::none, l.stroke) + " stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
  }
  void put(const scene::Polygon& g, const scene::View& v) {
    if (g.points.size() < 3) return;
    o_ += "<polygon points=\"" + points(g.points, v, g.space) + "\"" + style(g.fill, g.outline) + "/>\n";
  }
  void put(const scene::Ellipse& e, const scene::View& v) {
    const Point c = v.to_pixel(e.centre);
    const double a = e.semi_major * v.px_per_m, b = e.semi_minor * v.px_per_m;
    if (!(a > 0) || !(b > 0)) return;
    // Page y points down: counter-clockwise in the world is clockwise on the page.
    o_ += "<ellipse cx=\"" + num(c.x()) + "\" cy=\"" + num(c.y()) + "\" rx=\"" + num(a) + "\" ry=\"" + num(b) +
          "\" transform=\"rotate(" + num(-e.angle * 180.0 / std::numbers::pi) + " " + num(c.x()) + " " + num(c.y()) +
          ")\"" + style(e.fill, e.outline) + "/>\n";
  }
  void put(const scene::Circle& c, const scene::View& v) {
    const Point p = at(v, c.centre, c.space);
    const double r = c.space == Space::world ? c.radius * v.px_per_m : c.radius;
    o_ += "<circle cx=\"" + num(p.x()) + "\" cy=\"" + num(p.y()) + "\" r=\"" + num(r) + "\"" +
          style(c.fill, c.outline) + "/>\n";
  }
  void put(const scene::Marker& m, const scene::View& v) {
    const auto g = scene::marker_geometry(m, at(v, m.position, m.space));
    switch (g.kind) {
      case scene::MarkerGeometry::Kind::polygon:
        o_ += "<polygon points=\"" + points(g.points, scene::View{}, Space::screen) + "\"" + style(g.fill, g.outline) +
              "/>\n";
        break;
      case scene::MarkerGeometry::Kind::circle:
        o_ += "<circle cx=\"" + num(g.centre.x()) + "\" cy=\"" + num(g.centre.y()) + "\" r=\"" + num(g.radius) + "\"" +
              style(g.fill, g.outline) + "/>\n";
        break;
      case scene::MarkerGeometry::Kind::strokes: {
        std::string d;
        for (size_t i = 0; i + 1 < g.points.size(); i += 2)
          d += "M" + num(g.points[i].x()) + " " + num(g.points[i].y()) + "L" + num(g.points[i + 1].x()) + " " +
               num(g.points[i + 1].y());
        o_ += "<path d=\"" + d + "\"" + style(scene::none, g.outline) + " stroke-linecap=\"round\"/>\n";
        break;
      }
    }
  }
  void put(const scene::Text& t, const scene::View& v) {
    if (t.text.empty()) return;
    const Point p = at(v, t.position, t.space) + t.offset.cast<double>();
    const double font = t.size / 1.16;  // `size` is the line height; DejaVu's line is about 1.16 em
    const Metrics m = measure(t.text, font);
    double x = p.x(), y = p.y();  // the text box's top-left
    using A = scene::Anchor;
    if (t.anchor == A::top || t.anchor == A::centre || t.anchor == A::bottom) x -= 0.5 * m.width;
    if (t.anchor == A::top_right || t.anchor == A::right || t.anchor == A::bottom_right) x -= m.width;
    if (t.anchor == A::left || t.anchor == A::centre || t.anchor == A::right) y -= 0.5 * m.height;
    if (t.anchor == A::bottom_left || t.anchor == A::bottom || t.anchor == A::bottom_right) y -= m.height;
    if (scene::visible(t.background)) {
      const double pad = 0.15 * t.size;
      o_ += "<rect x=\"" + num(x - pad) + "\" y=\"" + num(y - 0.5 * pad) + "\" width=\"" + num(m.width + 2 * pad) +
            "\" height=\"" + num(m.height + pad) + "\"" + paint("fill", t.background) + "/>\n";
    }
    o_ += "<text x=\"" + num(x) + "\" y=\"" + num(y + m.ascent) + "\" font-family=\"DejaVu Sans\" font-size=\"" +
          num(font) + "\"" + paint("fill", t.color) + ">" + base::xml_escape(t.text) + "</text>\n";
  }
  void put(const scene::Picture& pic, const scene::View& v) {
    if (!pic.pixels || pic.pixels->width <= 0 || pic.pixels->height <= 0) return;
    const auto& px = *pic.pixels;
    std::string png;
    stbi_write_png_to_func(
        [](void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), size); },
        &png, px.width, px.height, 4, px.rgba.data(), px.width * 4);
    static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string enc;
    for (size_t i = 0; i < png.size(); i += 3) {
      const unsigned n = static_cast<unsigned char>(png[i]) << 16 |
                         (i + 1 < png.size() ? static_cast<unsigned char>(png[i + 1]) << 8 : 0) |
                         (i + 2 < png.size() ? static_cast<unsigned char>(png[i + 2]) : 0);
      enc += b64[n >> 18 & 63];
      enc += b64[n >> 12 & 63];
      enc += i + 1 < png.size() ? b64[n >> 6 & 63] : '=';
      enc += i + 2 < png.size() ? b64[n & 63] : '=';
    }
    const Point o = v.to_pixel(pic.corners[0]);
    const Point ex = (v.to_pixel(pic.corners[1]) - o) / px.width, ey = (v.to_pixel(pic.corners[3]) - o) / px.height;
    o_ += "<image width=\"" + std::to_string(px.width) + "\" height=\"" + std::to_string(px.height) +
          "\" transform=\"matrix(" + num(ex.x()) + " " + num(ex.y()) + " " + num(ey.x()) + " " + num(ey.y()) + " " +
          num(o.x()) + " " + num(o.y()) + ")\" opacity=\"" + num(pic.opacity) +
          "\" preserveAspectRatio=\"none\" href=\"data:image/png;base64," + enc + "\"/>\n";
  }

  std::string& o_;
};

}  // namespace

std::string sheet_svg(const Sheet& sheet, size_t page) {
  const SheetPage& pg = sheet.pages.at(page);
  std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(sheet.width) + "pt\" height=\"" + num(sheet.height) +
       "pt\" viewBox=\"0 0 " + num(sheet.width) + " " + num(sheet.height) + "\">\n";
  o += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  Writer w(o);
  if (pg.drawing) {
    const auto& d = *pg.drawing;
    o += "<clipPath id=\"drawing-box\"><rect x=\"0\" y=\"0\" width=\"" + num(d.box[2]) + "\" height=\"" +
         num(d.box[3]) + "\"/></clipPath>\n";
    o += "<g id=\"drawing\" transform=\"translate(" + num(d.box[0]) + " " + num(d.box[1]) +
         ")\" clip-path=\"url(#drawing-box)\">\n";
    for (const auto& layer : d.scene.layers) {
      std::string name(scene::layer_name(layer.id));
      for (char& c : name) c = c == ' ' ? '-' : c;
      o += "<g id=\"layer-" + name + "\">\n";
      w.items(layer.items, d.view);
      o += "</g>\n";
    }
    for (const auto& g : d.groups) {
      o += "<g id=\"" + base::xml_escape(g.id) + "\">\n";
      w.items(g.items, d.view);
      o += "</g>\n";
    }
    o += "</g>\n";
  }
  o += "<g id=\"sheet\">\n";
  w.items(pg.items, scene::View{});
  o += "</g>\n</svg>\n";
  return o;
}

}  // namespace waymark::sheet
