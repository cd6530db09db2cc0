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

// The title block: what the plan is, the guarantee it was made for, and the document's fields.
// `scale`: this sheet's own (the overview's where tiled); `tile_scale`: the tiles' (0: not tiled).
double title_block(const Document& d, int scale, int tile_scale, int page, int pages, double x, double y_bottom,
                   double w, std::vector<scene::Item>& out) {
  const auto& p = *d.p;
  struct Line {
    std::string text;
    float size;
    bool fails = false;  // a verdict that fails: drawn red
  };
  std::vector<Line> lines;
  lines.push_back({p.name.empty() ? std::string("Waymark project") : p.name, 12.0f});
  lines.push_back({"Marker installation plan", 9.0f});
  lines.push_back({"Scale 1:" + std::to_string(scale) +
                       (tile_scale > 0 ? " (overview; the tiles 1:" + std::to_string(tile_scale) + ")" : "") + " on " +
                       (d.paper == Paper::a3 ? "A3" : "A4") + " landscape; metres; north " +
                       (p.sheet.north_deg == 0.0 ? "up the sheet" : fmt("%.1f deg", p.sheet.north_deg) + " from up"),
                   8.0f});
  lines.push_back({"Guarantee: p_min " + fmt("%.3g", p.p_min) + ", d_max " + fmt("%.2f m", p.d_max) +
                       (p.regions.empty() ? "" : " (zones: their own d_max)"),
                   8.0f});
  if (const auto& mc = d.montecarlo) {
    lines.push_back({project::montecarlo_verdict_line(*mc) + ": " + project::montecarlo_numbers_line(*mc), 8.0f,
                     mc->verdict == project::Verdict::fails});
  } else {
    lines.push_back({"p_MC: not computed (waymark validate)", 8.0f});
  }
  if (d.analysis) {
    // The count that goes with the word: the routes (and areas) it holds on, or those it fails on, of all.
    const bool holds = d.analysis->guarantee_holds();
    int ok = 0, all = 0, lanes = 0, turns = 0;
    for (const auto& t : d.analysis->trajectories)
      if (t.lin.area < 0) ok += t.guarantee_holds(), ++all;
    auto count = [&](int good, int n, const char* one, const char* many) {
      return std::to_string(holds ? good : n - good) + " of " + std::to_string(n) + (n == 1 ? one : many);
    };
    std::string what = all > 0 || d.analysis->areas.empty() ? count(ok, all, " route", " routes") : "";
    if (!d.analysis->areas.empty()) {
      int good = 0;
      for (const auto& e : d.analysis->areas) good += e.holds(), lanes += e.lanes, turns += e.turns;
      what += (what.empty() ? "" : " and ") +
              count(good, static_cast<int>(d.analysis->areas.size()), " area", " areas") + " (" +
              std::to_string(lanes) + " lanes" + (turns > 0 ? ", " + std::to_string(turns) + " turns" : "") + ")";
    }
    lines.push_back(
        {"A-priori check: guarantee " + std::string(project::apriori_word(holds)) + " on " + what, 8.0f, !holds});
  }
  lines.push_back({std::to_string(d.list.rows.size()) + " markers" +
                       (d.list.family.empty() ? "" : ", family " + d.list.family) +
                       (d.list.marker_size ? ", " + fmt("%.0f mm", 1000.0 * *d.list.marker_size) + " side" : "") +
                       (d.list.codes.reused ? ", codes reused (never two seen together)" : ""),
                   8.0f});
  lines.push_back({"Reference points: " + d.list.ref_a.name + " (" + fmt("%.2f", d.list.ref_a.p.x()) + ", " +
                       fmt("%.2f", d.list.ref_a.p.y()) + "), " + d.list.ref_b.name + " (" +
                       fmt("%.2f", d.list.ref_b.p.x()) + ", " + fmt("%.2f", d.list.ref_b.p.y()) + ")",
                   8.0f});
  auto or_dash = [](const std::string& s) { return s.empty() ? std::string("-") : s; };
  lines.push_back(
      {"Drawn by " + or_dash(d.author) + "   Revision " + or_dash(d.revision) + "   Date " + or_dash(d.date), 8.0f});
  lines.push_back({"Sheet " + std::to_string(page) + " of " + std::to_string(pages), 9.0f});
  // Each line broken to the block's width, so nothing runs past its frame.
  std::vector<Line> printed;
  for (const auto& l : lines)
    for (auto& part : wrap(*d.measure, l.text, l.size, w - 12.0)) printed.push_back({std::move(part), l.size, l.fails});
  lines = std::move(printed);
  double h = 8.0;
  for (const auto& l : lines) h += l.size + 3.0;
  const double y = y_bottom - h;
  out.emplace_back(box(x, y, w, h, scene::rgb(255, 255, 255), {ink, 1.0f}));
  double yy = y + 5.0;
  for (const auto& l : lines) {
    out.emplace_back(text(x + 6.0, yy, l.text, l.size, Anchor::top_left, l.fails ? red : ink));
    yy += l.size + 3.0;
  }
  return h;
}

// A title strip for the sheets after the first: name, sheet number, revision and date, in the bottom right.
void title_strip(const Document& d, const std::string& what, int page, int pages, double right, double bottom, double w,
                 std::vector<scene::Item>& out) {
  const double h = 42.0, x = right - w, y = bottom - h;
  out.emplace_back(box(x, y, w, h, scene::rgb(255, 255, 255), {ink, 1.0f}));
  out.emplace_back(text(x + 6.0, y + 4.0, d.p->name.empty() ? std::string("Waymark project") : d.p->name, 9.0f));
  out.emplace_back(text(x + 6.0, y + 16.0, what, 7.5f));
  out.emplace_back(text(x + 6.0, y + 28.0,
                        "Sheet " + std::to_string(page) + " of " + std::to_string(pages) + "   Revision " +
                            (d.revision.empty() ? "-" : d.revision) + "   Date " + (d.date.empty() ? "-" : d.date),
                        7.5f));
}

}  // namespace waymark::sheet::detail
