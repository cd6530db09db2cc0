// Printed tags: every marker's image at its exact physical size, from the code tables of the library that
// owns its family (libapriltag, OpenCV's ArUco module), with
// what the installer needs beside it (number, code, family, mounting height, which edge is the top and
// where it faces) and cut marks, as many to a portrait page as fit. The size printed is the marker's
// side as the plan and the localizers take it: the edge of the black border (width_at_border cells);
// the white border outside it is printed too, and the cut marks leave it on.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "core/base/error.hpp"
#include "core/exports/export_plan.hpp"
#include "core/exports/pdf_surface.hpp"
#include "core/exports/tag_families.hpp"

namespace waymark::exports::detail {
namespace {

constexpr double pt_per_mm = 72.0 / 25.4;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void text(cairo_t* cr, double x, double y, double size_pt, const std::string& s, bool centred = true) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_pt);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, centred ? x - 0.5 * e.x_advance : x, y);
  cairo_show_text(cr, s.c_str());
}

void cut_marks(cairo_t* cr, double x, double y, double w) {
  const double gap = 1.5 * pt_per_mm, len = 4.0 * pt_per_mm;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 0.4);
  for (const double cx : {x, x + w})
    for (const double cy : {y, y + w}) {
      const double sx = cx == x ? -1.0 : 1.0, sy = cy == y ? -1.0 : 1.0;
      cairo_move_to(cr, cx + sx * gap, cy);
      cairo_line_to(cr, cx + sx * (gap + len), cy);
      cairo_move_to(cr, cx, cy + sy * gap);
      cairo_line_to(cr, cx, cy + sy * (gap + len));
    }
  cairo_stroke(cr);
}

// The family the tags are drawn from; refused when the family, the size or a code cannot be printed.
TagFamily printable_family(const installation::InstallationList& list) {
  std::optional<TagFamily> fam = tag_family(list.family);
  if (!fam)
    throw Error("tags-pdf prints the AprilTag families from libapriltag and the ArUco dictionaries from OpenCV; \"" +
                list.family + "\" is neither");
  if (!list.marker_size || !(*list.marker_size > 0.0))
    throw Error("/robot/marker_size: printed tags need their size: set it in the project or give --marker-size");
  for (const auto& r : list.rows)
    if (r.code < 0 || r.code >= fam->codes)
      throw Error("marker " + r.id + ": code " + std::to_string(r.code) + " is not in " + list.family);
  return std::move(*fam);
}

// A sheet of tags, in pt: each tag a block of its image with the top arrow above it, the labels below and
// room for the cut marks around, as many columns and rows of them as fit on the page.
struct TagSheet {
  static constexpr double margin = 10.0 * pt_per_mm, mark = 6.0 * pt_per_mm;  // room for the cut marks
  static constexpr double above = 7.0 * pt_per_mm, below = 12.0 * pt_per_mm;  // the top arrow, the labels
  double side_mm, cell, image, block_w, block_h;
  double page_w = 0, page_h = 0;
  int cols = 0, rows = 0;

  TagSheet(const TagFamily& fam, double marker_size)
      : side_mm(1000.0 * marker_size),
        cell(side_mm / fam.width_at_border * pt_per_mm),
        image(cell * fam.total_width),
        block_w(std::max(image, 62.0 * pt_per_mm) + 2.0 * mark),
        block_h(above + image + below + 2.0 * mark) {}

  bool fit(sheet::Paper on) {
    const bool a3 = on == sheet::Paper::a3;
    page_w = (a3 ? 297.0 : 210.0) * pt_per_mm, page_h = (a3 ? 420.0 : 297.0) * pt_per_mm;
    cols = static_cast<int>((page_w - 2.0 * margin) / block_w);
    rows = static_cast<int>((page_h - 2.0 * margin - 14.0) / block_h);
    return cols >= 1 && rows >= 1;
  }

  // The k-th tag of a page: its image, its top arrow, its cut marks and what the installer reads below.
  void draw(cairo_t* cr, int k, const TagFamily& fam, const installation::InstallationRow& r,
            const std::string& family) const {
    const double bx = margin + (k % cols) * block_w, by = margin + 14.0 + (k / cols) * block_h;
    const double x = bx + 0.5 * (block_w - image), y = by + mark + above;
    // The top edge: the arrow above the image; the text says where it faces on the plan.
    const double ax = x + 0.5 * image, ay = y - 2.5 * pt_per_mm;
    cairo_move_to(cr, ax, ay - 5.0 * pt_per_mm);
    cairo_line_to(cr, ax - 2.2 * pt_per_mm, ay);
    cairo_line_to(cr, ax + 2.2 * pt_per_mm, ay);
    cairo_close_path(cr);
    cairo_fill(cr);
    text(cr, ax + 3.5 * pt_per_mm, ay - 0.5 * pt_per_mm, 7.0, "TOP", false);
    draw_tag(cr, fam, r.code, x, y, cell);
    cut_marks(cr, x, y, image);
    const double ty = y + image + mark;
    text(cr, x + 0.5 * image, ty + 2.0, 10.0,
         std::to_string(r.number) + "   #" + std::to_string(r.code) + "   " + family);
    text(cr, x + 0.5 * image, ty + 12.0, 7.0,
         "marker " + r.id + ", " + (r.height ? fmt("height %.2f m", *r.height) : std::string("height: see plan")) +
             ", face " + installation::to_string(r.facing));
    const std::string faces = fmt("%.1f", installation::degrees(installation::top_edge(r)));
    text(cr, x + 0.5 * image, ty + 20.5, 7.0,
         r.facing == installation::Facing::vertical
             ? "upright, TOP edge up, face toward " + faces + " deg on the plan (0 = +x, 90 = +y)"
             : "TOP edge faces " + faces + " deg on the plan (0 = +x, 90 = +y)");
  }
};

}  // namespace

void write_tags_pdf(const project::Project& p, const installation::InstallationList& list, sheet::Paper paper,
                    const std::filesystem::path& tmp, std::vector<std::string>& notes) {
  const TagFamily fam = printable_family(list);
  TagSheet s(fam, *list.marker_size);
  if (!s.fit(paper)) {
    if (paper == sheet::Paper::a4 && s.fit(sheet::Paper::a3))
      notes.push_back("a " + fmt("%.0f", s.image / pt_per_mm) +
                      " mm tag with its white border does not fit on A4: "
                      "printed on A3");
    else
      throw Error("a " + fmt("%.3f", *list.marker_size) + " m tag of " + list.family + " prints " +
                  fmt("%.0f", s.image / pt_per_mm) +
                  " mm wide with its white border, too large for A3 (a print shop prints larger tags from a tile)");
  }
  const int per_page = s.cols * s.rows;
  const int pages = (static_cast<int>(list.rows.size()) + per_page - 1) / per_page;

  write_pdf(tmp, s.page_w, s.page_h, "tags", [&](cairo_t* cr) {
    for (int page = 0; page < pages; ++page) {
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_paint(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      text(cr, TagSheet::margin, TagSheet::margin + 7.0, 7.0,
           (p.name.empty() ? std::string("Waymark project") : p.name) + ": " + list.family + " tags, " +
               fmt("%.0f mm", s.side_mm) + " black border edge; print at 100% (no fit to page), sheet " +
               std::to_string(page + 1) + " of " + std::to_string(pages),
           false);
      for (int k = 0; k < per_page; ++k) {
        const size_t i = static_cast<size_t>(page * per_page + k);
        if (i >= list.rows.size()) break;
        s.draw(cr, k, fam, list.rows[i], list.family);
      }
      cairo_show_page(cr);
    }
  });
  notes.push_back(std::to_string(list.rows.size()) + " tags on " + std::to_string(pages) +
                  (pages == 1 ? " sheet" : " sheets") + ", " + std::to_string(per_page) +
                  " to a sheet; print at 100% and measure one border edge: " + fmt("%.0f mm", s.side_mm));
}

}  // namespace waymark::exports::detail
