#include "core/sheet/sheet_parts.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <unordered_map>

#include "core/base/error.hpp"
#include "core/model/geometry.hpp"
#include "core/project/numbering.hpp"
#include "core/scene/build.hpp"
#include "core/scene/geometry.hpp"
#include "core/scene/input.hpp"
#include "core/sheet/cairo_sink.hpp"

namespace waymark::sheet::detail {


// The table's cells for a row, and what every row of the table says.
std::vector<std::string> table_cells(const installation::InstallationRow& r) {
  return {std::to_string(r.number),
          r.code >= 0 ? std::to_string(r.code) : "-",
          r.id,
          fmt("%.3f", r.x),
          fmt("%.3f", r.y),
          r.height ? fmt("%.2f", *r.height) : std::string("-"),
          r.code >= 0 ? fmt("%.1f", installation::degrees(installation::top_edge(r))) : std::string("-"),
          fmt("%.3f", r.dist_a),
          fmt("%.3f", r.dist_b)};
}

// The marker table's rows from `first` on, as many as fit in `height`; returns the next row. Each column
// is as wide as its widest cell; what is left goes to the id column.
size_t table(const Document& d, size_t first, double x, double y, double w, double height,
             std::vector<scene::Item>& out) {
  const auto& list = d.list;
  std::vector<std::string> heads{"#",
                                 "code",
                                 "id",
                                 "x m",
                                 "y m",
                                 "h m",
                                 "top deg",
                                 "to " + list.ref_a.name + " m",
                                 "to " + list.ref_b.name + " m"};
  std::vector<double> widths;
  for (const auto& h : heads) widths.push_back(d.measure->width(h, cell + 0.5f) + 6.0);
  for (size_t i = 0; i < widths.size(); ++i) widths[i] = std::max(widths[i], d.column_widths[i]);
  double sum = 0;
  for (double cw : widths) sum += cw;
  if (sum < w) widths[2] += w - sum;
  std::vector<double> xs{x};
  for (double cw : widths) xs.push_back(xs.back() + cw);
  std::vector<Anchor> align{Anchor::right, Anchor::right, Anchor::left,  Anchor::right, Anchor::right,
                            Anchor::right, Anchor::right, Anchor::right, Anchor::right};
  auto row = [&](double yy, const std::vector<std::string>& cells, bool head) {
    for (size_t i = 0; i < cells.size(); ++i) {
      const bool right = align[i] == Anchor::right;
      const double cx = right ? xs[i + 1] - 3.0 : xs[i] + 3.0;
      out.emplace_back(text(cx, yy + 0.5 * row_h, cells[i], head ? cell + 0.5f : cell,
                            right ? Anchor::right : Anchor::left, head ? ink : scene::rgb(20, 20, 20)));
    }
  };
  out.emplace_back(box(x, y, w, row_h + 2, scene::rgb(230, 230, 225), {scene::none, 0}));
  row(y + 1, heads, true);
  double yy = y + row_h + 2;
  size_t i = first;
  for (; i < list.rows.size() && yy + row_h <= y + height; ++i, yy += row_h) {
    if ((i - first) % 2 == 1) out.emplace_back(box(x, yy, w, row_h, scene::rgb(246, 246, 243), {scene::none, 0}));
    row(yy, table_cells(list.rows[i]), false);
  }
  out.emplace_back(line({x, yy}, {x + w, yy}, 0.8f));
  return i;
}

}  // namespace waymark::sheet::detail
