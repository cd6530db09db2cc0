// Sheets a crew can install from (issue 33 point 4): the default PDF of the distribution centre tiles the
// site where its labels would collide, and on no sheet do two printed texts overlap, measured with the
// font metrics the PDF is set in.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/estimation/analysis.hpp"
#include "core/installation/installation_list.hpp"
#include "core/jobs/export.hpp"
#include "core/project/project_file.hpp"
#include "core/sheet/cairo_sink.hpp"
#include "core/sheet/plan_sheet.hpp"
#include "support/examples.hpp"

namespace waymark {
namespace {

struct Printed {
  Eigen::Vector4d box;  // page pt
  std::string text;
};

// Every text a page prints where it shows: the page's own, and the drawing's clipped to its box.
std::vector<Printed> printed_texts(const sheet::SheetPage& page, const sheet::TextMeasure& m) {
  std::vector<Printed> out;
  const scene::View page_view;
  for (const auto& it : page.items)
    if (const auto* t = std::get_if<scene::Text>(&it); t && !t->text.empty())
      out.push_back({m.box(*t, page_view), t->text});
  if (!page.drawing) return out;
  const auto& d = *page.drawing;
  auto add = [&](const scene::Text& t) {
    if (t.text.empty()) return;
    Eigen::Vector4d b = m.box(t, d.view) + Eigen::Vector4d(d.box[0], d.box[1], d.box[0], d.box[1]);
    b << std::max(b[0], d.box[0]), std::max(b[1], d.box[1]), std::min(b[2], d.box[0] + d.box[2]),
        std::min(b[3], d.box[1] + d.box[3]);
    if (b[2] > b[0] && b[3] > b[1]) out.push_back({b, t.text});
  };
  for (const auto& layer : d.scene.layers)
    for (const auto& it : layer.items)
      if (const auto* t = std::get_if<scene::Text>(&it)) add(*t);
  for (const auto& g : d.groups)
    for (const auto& it : g.items)
      if (const auto* t = std::get_if<scene::Text>(&it)) add(*t);
  return out;
}

// Pairs of texts whose boxes overlap by more than a hair (0.05 pt each way), found by a sweep over x.
std::vector<std::pair<Printed, Printed>> overlapping(std::vector<Printed> v) {
  std::sort(v.begin(), v.end(), [](const Printed& a, const Printed& b) { return a.box[0] < b.box[0]; });
  std::vector<std::pair<Printed, Printed>> out;
  constexpr double hair = 0.05;
  for (size_t i = 0; i < v.size(); ++i)
    for (size_t j = i + 1; j < v.size() && v[j].box[0] < v[i].box[2] - hair; ++j) {
      const auto &a = v[i].box, &b = v[j].box;
      if (std::min(a[2], b[2]) - std::max(a[0], b[0]) > hair && std::min(a[3], b[3]) - std::max(a[1], b[1]) > hair)
        out.emplace_back(v[i], v[j]);
    }
  return out;
}

std::string describe(const Printed& p) {
  std::ostringstream s;
  s << "\"" << p.text << "\" at (" << p.box[0] << ", " << p.box[1] << ")";
  return s.str();
}

class DistributionCentreSheet : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto path = test_support::source_dir / "projects" / "distribution-centre-240x160.json";
    project_ = new project::Project(project::load_project(path).project);
    analysis_ = new estimation::ProjectAnalysis(estimation::analyze(*project_));
    jobs::ExportRequest r;
    r.format = "pdf";
    r.today = "2026-12-22";
    options_ = new exports::ExportOptions(jobs::export_options(*project_, r));
    sheet_ = new sheet::Sheet(sheet::build_sheet(*project_, analysis_, options_->sheet));
  }
  static void TearDownTestSuite() {
    delete sheet_;
    delete options_;
    delete analysis_;
    delete project_;
  }
  static project::Project* project_;
  static estimation::ProjectAnalysis* analysis_;
  static exports::ExportOptions* options_;
  static sheet::Sheet* sheet_;
};
project::Project* DistributionCentreSheet::project_ = nullptr;
estimation::ProjectAnalysis* DistributionCentreSheet::analysis_ = nullptr;
exports::ExportOptions* DistributionCentreSheet::options_ = nullptr;
sheet::Sheet* DistributionCentreSheet::sheet_ = nullptr;

TEST_F(DistributionCentreSheet, TilesAtALegibleScaleWithAnOverview) {
  const auto& s = *sheet_;
  // 240 m x 160 m fits one A4 sheet at 1:1500, where 1,651 labels cannot be read; the default tiles it.
  EXPECT_EQ(s.overview_scale, 1500);
  EXPECT_LE(s.scale, 250);
  EXPECT_GE(s.scale, 100);
  EXPECT_GT(s.tiles, 1);
  EXPECT_TRUE(std::any_of(s.notes.begin(), s.notes.end(),
                          [](const std::string& n) { return n.find("would collide at 1:1500") != std::string::npos; }));
  // Every marker's number is printed on some tile.
  std::vector<int> labelled(project_->landmarks.size() + 1, 0);
  for (int t = 1; t <= s.tiles; ++t)
    for (const auto& g : s.pages[t].drawing->groups)
      if (g.id.rfind("marker-", 0) == 0 && g.items.size() > 1) labelled.at(std::stoi(g.id.substr(7))) = 1;
  EXPECT_EQ(std::count(labelled.begin() + 1, labelled.end(), 1), static_cast<long>(project_->landmarks.size()));
}

TEST_F(DistributionCentreSheet, NoTwoLabelsOverlapOnAnySheet) {
  const sheet::TextMeasure m;
  size_t texts = 0;
  for (size_t i = 0; i < sheet_->pages.size(); ++i) {
    const auto printed = printed_texts(sheet_->pages[i], m);
    texts += printed.size();
    const auto bad = overlapping(printed);
    EXPECT_TRUE(bad.empty()) << "sheet " << i + 1 << ": " << bad.size() << " overlaps, first "
                             << describe(bad.front().first) << " and " << describe(bad.front().second);
  }
  EXPECT_GT(texts, 2 * project_->landmarks.size());  // the tiles' labels and the table's cells
}

TEST_F(DistributionCentreSheet, TextStaysInsideTheFrameAndItsBlock) {
  const sheet::TextMeasure m;
  const double margin = 10.0 * 72.0 / 25.4, right = sheet_->width - margin, bottom = sheet_->height - margin;
  for (size_t i = 0; i < sheet_->pages.size(); ++i)
    for (const auto& t : printed_texts(sheet_->pages[i], m)) {
      EXPECT_GE(t.box[0], margin - 0.5) << "sheet " << i + 1 << ": " << describe(t);
      EXPECT_LE(t.box[2], right + 0.5) << "sheet " << i + 1 << ": " << describe(t);
      EXPECT_LE(t.box[3], bottom + 0.5) << "sheet " << i + 1 << ": " << describe(t);
    }
  // The title block's lines (it is the last white box on sheet 1) lie inside it.
  const auto& first = sheet_->pages[0];
  const scene::Polygon* block = nullptr;
  for (const auto& it : first.items)
    if (const auto* g = std::get_if<scene::Polygon>(&it); g && g->fill == scene::rgb(255, 255, 255)) block = g;
  ASSERT_NE(block, nullptr);
  const double x0 = block->points[0].x(), y0 = block->points[0].y(), x1 = block->points[2].x(),
               y1 = block->points[2].y();
  int inside = 0;
  const scene::View page_view;
  for (const auto& it : first.items)
    if (const auto* t = std::get_if<scene::Text>(&it)) {
      const auto b = m.box(*t, page_view);
      if (b[1] < y0 || b[1] > y1 || b[0] < x0) continue;  // not one of the block's lines
      ++inside;
      EXPECT_LE(b[2], x1 - 2.0) << describe({b, t->text});
    }
  EXPECT_GE(inside, 9);
}

// Issue 47 point 7: no marker label is cut by the drawing's frame (the overview printed "65 #939" for
// "1665 #939" at its left edge): a label is printed whole inside the drawing, or not at all.
TEST_F(DistributionCentreSheet, NoMarkerLabelIsCutByTheFrame) {
  const sheet::TextMeasure m;
  int labels = 0;
  for (size_t i = 0; i < sheet_->pages.size(); ++i) {
    const auto& page = sheet_->pages[i];
    if (!page.drawing) continue;
    const auto& d = *page.drawing;
    for (const auto& g : d.groups)
      for (const auto& it : g.items)
        if (const auto* t = std::get_if<scene::Text>(&it); t && !t->text.empty()) {
          const auto b = m.box(*t, d.view);
          const bool shows = b[2] > 0 && b[0] < d.box[2] && b[3] > 0 && b[1] < d.box[3];
          if (!shows) continue;
          ++labels;
          EXPECT_TRUE(b[0] >= -0.5 && b[1] >= -0.5 && b[2] <= d.box[2] + 0.5 && b[3] <= d.box[3] + 0.5)
              << "sheet " << i + 1 << ": \"" << t->text << "\" runs over the frame";
        }
  }
  EXPECT_GT(labels, static_cast<int>(project_->landmarks.size()));
}

// Issue 47 point 7: each sheet's title block or strip gives its own scale (the overview said 1:200, the
// tiles' scale), and every sheet of the marker table says why its heights are "-".
TEST_F(DistributionCentreSheet, EachSheetGivesItsOwnScaleAndWhyHeightsAreMissing) {
  auto texts_of = [](const sheet::SheetPage& page) {
    std::string all;
    for (const auto& it : page.items)
      if (const auto* t = std::get_if<scene::Text>(&it)) all += t->text + "\n";
    return all;
  };
  const std::string first = texts_of(sheet_->pages[0]);
  EXPECT_NE(first.find("Scale 1:1500 (overview; the tiles 1:" + std::to_string(sheet_->scale) + ")"), std::string::npos)
      << first;
  int tables = 0;
  for (size_t i = 1; i < sheet_->pages.size(); ++i) {
    const std::string page = texts_of(sheet_->pages[i]);
    if (page.find("Markers (continued)") == std::string::npos) continue;
    ++tables;
    EXPECT_NE(page.find("no height set"), std::string::npos) << "sheet " << i + 1;
  }
  EXPECT_GT(tables, 10);
  EXPECT_NE(first.find("no height set"), std::string::npos);
}

// The scale bar is in the column, never on the drawing where it could cover a marker.
TEST_F(DistributionCentreSheet, TheScaleBarIsBesideTheDrawing) {
  for (size_t i = 0; i <= static_cast<size_t>(sheet_->tiles); ++i) {
    const auto& page = sheet_->pages[i];
    ASSERT_TRUE(page.drawing);
    for (const auto& layer : page.drawing->scene.layers) EXPECT_NE(layer.id, scene::LayerId::scale_bar);
    const int scale = i == 0 ? sheet_->overview_scale : sheet_->scale;
    bool found = false;
    for (const auto& it : page.items)
      if (const auto* t = std::get_if<scene::Text>(&it); t && t->text == "Scale 1:" + std::to_string(scale)) {
        found = true;
        EXPECT_GT(t->position.x(), page.drawing->box[0] + page.drawing->box[2]);
      }
    EXPECT_TRUE(found) << "sheet " << i + 1;
  }
}

// The PDF written holds the sheets built.
TEST_F(DistributionCentreSheet, ThePdfHoldsEverySheet) {
  const auto out = test_support::scratch_file("sheet_labels", "dc.pdf");
  jobs::ExportRequest r;
  r.format = "pdf";
  r.out = out;
  r.today = "2026-12-22";
  r.analysis = std::make_shared<estimation::ProjectAnalysis>(*analysis_);
  jobs::run_export(*project_, r);
  std::ifstream f(out, std::ios::binary);
  const std::string pdf((std::istreambuf_iterator<char>(f)), {});
  const std::regex page(R"(/Type\s*/Page[^s])");
  EXPECT_EQ(static_cast<size_t>(std::distance(std::sregex_iterator(pdf.begin(), pdf.end(), page), {})),
            sheet_->pages.size());
}

// T1's figure eight in one corner of a 100 m hall, at 1:100: the tiles over empty floor are left out, the
// others keep their place in the grid, and every marker is still on a tile.
TEST(SheetTiles, EmptyFloorIsNotPrinted) {
  auto p = project::load_project(test_support::source_dir / "projects" / "t1-figure-eight-range-bearing.json").project;
  p.bounds << 0.0, 0.0, 100.0, 100.0;
  sheet::SheetOptions o;
  o.scale = 100;
  const auto s = sheet::build_sheet(p, nullptr, o);
  ASSERT_GT(s.tiles, 0);
  // A 1:100 tile of A4's drawing is under 20 m on a side: 100 m needs at least 6 x 6 of them.
  const auto note = std::find_if(s.notes.begin(), s.notes.end(), [](const std::string& n) {
    return n.find("of empty floor left out") != std::string::npos;
  });
  ASSERT_NE(note, s.notes.end());
  const int left_out = std::stoi(note->substr(note->rfind('(') + 1));
  EXPECT_GE(s.tiles + left_out, 36);
  EXPECT_LE(s.tiles, 5) << "the 15 m figure eight lies on at most 2 x 2 tiles, reference point B on one more";
  std::vector<int> labelled(p.landmarks.size() + 1, 0);
  for (int t = 1; t <= s.tiles; ++t) {
    const auto& g = s.pages[t].drawing->groups;
    for (const auto& m : g)
      if (m.id.rfind("marker-", 0) == 0) labelled.at(std::stoi(m.id.substr(7))) = 1;
  }
  EXPECT_EQ(std::count(labelled.begin() + 1, labelled.end(), 1), static_cast<long>(p.landmarks.size()));
}

// Heights come from what the model knows: the profile's sensor plane for reflectors (NAV350), else "-".
TEST(SheetHeights, FilledFromTheProfileAndCeiling) {
  auto p = project::load_project(test_support::source_dir / "projects" / "warehouse-60x40-nav350-racks.json").project;
  auto list = installation::installation_list(p);
  ASSERT_FALSE(list.rows.empty());
  for (const auto& r : list.rows) {
    const auto own = std::find_if(p.landmarks.begin(), p.landmarks.end(), [&](const auto& l) { return l.id == r.id; });
    ASSERT_TRUE(r.height.has_value()) << r.id;
    EXPECT_DOUBLE_EQ(*r.height, own->height.value_or(p.robot.landmark_height.value_or(p.robot.sensor_height)));
  }
  p.ceiling_height = 9.5;
  p.robot.landmark_height.reset();
  for (auto& l : p.landmarks) l.height.reset();
  list = installation::installation_list(p);
  for (const auto& r : list.rows) EXPECT_DOUBLE_EQ(r.height.value_or(0.0), 9.5);
  p.ceiling_height.reset();
  p.robot.sensor_height = 0.0;  // the papers' planar model: no height known
  list = installation::installation_list(p);
  for (const auto& r : list.rows) EXPECT_FALSE(r.height.has_value());
}

}  // namespace
}  // namespace waymark
