// PDFs through cairo: the surface (pdf_surface.hpp), and the printable plan on it, one page per sheet, drawn
// by the cairo sink.
#include <cairo-pdf.h>

#include "core/base/error.hpp"
#include "core/exports/export_plan.hpp"
#include "core/exports/pdf_surface.hpp"
#include "core/sheet/cairo_sink.hpp"

namespace waymark::exports::detail {

void draw_drawing(cairo_t* cr, const sheet::SheetDrawing& d) {
  // The drawing in its own box: translated to it and clipped, so nothing runs over the frame.
  cairo_save(cr);
  cairo_rectangle(cr, d.box[0], d.box[1], d.box[2], d.box[3]);
  cairo_clip(cr);
  cairo_translate(cr, d.box[0], d.box[1]);
  sheet::draw_scene(cr, d.scene, d.view);
  for (const auto& g : d.groups) sheet::draw_items(cr, g.items, d.view);
  cairo_restore(cr);
}

void write_pdf(const std::filesystem::path& tmp, double width_pt, double height_pt, const char* what,
               const std::function<void(cairo_t*)>& draw) {
  cairo_surface_t* surface = cairo_pdf_surface_create(tmp.c_str(), width_pt, height_pt);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(surface));
    cairo_surface_destroy(surface);
    throw Error(tmp.string() + ": cannot create the " + what + ": " + why);
  }
  cairo_t* cr = cairo_create(surface);
  try {
    draw(cr);
  } catch (...) {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    throw;
  }
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t fs = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS || fs != CAIRO_STATUS_SUCCESS)
    throw Error(tmp.string() + ": writing the " + what +
                " failed: " + cairo_status_to_string(st != CAIRO_STATUS_SUCCESS ? st : fs));
}

void write_plan_pdf(const sheet::Sheet& sheet, const std::filesystem::path& tmp) {
  write_pdf(tmp, sheet.width, sheet.height, "plan", [&](cairo_t* cr) {
    const scene::View page_view;  // page items are all in screen space; the view is unused for them
    for (const auto& page : sheet.pages) {
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_paint(cr);
      if (page.drawing) draw_drawing(cr, *page.drawing);
      sheet::draw_items(cr, page.items, page_view);
      cairo_show_page(cr);
    }
  });
}

}  // namespace waymark::exports::detail
