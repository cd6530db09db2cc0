#pragma once
// The passes of a plan sheet (plan_sheet.cpp puts them together): the map's marker labels (sheet_labels.cpp),
// the frame, legend and scale bar (sheet_legend.cpp), the marker table (sheet_table.cpp) and the title block
// (sheet_title.cpp), with what they share: the document, the sheet's inks and sizes, and the drawing helpers.
// Internal to core/sheet.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "core/installation/installation_list.hpp"
#include "core/sheet/cairo_sink.hpp"
#include "core/sheet/plan_sheet.hpp"

namespace waymark::sheet::detail {

using scene::Anchor;
using scene::Point;
using scene::Space;

constexpr double pt_per_mm = 72.0 / 25.4;
constexpr scene::Color ink = scene::rgb(30, 30, 30), rule = scene::rgb(150, 150, 150);
constexpr scene::Color red = scene::rgb(215, 25, 28), marker_ink = scene::rgb(20, 20, 20);
constexpr scene::Color code_ink = scene::rgb(170, 20, 20), zone_ink = scene::rgb(230, 140, 20);
constexpr scene::Color reference_ink = scene::rgb(20, 90, 170);
constexpr float label_pt = 6.5f, marker_pt = 7.0f;

inline std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

inline scene::Text text(double x, double y, std::string s, float size, Anchor a = Anchor::top_left, scene::Color c = ink,
                 Space space = Space::screen) {
  scene::Text t;
  t.space = space;
  t.position = {x, y};
  t.text = std::move(s);
  t.size = size;
  t.anchor = a;
  t.color = c;
  return t;
}

inline scene::Polyline line(Point a, Point b, float w, scene::Color c = rule) {
  scene::Polyline l;
  l.space = Space::screen;
  l.points = {a, b};
  l.stroke = {c, w};
  return l;
}

inline scene::Polygon box(double x, double y, double w, double h, scene::Color fill, scene::Stroke s) {
  scene::Polygon g;
  g.space = Space::screen;
  g.points = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
  g.triangles = {{0, 1, 2}, {0, 2, 3}};
  g.fill = fill;
  g.outline = s;
  return g;
}

inline scene::Marker symbol(Point at, scene::MarkerShape shape, float size, scene::Color fill, Space space) {
  scene::Marker m;
  m.position = at;
  m.shape = shape;
  m.size = size;
  m.fill = fill;
  m.outline = {scene::rgb(255, 255, 255), 0.8f};
  m.space = space;
  return m;
}

struct Document {
  const project::Project* p = nullptr;
  const estimation::ProjectAnalysis* analysis = nullptr;
  installation::InstallationList list;
  std::string author, revision, date;
  Paper paper = Paper::a4;
  std::optional<project::MonteCarloSummary> montecarlo;
  bool apriori_fails = false, montecarlo_fails = false;
  const TextMeasure* measure = nullptr;
  std::vector<double> column_widths;  // pt, the widest cell of each of the table's columns
};

// `s` broken at spaces into lines no wider than `width` as printed (a word wider than that alone on its line).
inline std::vector<std::string> wrap(const TextMeasure& m, const std::string& s, float size, double width) {
  std::vector<std::string> lines;
  std::string line;
  size_t i = 0;
  while (i <= s.size()) {
    const size_t j = std::min(s.find(' ', i), s.size());
    const std::string word = s.substr(i, j - i);
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && m.width(longer, size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
    i = j + 1;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

constexpr float row_h = 9.5f, cell = 7.0f;  // the marker table's row height and cell text size (pt)

// Each marker symbol's box on the drawing (pt), for the scene's own labels to keep clear of.
std::vector<Eigen::Vector4d> symbol_boxes(const Document& d, const scene::View& v);
// Each marker's group: its symbol and "number #code" beside it (sheet_labels.cpp says where).
std::vector<SheetGroup> marker_groups(const Document& d, const scene::View& v, const scene::Scene& s,
                                      const std::vector<Eigen::Vector4d>& reserved, bool all_labels,
                                      int* collisions = nullptr, std::vector<Eigen::Vector4d>* collided = nullptr);
void north_arrow(double north_deg, const Point& c, std::vector<scene::Item>& out);
void axis_titles(const Eigen::Vector4d& box, std::vector<scene::Item>& out);
void fails_banner(const Document& d, const Eigen::Vector4d& frame, std::vector<scene::Item>& out);
// The legend: each symbol of the drawing with what it means. Returns its height.
double legend(const Document& d, double x, double y, double w, std::vector<scene::Item>& out);
// The scale bar beside the drawing. Returns its height.
double scale_bar(int scale, double x, double y, double w, std::vector<scene::Item>& out);
// What the page draws over the drawing, as boxes in the drawing's own coordinates.
std::vector<Eigen::Vector4d> over_the_drawing(const Document& d, const std::vector<scene::Item>& items,
                                              const Eigen::Vector4d& drawing_box);
double title_block(const Document& d, int scale, int tile_scale, int page, int pages, double x, double y_bottom,
                   double w, std::vector<scene::Item>& out);
void title_strip(const Document& d, const std::string& what, int page, int pages, double right, double bottom, double w,
                 std::vector<scene::Item>& out);
std::vector<std::string> table_cells(const installation::InstallationRow& r);
size_t table(const Document& d, size_t first, double x, double y, double w, double height,
             std::vector<scene::Item>& out);

}  // namespace waymark::sheet::detail
