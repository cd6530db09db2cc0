#include "core/sheet/plan_sheet.hpp"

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
#include "core/sheet/sheet_parts.hpp"

namespace waymark::sheet {

using namespace detail;

namespace {

constexpr long max_tiles = 400;
const int standard_scales[] = {20,  25,  50,   75,   100,  125,  150,  200,  250,   300,  400,
                               500, 750, 1000, 1250, 1500, 2000, 2500, 5000, 10000, 20000};

// A plan sheet in passes: the document and the page's frame, the scale (and the tiles where the site does not
// fit one sheet at it), then each page: its drawing with the marker labels, the legend and scale bar, the marker
// table; last the title blocks, once the number of sheets is known.
class SheetBuilder {
 public:
  SheetBuilder(const project::Project& p_in, const estimation::ProjectAnalysis* analysis, const SheetOptions& o)
      : p_(p_in), o_(o) {
    // Markers the project has not numbered yet carry the numbers the list gives them.
    project::number_landmarks(p_);
    document(analysis);
    frame();
    scene_input();
  }

  Sheet build() {
    choose_scale();
    if (!fits(s_.scale)) choose_tiles();
    first_page();
    tile_pages();
    table_pages();
    title_blocks();
    return std::move(s_);
  }

 private:
  // The tiles at 1:n: a grid over the content, row by row from the top-left, centred on it.
  struct Tile {
    Eigen::Vector4d rect;  // world x0, y0, x1, y1
    int row, col;
  };

  void document(const estimation::ProjectAnalysis* analysis) {
    d_.p = &p_;
    d_.analysis = analysis;
    d_.list = installation::installation_list(p_, o_.installation);
    d_.author = o_.author.empty() ? p_.sheet.author : o_.author;
    d_.revision = o_.revision.empty() ? p_.sheet.revision : o_.revision;
    d_.date = o_.date.empty() ? p_.sheet.date : o_.date;
    d_.paper = o_.paper;
    d_.apriori_fails = analysis && !analysis->guarantee_holds();
    d_.montecarlo = o_.montecarlo ? o_.montecarlo : p_.recorded_montecarlo();
    d_.montecarlo_fails = d_.montecarlo && d_.montecarlo->verdict == project::Verdict::fails;
    d_.measure = &measure_;
    d_.column_widths.assign(9, 0.0);
    for (const auto& r : d_.list.rows) {
      const auto cells = table_cells(r);
      for (size_t i = 0; i < cells.size(); ++i)
        d_.column_widths[i] = std::max(d_.column_widths[i], measure_.width(cells[i], cell) + 6.0);
    }
    s_.fails = d_.apriori_fails || d_.montecarlo_fails;
  }

  void frame() {
    a3_ = o_.paper == Paper::a3;
    s_.width = (a3_ ? 420.0 : 297.0) * pt_per_mm;
    s_.height = (a3_ ? 297.0 : 210.0) * pt_per_mm;
    column_ = a3_ ? 300.0 : 250.0;
    const double gap = 10.0;
    drawing_box_ = {margin_, margin_, s_.width - 2 * margin_ - column_ - gap, s_.height - 2 * margin_};
    cx_ = s_.width - margin_ - column_;
  }

  void scene_input() {
    in_ = scene::input_from_project(p_, d_.analysis);
    in_.montecarlo = d_.montecarlo;
    in_.floorplan_picture = o_.floorplan_picture;
    content_ = scene::content_bounds(in_);
    for (const auto* r : {&d_.list.ref_a, &d_.list.ref_b})
      content_ << std::min(content_[0], r->p.x()), std::min(content_[1], r->p.y()), std::max(content_[2], r->p.x()),
          std::max(content_[3], r->p.y());
    cw_ = content_[2] - content_[0], ch_ = content_[3] - content_[1];
    middle_ = {0.5 * (content_[0] + content_[2]), 0.5 * (content_[1] + content_[3])};
    if (o_.scale < 0) throw Error("plan: the scale must be positive (1:N)");
    fit_scale_ = standard_scales[std::size(standard_scales) - 1];
    for (int n : standard_scales)
      if (fits(n)) {
        fit_scale_ = n;
        break;
      }
    layers_ = scene::LayerSet::none();
    for (auto id :
         {scene::LayerId::floorplan, scene::LayerId::grid, scene::LayerId::regions, scene::LayerId::trajectories})
      layers_.set(id);
    if (!p_.areas.empty()) layers_.set(scene::LayerId::coverage);
    if (o_.fov) layers_.set(scene::LayerId::fov);
    bo_.px = 0.6f;  // scene pixels -> pt: 12 px labels print at about 7 pt
    bo_.text_box = [this](const scene::Text& t, const scene::View& v) { return measure_.box(t, v); };
  }

  static double ppm_of(int n) { return 1000.0 * pt_per_mm / n; }
  bool fits(int n) const {
    return cw_ * ppm_of(n) <= drawing_box_[2] - 2 * inner && ch_ * ppm_of(n) <= drawing_box_[3] - 2 * inner;
  }

  // The drawing in its box; `over`: the page's items drawn over it, which its labels keep clear of.
  SheetDrawing drawing(int scale, const Point& centre, bool all_labels, const std::vector<scene::Item>& over,
                       int* collisions = nullptr) const {
    SheetDrawing dr;
    dr.box = drawing_box_;
    dr.view.width = static_cast<int>(drawing_box_[2]);
    dr.view.height = static_cast<int>(drawing_box_[3]);
    dr.view.px_per_m = ppm_of(scale);
    dr.view.centre = centre;
    const auto page_boxes = over_the_drawing(d_, over, drawing_box_);
    // The route and zone names keep clear of the page's items and of the marker symbols, drawn over the
    // scene afterwards; the marker labels of the page's items (they find the symbols themselves).
    scene::BuildOptions with = bo_;
    with.reserved = symbol_boxes(d_, dr.view);
    with.reserved.insert(with.reserved.end(), page_boxes.begin(), page_boxes.end());
    dr.scene = scene::build_scene(in_, dr.view, layers_, with);
    std::vector<Eigen::Vector4d> collided;
    dr.groups = marker_groups(d_, dr.view, dr.scene, page_boxes, all_labels, collisions, &collided);
    if (!collided.empty()) {
      // A marker's label that found no free place takes its place first: the route and zone names, which
      // the scene places anywhere along their shapes, make way for it.
      with.reserved.insert(with.reserved.end(), collided.begin(), collided.end());
      dr.scene = scene::build_scene(in_, dr.view, layers_, with);
      dr.groups = marker_groups(d_, dr.view, dr.scene, page_boxes, all_labels, collisions);
    }
    return dr;
  }

  // The labels that would collide with a text or a marker at 1:n, over the whole site at once.
  int collisions_at(int n) const {
    scene::View v;
    v.px_per_m = ppm_of(n);
    // At least the drawing's box: a label beside the content, within the box, is no collision with the frame.
    v.width = static_cast<int>(std::max(drawing_box_[2], std::ceil(cw_ * v.px_per_m + 2 * inner)));
    v.height = static_cast<int>(std::max(drawing_box_[3], std::ceil(ch_ * v.px_per_m + 2 * inner)));
    v.centre = middle_;
    scene::BuildOptions with = bo_;
    with.reserved = symbol_boxes(d_, v);
    const scene::Scene sc = scene::build_scene(in_, v, layers_, with);
    int c = 0;
    marker_groups(d_, v, sc, {}, true, &c);
    return c;
  }

  std::pair<long, std::vector<Tile>> tile_grid(int n) const {
    const double tw = (drawing_box_[2] - 2 * inner) / ppm_of(n), th = (drawing_box_[3] - 2 * inner) / ppm_of(n);
    const long nx = static_cast<long>(std::ceil(cw_ / tw - 1e-9)), ny = static_cast<long>(std::ceil(ch_ / th - 1e-9));
    std::vector<Tile> tiles;
    if (nx * ny > max_tiles) return {nx * ny, tiles};
    const double x0 = middle_.x() - 0.5 * nx * tw, y1 = middle_.y() + 0.5 * ny * th;
    for (int r = 0; r < ny; ++r)
      for (int c = 0; c < nx; ++c)
        tiles.push_back({{x0 + c * tw, y1 - (r + 1) * th, x0 + (c + 1) * tw, y1 - r * th}, r, c});
    return {nx * ny, tiles};
  }

  // The scale: the one asked for; by default the largest at which the site fits one sheet, unless labels
  // would collide there: then the largest standard scale at which none do, tiled, with an overview.
  void choose_scale() {
    s_.scale = o_.scale == 0 ? fit_scale_ : o_.scale;
    if (o_.scale != 0) {
      if (const int c = collisions_at(s_.scale); c > 0)
        s_.notes.push_back(std::to_string(c) + " labels collide at 1:" + std::to_string(s_.scale) +
                           " (the default scale, --scale 0, tiles the site so that none do)");
      return;
    }
    const int at_fit = collisions_at(fit_scale_);
    if (at_fit == 0) return;
    // Down the standard scales until none collide, the tiles would be too many, or two steps in a row
    // gain nothing (markers that coincide collide at every scale).
    int chosen = fit_scale_, least = at_fit, previous = at_fit, idle = 0;
    for (auto it = std::find(std::rbegin(standard_scales), std::rend(standard_scales), fit_scale_) + 1;
         it != std::rend(standard_scales) && tile_grid(*it).first <= max_tiles && idle < 2; ++it) {
      const int c = collisions_at(*it);
      if (c < least) chosen = *it, least = c;
      if (c == 0) break;
      idle = c >= previous ? idle + 1 : 0;
      previous = c;
    }
    s_.scale = chosen;
    s_.notes.push_back(std::to_string(at_fit) + " labels would collide at 1:" + std::to_string(fit_scale_) +
                       (least == 0 ? "; none do at 1:" : "; fewest (" + std::to_string(least) + ") at 1:") +
                       std::to_string(chosen));
  }

  // A tile of empty floor is not printed; the others keep their row and column in the grid. A reference point
  // is content: the crew measures from it. The tile is looked at as far as its page shows, and as far again as
  // a label reaches, so that nothing a neighbour would have shown is lost with it.
  void choose_tiles() {
    const auto [count, grid] = tile_grid(s_.scale);
    if (count > max_tiles)
      throw Error("plan: at 1:" + std::to_string(s_.scale) + " the site needs " + std::to_string(count) +
                  " sheets (more than " + std::to_string(max_tiles) +
                  "); choose a smaller scale such as 1:" + std::to_string(fit_scale_));
    const double reach = (inner + 64.0) / ppm_of(s_.scale);
    auto shows_content = [&, index = scene::ContentIndex(in_)](const Tile& t) {
      const Eigen::Vector4d seen = t.rect + Eigen::Vector4d(-reach, -reach, reach, reach);
      for (const auto* r : {&d_.list.ref_a, &d_.list.ref_b})
        if (model::segment_meets_rectangle(r->p, r->p, seen)) return true;
      return index.meets(seen);
    };
    for (const auto& t : grid)
      if (shows_content(t)) tiles_.push_back(t);
    const size_t empty = grid.size() - tiles_.size();
    tiled_ = true;
    s_.tiles = static_cast<int>(tiles_.size());
    s_.overview_scale = fit_scale_;
    s_.notes.push_back("at 1:" + std::to_string(s_.scale) + " the site does not fit on one " + (a3_ ? "A3" : "A4") +
                       " sheet: an overview at 1:" + std::to_string(fit_scale_) + " and " +
                       std::to_string(tiles_.size()) + (tiles_.size() == 1 ? " tile follows" : " tiles follow") +
                       (empty ? " (" + std::to_string(empty) + " of empty floor left out)" : std::string()));
  }

  void decorate(std::vector<scene::Item>& items) const {
    items.emplace_back(box(margin_ - 4, margin_ - 4, s_.width - 2 * margin_ + 8, s_.height - 2 * margin_ + 8,
                           scene::none, {ink, 1.2f}));
    items.emplace_back(
        box(drawing_box_[0], drawing_box_[1], drawing_box_[2], drawing_box_[3], scene::none, {rule, 0.8f}));
    axis_titles(drawing_box_, items);
    fails_banner(d_, drawing_box_, items);
  }

  // Legend and scale bar at the top of the column; returns where the column goes on below them.
  double column_head(int scale, std::vector<scene::Item>& items) const {
    const double lh = legend(d_, cx_, margin_, column_, items), y = margin_ + lh + 4;
    north_arrow(p_.sheet.north_deg, {cx_ + column_ - 24.0, y + 30.0}, items);
    return y + std::max(58.0, scale_bar(scale, cx_, y, column_, items));
  }

  int sheet_scale() const { return tiled_ ? fit_scale_ : s_.scale; }
  int tile_scale() const { return tiled_ ? s_.scale : 0; }

  // Page 1: the drawing (or the overview with the tiles marked), legend, table start and title block.
  void first_page() {
    SheetPage first;
    decorate(first.items);
    if (tiled_) {
      scene::View v;
      v.width = static_cast<int>(drawing_box_[2]);
      v.height = static_cast<int>(drawing_box_[3]);
      v.px_per_m = ppm_of(fit_scale_);
      v.centre = middle_;
      for (size_t i = 0; i < tiles_.size(); ++i) {
        const auto& t = tiles_[i];
        const Point a = v.to_pixel({t.rect[0], t.rect[3]}) + drawing_box_.head<2>(),
                    b = v.to_pixel({t.rect[2], t.rect[1]}) + drawing_box_.head<2>();
        first.items.emplace_back(box(a.x(), a.y(), b.x() - a.x(), b.y() - a.y(), scene::none, {reference_ink, 0.8f}));
        first.items.emplace_back(
            text(a.x() + 3, a.y() + 3, "sheet " + std::to_string(i + 2), 7.0f, Anchor::top_left, reference_ink));
      }
    }
    first.drawing = drawing(sheet_scale(), middle_, !tiled_, first.items);
    const double table_y = column_head(sheet_scale(), first.items);
    // The number of sheets depends on how the table runs on; the title blocks are written once it is known.
    std::vector<scene::Item> scratch;
    const double tb_height =
        title_block(d_, sheet_scale(), tile_scale(), 1, 1, cx_, s_.height - margin_, column_, scratch);
    heights_missing_ = std::any_of(d_.list.rows.begin(), d_.list.rows.end(), [](const auto& r) { return !r.height; });
    const double note_h = heights_missing_ ? 10.0 : 0.0;
    next_row_ = table(d_, 0, cx_, table_y + 14, column_, s_.height - margin_ - table_y - 14 - tb_height - 8 - note_h,
                      first.items);
    first.items.emplace_back(text(cx_, table_y, "Markers", 10.0f));
    if (heights_missing_)
      first.items.emplace_back(text(cx_, s_.height - margin_ - tb_height - 6, no_height, 6.5f, Anchor::bottom_left));
    s_.pages.push_back(std::move(first));
  }

  void tile_pages() {
    for (const auto& t : tiles_) {
      SheetPage page;
      decorate(page.items);
      page.drawing =
          drawing(s_.scale, {0.5 * (t.rect[0] + t.rect[2]), 0.5 * (t.rect[1] + t.rect[3])}, true, page.items);
      column_head(s_.scale, page.items);
      s_.pages.push_back(std::move(page));
      what_.push_back("Tile: row " + std::to_string(t.row + 1) + ", column " + std::to_string(t.col + 1) +
                      " at 1:" + std::to_string(s_.scale) + " (overview: sheet 1)");
    }
  }

  void table_pages() {
    while (next_row_ < d_.list.rows.size()) {
      SheetPage more;
      more.items.emplace_back(box(margin_ - 4, margin_ - 4, s_.width - 2 * margin_ + 8, s_.height - 2 * margin_ + 8,
                                  scene::none, {ink, 1.2f}));
      more.items.emplace_back(text(margin_, margin_, "Markers (continued)", 10.0f));
      // Each table sheet says why its heights are "-": a crew member may hold this sheet alone.
      if (heights_missing_) more.items.emplace_back(text(s_.width - margin_, margin_, no_height, 6.5f, Anchor::top_right));
      next_row_ = table(d_, next_row_, margin_, margin_ + 14, s_.width - 2 * margin_, s_.height - 2 * margin_ - 14 - 40,
                        more.items);
      s_.pages.push_back(std::move(more));
      what_.push_back("Marker table, continued");
    }
  }

  void title_blocks() {
    const int pages = static_cast<int>(s_.pages.size());
    title_block(d_, sheet_scale(), tile_scale(), 1, pages, cx_, s_.height - margin_, column_, s_.pages[0].items);
    for (int i = 1; i < pages; ++i)
      title_strip(d_, what_[i - 1], i + 1, pages, s_.width - margin_, s_.height - margin_, column_, s_.pages[i].items);
  }

  static constexpr double margin_ = 10.0 * pt_per_mm;
  static constexpr double inner = 16.0;  // pt kept free inside the drawing box
  static constexpr const char* no_height = "h m \"-\": no height set; mount in the sensor's plane";
  project::Project p_;
  const SheetOptions& o_;
  const TextMeasure measure_;
  Document d_;
  Sheet s_;
  bool a3_ = false, tiled_ = false, heights_missing_ = false;
  double column_ = 0.0, cx_ = 0.0;
  Eigen::Vector4d drawing_box_ = Eigen::Vector4d::Zero(), content_ = Eigen::Vector4d::Zero();
  double cw_ = 0.0, ch_ = 0.0;
  Point middle_ = Point::Zero();
  int fit_scale_ = 0;
  scene::SceneInput in_;
  scene::LayerSet layers_ = scene::LayerSet::none();
  scene::BuildOptions bo_;
  std::vector<Tile> tiles_;
  size_t next_row_ = 0;
  std::vector<std::string> what_;  // the strip's text for each page after the first
};

}  // namespace

Sheet build_sheet(const project::Project& p, const estimation::ProjectAnalysis* analysis, const SheetOptions& o) {
  return SheetBuilder(p, analysis, o).build();
}

Paper parse_paper(const std::string& s) {
  std::string l = s;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (l == "a4") return Paper::a4;
  if (l == "a3") return Paper::a3;
  throw Error("unknown paper \"" + s + "\": use A4 or A3");
}

}  // namespace waymark::sheet

