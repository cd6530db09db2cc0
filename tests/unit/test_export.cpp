// Plans out: every export read back with a real reader (CSV parsed, JSON, SVG as XML, PDF's structure,
// DXF through dxflib, glTF through assimp, the NAV350 lines) and compared with the project.
#include <assimp/scene.h>
#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "core/base/error.hpp"
#include "core/estimation/analysis.hpp"
#include "core/exports/export_plan.hpp"
#include "core/imports/asbuilt.hpp"
#include "core/imports/floorplan_import.hpp"
#include "core/installation/marker_codes.hpp"
#include "core/project/project_file.hpp"
#include "core/scene/geometry.hpp"
#include "support/examples.hpp"
#include "support/xml_check.hpp"

namespace fs = std::filesystem;
using namespace waymark;

namespace {

std::string fmt3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

project::Project example(const char* name = "t5-pick-place-range-bearing.json") {
  return project::load_project(fs::path(WAYMARK_SOURCE_DIR) / "projects" / name).project;
}

// Everything dxflib hands us, by layer.
struct DxfCollector : DL_CreationAdapter {
  std::set<std::string> layers, blocks;
  std::vector<DL_InsertData> inserts;
  std::vector<std::map<std::string, std::string>> attributes;  // per insert, tag -> value
  bool in_block = false;
  void addBlock(const DL_BlockData& d) override { blocks.insert(d.name), in_block = true; }
  void endBlock() override { in_block = false; }
  void addInsert(const DL_InsertData& d) override {
    if (in_block) return;
    inserts.push_back(d);
    attributes.emplace_back();
  }
  void addAttribute(const DL_AttributeData& d) override {
    if (!attributes.empty() && !in_block) attributes.back()[d.tag] = d.text;
  }
  std::map<std::string, std::vector<Eigen::Vector2d>> points;
  std::map<std::string, int> polylines, circles, texts;
  std::vector<std::string> text_values;
  void addLayer(const DL_LayerData& d) override { layers.insert(d.name); }
  void addPoint(const DL_PointData& d) override { points[getAttributes().getLayer()].emplace_back(d.x, d.y); }
  void addPolyline(const DL_PolylineData&) override { ++polylines[getAttributes().getLayer()]; }
  void addCircle(const DL_CircleData&) override { ++circles[getAttributes().getLayer()]; }
  void addText(const DL_TextData& d) override {
    ++texts[getAttributes().getLayer()];
    text_values.push_back(d.text);
  }
};

}  // namespace

TEST(Export, FormatsParse) {
  EXPECT_EQ(exports::parse_export_format("PDF"), exports::ExportFormat::pdf);
  EXPECT_EQ(exports::parse_export_format("nav350"), exports::ExportFormat::nav350);
  EXPECT_THROW(exports::parse_export_format("docx"), Error);
  EXPECT_EQ(installation::marker_family("DICT_4X4_50").name, "aruco_4x4_50");
  EXPECT_EQ(installation::marker_family("tag36h11").size, 587);
  EXPECT_THROW(installation::marker_family("qr"), Error);
}

TEST(Export, CsvMatchesTheProject) {
  const auto p = example();
  const fs::path out = test_support::scratch_file("export", "list.csv");
  exports::ExportOptions o;
  o.sheet.installation.family = "apriltag_36h11";
  exports::export_plan(p, exports::ExportFormat::csv, out, o);
  auto rows = installation::parse_csv(slurp(out));
  // Issue 46 point 6: the header first, one row per marker, nothing after them; the notes beside the list.
  ASSERT_EQ(rows.size(), p.landmarks.size() + 1);
  std::vector<std::string> notes;
  std::istringstream notes_text(slurp(exports::csv_notes_path(out)));
  for (std::string line; std::getline(notes_text, line);) notes.push_back(line);
  ASSERT_EQ(notes.size(), 6u);
  EXPECT_EQ(notes[1].rfind("units: metres", 0), 0u) << notes[1];
  EXPECT_NE(notes[2].find("A at x " + fmt3(p.bounds[0]) + " y " + fmt3(p.bounds[1])), std::string::npos)
      << notes[2];
  EXPECT_NE(notes[2].find("B at x " + fmt3(p.bounds[2]) + " y " + fmt3(p.bounds[1])), std::string::npos)
      << notes[2];
  EXPECT_EQ(notes[3].rfind("yaw_deg: ", 0), 0u) << notes[3];
  EXPECT_EQ(notes[4].rfind("the pose every document writes", 0), 0u) << notes[4];
  EXPECT_EQ(notes[5], "codes: every marker has its own apriltag_36h11 code");
  const auto& head = rows[0];
  auto col = [&](const std::string& n) { return std::find(head.begin(), head.end(), n) - head.begin(); };
  ASSERT_LT(col("dist_B_m"), static_cast<long>(head.size()));
  ASSERT_LT(col("size_m"), static_cast<long>(head.size()));
  std::set<int> codes;
  for (size_t i = 0; i < p.landmarks.size(); ++i) {
    const auto& r = rows[i + 1];
    ASSERT_EQ(r.size(), head.size());
    EXPECT_EQ(r[col("number")], std::to_string(i + 1)) << "rows by number";
    const auto it = std::find_if(p.landmarks.begin(), p.landmarks.end(),
                                 [&](const auto& l) { return l.id == r[col("marker_id")]; });
    ASSERT_NE(it, p.landmarks.end());
    const auto& l = *it;
    EXPECT_EQ(r[col("family")], "apriltag_36h11");
    EXPECT_NEAR(std::stod(r[col("x_m")]), l.x, 5e-4);
    EXPECT_NEAR(std::stod(r[col("y_m")]), l.y, 5e-4);
    // A = the hall's lower-left corner, B = its lower-right corner.
    EXPECT_NEAR(std::stod(r[col("dist_A_m")]), std::hypot(l.x - p.bounds[0], l.y - p.bounds[1]), 5e-4);
    EXPECT_NEAR(std::stod(r[col("dist_B_m")]), std::hypot(l.x - p.bounds[2], l.y - p.bounds[1]), 5e-4);
    const int code = std::stoi(r[col("code")]);
    EXPECT_GE(code, 0);
    EXPECT_LT(code, 587);
    codes.insert(code);
    // The zone is the region the marker sits in.
    std::string zone;
    for (const auto& reg : p.regions)
      if (model::contains(reg.polygon, l.position())) zone += (zone.empty() ? "" : "+") + reg.name;
    EXPECT_EQ(r[col("zone")], zone);
  }
  EXPECT_EQ(codes.size(), p.landmarks.size()) << "codes are unique";
}

// Issue 17: Excel opens the list with its umlauts and, where asked, with ';' and decimal commas; the
// as-built reader takes the list back in either form.
TEST(Export, CsvForExcel) {
  auto p = example();
  p.landmarks[0].label = "S\xC3\xA4ule 3; Halle 2";
  auto list = installation::installation_list(p, {});
  installation::CsvOptions o;
  o.excel = true;
  const std::string a = installation::installation_csv(list, o);
  EXPECT_EQ(a.rfind("\xEF\xBB\xBFnumber,marker_id,", 0), 0u);
  EXPECT_NE(a.find("\r\n"), std::string::npos);
  o.decimal_comma = true;
  const std::string b = installation::installation_csv(list, o);
  EXPECT_EQ(b.rfind("\xEF\xBB\xBFnumber;marker_id;", 0), 0u);
  EXPECT_NE(b.find("\"S\xC3\xA4ule 3; Halle 2\""), std::string::npos) << "a ';' in a field is quoted";
  for (const std::string& text : {a, b}) {
    const auto survey = imports::parse_survey_csv(text, "excel.csv");
    ASSERT_EQ(survey.size(), p.landmarks.size());
    for (const auto& row : list.rows) {
      const auto it = std::find_if(survey.begin(), survey.end(), [&](const auto& s) { return s.id == row.id; });
      ASSERT_NE(it, survey.end());
      EXPECT_NEAR(it->x, row.x, 5e-4);
      EXPECT_NEAR(it->y, row.y, 5e-4);
      EXPECT_EQ(it->code, row.code);
    }
  }
}

// Issue 32 point 8: for Excel a label that begins like a formula is text, not evaluated; the plain CSV
// keeps it as written.
TEST(Export, CsvForExcelWritesFormulaLikeCellsAsText) {
  auto p = example();
  const std::vector<std::string> labels = {"=SUM(A1:A9)", "-2 m", "@here", "plain"};
  ASSERT_GE(p.landmarks.size(), labels.size());
  for (size_t i = 0; i < labels.size(); ++i) p.landmarks[i].label = labels[i];
  const auto list = installation::installation_list(p, {});
  installation::CsvOptions excel;
  excel.excel = true;
  const std::string a = installation::installation_csv(list, excel), plain = installation::installation_csv(list, {});
  for (const auto& l : labels) {
    const bool formula = l[0] != 'p';
    EXPECT_NE(a.find("," + (formula ? "'" + l : l) + ","), std::string::npos) << l;
    EXPECT_NE(plain.find("," + l + ","), std::string::npos) << l;
    EXPECT_EQ(plain.find("'" + l), std::string::npos) << l;
  }
}

// Issue 32 point 8: the title block counts the routes its word is about, of all of them.
TEST(Export, TitleBlockCountsTheFailingRoutesOfAll) {
  auto p = example();
  p.landmarks.clear();  // nothing to localize by: the guarantee fails on every route
  const fs::path out = test_support::scratch_file("export", "failing.svg");
  exports::ExportOptions o;
  o.sheet.scale = 100;
  exports::export_plan(p, exports::ExportFormat::svg, out, o);
  const std::string svg = slurp(out), n = std::to_string(p.trajectories.size());
  EXPECT_NE(svg.find("guarantee FAILS on " + n + " of " + n + " route"), std::string::npos);
  EXPECT_EQ(svg.find("FAILS on 0"), std::string::npos);
}

TEST(Export, MarkerCodesStayForMarkersThatStay) {
  auto p = example("t4-sweep-range-bearing.json");
  const auto first = installation::assign_marker_codes(p, "aruco_4x4_50");
  EXPECT_TRUE(first.changed);
  // Deterministic: the same ids give the same codes, whatever their order.
  auto shuffled = p;
  std::reverse(shuffled.landmarks.begin(), shuffled.landmarks.end());
  EXPECT_EQ(installation::assign_marker_codes(shuffled, "aruco_4x4_50").codes, first.codes);
  installation::store_code_table(p, first);
  EXPECT_FALSE(installation::assign_marker_codes(p, "aruco_4x4_50").changed);
  // A re-plan: one marker goes, two come. The rest keep their codes.
  const std::string gone = p.landmarks[3].id;
  p.landmarks.erase(p.landmarks.begin() + 3);
  for (const char* id : {"N1", "N2"}) {
    project::Landmark l;
    l.id = id;
    l.x = 1, l.y = 1;
    p.landmarks.push_back(l);
  }
  const auto again = installation::assign_marker_codes(p, "aruco_4x4_50");
  EXPECT_TRUE(again.changed);
  for (const auto& [id, code] : first.codes) {
    if (id == gone) continue;
    EXPECT_EQ(again.codes.at(id), code) << id;
  }
  std::set<int> unique;
  for (const auto& [id, code] : again.codes) unique.insert(code);
  EXPECT_EQ(unique.size(), p.landmarks.size());
  // More markers seen together than the family has codes is an error, not a silent duplicate (16h5 has
  // 30): 30 more on one spot of the route, all seen together.
  const Eigen::Vector2d on_route = p.landmarks[0].position();
  for (int i = 0; i < 30; ++i) {
    project::Landmark l;
    l.id = "M" + std::to_string(i);
    l.x = on_route.x() + 0.01 * i, l.y = on_route.y();
    p.landmarks.push_back(l);
  }
  try {
    installation::assign_marker_codes(p, "apriltag_16h5");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs at least"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("families that fit: aruco_4x4_50"), std::string::npos) << e.what();
  }
}

TEST(Export, MarkerCodesAreReusedOnlyByMarkersNeverSeenTogether) {
  // The 60 m x 40 m warehouse: 139 markers, aruco_4x4_50 has 50 codes.
  const auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/warehouse-60x40.json").project;
  const auto t = installation::assign_marker_codes(p, "aruco_4x4_50");
  ASSERT_TRUE(t.reused);
  EXPECT_EQ(t.codes.size(), p.landmarks.size());
  const auto together = installation::seen_together(p);
  int pairs = 0;
  for (size_t i = 0; i < p.landmarks.size(); ++i)
    for (int j : together[i]) {
      EXPECT_NE(t.codes.at(p.landmarks[i].id), t.codes.at(p.landmarks[j].id))
          << p.landmarks[i].id << " and " << p.landmarks[j].id << " are seen together";
      ++pairs;
    }
  EXPECT_GT(pairs, static_cast<int>(p.landmarks.size()));  // the graph is not empty
  // Seen together means: both within fov + the ellipse of the same desired state. Check one pair by hand.
  const auto a = estimation::analyze(p);
  const auto& ta = a.trajectories[0];
  const Eigen::Vector2d x = ta.lin.x[100].head<2>();
  std::vector<int> close;
  for (size_t i = 0; i < p.landmarks.size(); ++i)
    if ((p.landmarks[i].position() - x).norm() <= p.robot.fov) close.push_back(static_cast<int>(i));
  ASSERT_GE(close.size(), 2u);
  const auto& n0 = together[close[0]];
  EXPECT_TRUE(std::find(n0.begin(), n0.end(), close[1]) != n0.end());
  // Stable under a local change: one marker moved far away keeps every other code.
  auto q = p;
  installation::store_code_table(q, t);
  q.landmarks[5].x += 0.05;
  const auto again = installation::assign_marker_codes(q, "aruco_4x4_50");
  int kept = 0;
  for (const auto& [id, c] : t.codes) kept += again.codes.at(id) == c;
  EXPECT_EQ(kept, static_cast<int>(t.codes.size()));
}

TEST(Export, JsonList) {
  const auto p = example();
  const fs::path out = test_support::scratch_file("export", "list.json");
  exports::export_plan(p, exports::ExportFormat::json, out);
  const auto j = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(j["format"], "waymark-installation");
  ASSERT_EQ(j["markers"].size(), p.landmarks.size());
  EXPECT_EQ(j["markers"][0]["marker_id"], p.landmarks[0].id);
  EXPECT_NEAR(j["markers"][0]["x"].get<double>(), p.landmarks[0].x, 1e-12);
  EXPECT_EQ(j["reference_points"].size(), 2u);
}

TEST(Export, SvgIsWellFormedXmlOnA4) {
  const auto p = example();
  const fs::path out = test_support::scratch_file("export", "plan.svg");
  exports::ExportOptions o;
  o.sheet.scale = 100;
  const auto rep = exports::export_plan(p, exports::ExportFormat::svg, out, o);
  const std::string svg = slurp(out);
  std::vector<test::XmlElement> els;
  ASSERT_NO_THROW(els = test::parse_xml(svg));
  ASSERT_FALSE(els.empty());
  EXPECT_EQ(els[0].name, "svg");
  // A4 landscape in pt.
  EXPECT_NEAR(std::stod(els[0].attributes["width"]), 841.89, 0.1);
  EXPECT_NEAR(std::stod(els[0].attributes["height"]), 595.28, 0.1);
  int shapes = 0;
  std::set<std::string> groups;
  for (auto& e : els) {
    shapes += e.name == "polygon" || e.name == "polyline" || e.name == "circle" || e.name == "rect";
    if (e.name == "g") groups.insert(e.attributes["id"]);
  }
  EXPECT_GT(shapes, 50);  // hall, routes, zones, markers, table, title block
  // Issue 17: text is text (searchable), and each marker is a group with its number and code beside it.
  const auto list = installation::installation_list(p, o.sheet.installation);
  for (const auto& r : list.rows) {
    EXPECT_TRUE(groups.count("marker-" + std::to_string(r.number))) << r.number;
    EXPECT_NE(svg.find(">" + std::to_string(r.number) + " #" + std::to_string(r.code) + "</text>"), std::string::npos)
        << r.number;
  }
  for (const char* g : {"reference-A", "reference-B", "layer-trajectories"}) EXPECT_TRUE(groups.count(g)) << g;
  for (const char* t : {">Legend<", ">x (m)<", ">y (m)<", ">N<", ">Sheet 1 of 1<", "Drawn by"})
    EXPECT_NE(svg.find(t), std::string::npos) << t;
  EXPECT_TRUE(rep.notes.empty()) << rep.notes.front();  // 15 m fits at 1:100 on A4
}

// Issue 17: a scale at which the hall does not fit is tiled, never clipped: an overview with the tiles
// marked, one sheet per tile, every sheet numbered.
TEST(Export, ALargeScaleIsTiledWithAnOverview) {
  const auto p = example();
  sheet::SheetOptions o;
  o.scale = 50;
  o.revision = "C";
  o.date = "2026-12-16";
  const auto s = sheet::build_sheet(p, nullptr, o);
  EXPECT_EQ(s.scale, 50);
  EXPECT_GT(s.overview_scale, 50);
  ASSERT_GE(s.tiles, 2);
  ASSERT_GE(s.pages.size(), static_cast<size_t>(s.tiles + 1));
  // Every marker is on some tile's drawing, inside its box.
  const auto list = installation::installation_list(p, o.installation);
  for (const auto& r : list.rows) {
    int on = 0;
    for (int t = 1; t <= s.tiles; ++t) {
      const auto& d = *s.pages[t].drawing;
      const auto q = d.view.to_pixel({r.x, r.y});
      on += q.x() >= 0 && q.y() >= 0 && q.x() <= d.box[2] && q.y() <= d.box[3];
    }
    EXPECT_GE(on, 1) << r.id;
  }
  auto texts = [](const sheet::SheetPage& pg) {
    std::string all;
    for (const auto& it : pg.items)
      if (const auto* t = std::get_if<scene::Text>(&it)) all += t->text + "\n";
    return all;
  };
  const std::string n = std::to_string(s.pages.size());
  EXPECT_NE(texts(s.pages[0]).find("Sheet 1 of " + n), std::string::npos);
  EXPECT_NE(texts(s.pages[0]).find("sheet 2"), std::string::npos) << "the overview names its tiles";
  for (size_t i = 1; i < s.pages.size(); ++i) {
    EXPECT_NE(texts(s.pages[i]).find("Sheet " + std::to_string(i + 1) + " of " + n), std::string::npos) << i;
    EXPECT_NE(texts(s.pages[i]).find("Revision C"), std::string::npos) << i;
  }
  EXPECT_NE(texts(s.pages[0]).find("Date 2026-12-16"), std::string::npos);
}

// A plan whose guarantee fails says so across its drawing.
TEST(Export, AFailingPlanCarriesABanner) {
  auto p = example();
  p.landmarks.resize(1);
  const auto a = estimation::analyze(p);
  ASSERT_FALSE(a.guarantee_holds());
  const auto s = sheet::build_sheet(p, &a, {});
  EXPECT_TRUE(s.fails);
  bool banner = false;
  for (const auto& it : s.pages[0].items)
    if (const auto* t = std::get_if<scene::Text>(&it)) banner |= t->text.rfind("FAILS:", 0) == 0;
  EXPECT_TRUE(banner);
  EXPECT_FALSE(sheet::build_sheet(example(), nullptr, {}).fails);
}

// Labels are placed where they cover no route, zone outline, symbol or other label, on the paper examples.
TEST(Export, MarkerLabelsCoverNothing) {
  for (const char* name : {"t1-figure-eight-range", "t5-pick-place-range", "t2-square-bearing"}) {
    const auto p =
        project::load_project(fs::path(WAYMARK_SOURCE_DIR) / "projects" / (std::string(name) + ".json")).project;
    const auto s = sheet::build_sheet(p, nullptr, {});
    const auto& d = *s.pages[0].drawing;
    std::vector<Eigen::Vector4d> labels;
    for (const auto& g : d.groups)
      for (const auto& it : g.items)
        if (const auto* t = std::get_if<scene::Text>(&it); t && g.id.rfind("marker-", 0) == 0)
          labels.push_back(scene::estimated_text_box(*t, d.view));
    EXPECT_EQ(labels.size(), p.landmarks.size()) << name;
    for (size_t i = 0; i < labels.size(); ++i)
      for (size_t j = i + 1; j < labels.size(); ++j) EXPECT_FALSE(scene::boxes_overlap(labels[i], labels[j])) << name;
    // No label covers a route's drawn polyline (sampled every 0.05 m).
    for (const auto& t : p.trajectories)
      for (size_t i = 0; i + 1 < t.waypoints.size() + (t.closed ? 1 : 0); ++i) {
        const Eigen::Vector2d a = t.waypoints[i].p, b = t.waypoints[(i + 1) % t.waypoints.size()].p;
        for (double u = 0; u <= 1.0; u += 0.05 / std::max(0.05, (b - a).norm())) {
          const auto q = d.view.to_pixel(a + u * (b - a));
          for (const auto& l : labels)
            EXPECT_FALSE(q.x() > l[0] && q.x() < l[2] && q.y() > l[1] && q.y() < l[3]) << name << " route " << t.name;
        }
      }
  }
}

TEST(Export, PdfHasItsPagesAndTableContinues) {
  auto p = example();
  const fs::path out = test_support::scratch_file("export", "plan.pdf");
  exports::export_plan(p, exports::ExportFormat::pdf, out);
  std::string pdf = slurp(out);
  EXPECT_EQ(pdf.rfind("%PDF-1.", 0), 0u);
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
  auto pages = [](const std::string& s) {
    const std::regex page("/Type\\s*/Page[^s]");
    return std::distance(std::sregex_iterator(s.begin(), s.end(), page), std::sregex_iterator());
  };
  EXPECT_EQ(pages(pdf), 1);
  // 120 markers do not fit one page's table: the PDF continues it on further pages; A3 is larger.
  for (int i = 0; i < 120; ++i) {
    project::Landmark l;
    l.id = "X" + std::to_string(i);
    l.x = 0.5 + (i % 12), l.y = 0.5 + i / 12;
    p.landmarks.push_back(l);
  }
  exports::ExportOptions o;
  o.sheet.installation.family = "aruco_4x4_250";
  o.sheet.paper = sheet::Paper::a3;
  exports::export_plan(p, exports::ExportFormat::pdf, out, o);
  pdf = slurp(out);
  EXPECT_GE(pages(pdf), 2);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 1190.55"), std::string::npos);
}

TEST(Export, DxfReadsBackWithDxflib) {
  const auto p = example();
  const fs::path out = test_support::scratch_file("export", "plan.dxf");
  exports::ExportOptions o;
  o.sheet.fov = true;
  exports::export_plan(p, exports::ExportFormat::dxf, out, o);
  DxfCollector c;
  DL_Dxf dxf;
  ASSERT_TRUE(dxf.in(out.string(), &c));
  for (const char* l : {"MARKERS", "ROUTES", "ZONES", "FOV", "FLOORPLAN"}) EXPECT_TRUE(c.layers.count(l)) << l;
  EXPECT_TRUE(c.blocks.count("MARKER"));
  EXPECT_EQ(c.circles["FOV"], static_cast<int>(p.landmarks.size()));
  EXPECT_GE(c.polylines["ROUTES"], static_cast<int>(p.trajectories.size()));
  EXPECT_GE(c.polylines["ZONES"], static_cast<int>(p.regions.size()));
  EXPECT_GE(c.polylines["FLOORPLAN"], 1);
  // One MARKER insert per marker at its position, with its number and code as attributes.
  const auto list = installation::installation_list(p, o.sheet.installation);
  ASSERT_EQ(c.inserts.size(), list.rows.size());
  for (size_t i = 0; i < list.rows.size(); ++i) {
    const auto& r = list.rows[i];
    EXPECT_EQ(c.inserts[i].name, "MARKER");
    EXPECT_NEAR(c.inserts[i].ipx, r.x, 1e-6);
    EXPECT_NEAR(c.inserts[i].ipy, r.y, 1e-6);
    EXPECT_EQ(c.attributes[i]["ID"], std::to_string(r.number));
    EXPECT_EQ(c.attributes[i]["CODE"], std::to_string(r.code));
    EXPECT_EQ(c.attributes[i]["NAME"], r.id);
    EXPECT_EQ(c.attributes[i]["FAMILY"], list.family);
  }
}

// Issue 17: in millimetres ($INSUNITS 4), with Z the mounting height and the view on the drawing.
TEST(Export, DxfInMillimetresWithHeights) {
  auto p = example();
  p.ceiling_height = 6.5;
  p.robot.marker_size = 0.16;
  const fs::path out = test_support::scratch_file("export", "plan-mm.dxf");
  exports::ExportOptions o;
  o.dxf.millimetres = true;
  exports::export_plan(p, exports::ExportFormat::dxf, out, o);
  const std::string text = slurp(out);
  EXPECT_NE(text.find("$INSUNITS\n 70\n4\n"), std::string::npos);
  DxfCollector c;
  DL_Dxf dxf;
  ASSERT_TRUE(dxf.in(out.string(), &c));
  const auto list = installation::installation_list(p, o.sheet.installation);
  ASSERT_EQ(c.inserts.size(), list.rows.size());
  for (size_t i = 0; i < list.rows.size(); ++i) {
    EXPECT_NEAR(c.inserts[i].ipx, 1000 * list.rows[i].x, 1e-3);
    EXPECT_NEAR(c.inserts[i].ipz, 6500.0, 1e-6);
    EXPECT_NEAR(c.inserts[i].sx, 160.0, 1e-6);
    EXPECT_EQ(c.attributes[i]["HEIGHT"], "6500") << "in the drawing's units";
    EXPECT_EQ(c.attributes[i]["SIZE"], "160");
  }
  // The extents hold the hall (in mm).
  const auto ext = text.find("$EXTMAX");
  ASSERT_NE(ext, std::string::npos);
  std::istringstream in(text.substr(ext));
  std::string tag, code, x;
  in >> tag >> code >> x;
  EXPECT_GE(std::stod(x), 1000 * p.bounds[2] - 1e-6);
}

// A second reader: the floor-plan import (assimp for LINE/POLYLINE, our own for the LWPOLYLINEs dxflib
// writes in R2000 files) reads the plan back in place; the header names AutoCAD 2000.
TEST(Export, DxfReadsBackThroughTheFloorPlanImport) {
  const auto p = example();
  const fs::path out = test_support::scratch_file("export", "plan-reimport.dxf");
  exports::export_plan(p, exports::ExportFormat::dxf, out, {});
  std::stringstream text;
  text << std::ifstream(out).rdbuf();
  EXPECT_NE(text.str().find("$ACADVER"), std::string::npos);
  EXPECT_NE(text.str().find("AC1015"), std::string::npos);
  const auto outlines = imports::import_floorplan(out, {}).plan.all_outlines();
  ASSERT_FALSE(outlines.empty());
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& o : outlines)
    for (const auto& q : o) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  // The hall outline spans the project's bounds; every waypoint lies inside what was read.
  EXPECT_NEAR(lo.x(), p.bounds[0], 1e-6);
  EXPECT_NEAR(lo.y(), p.bounds[1], 1e-6);
  EXPECT_NEAR(hi.x(), p.bounds[2], 1e-6);
  EXPECT_NEAR(hi.y(), p.bounds[3], 1e-6);
  for (const auto& t : p.trajectories)
    for (const auto& w : t.waypoints)
      EXPECT_TRUE((w.p.array() >= lo.array()).all() && (w.p.array() <= hi.array()).all());
}

TEST(Export, GltfCeilingWithMarkersReadsBack) {
  const auto p = example();
  const auto list = installation::installation_list(p, {});
  for (auto fmt : {exports::ExportFormat::gltf, exports::ExportFormat::glb}) {
    const fs::path out =
        test_support::scratch_file("export", fmt == exports::ExportFormat::glb ? "ceiling.glb" : "ceiling.gltf");
    exports::ExportOptions o;
    o.ceiling_height = 6.0;
    exports::export_plan(p, fmt, out, o);
    Assimp::Importer imp;
    const aiScene* s = imp.ReadFile(out.string(), 0);
    ASSERT_TRUE(s) << imp.GetErrorString();
    EXPECT_EQ(s->mNumMeshes, 2u) << "the ceiling and one marker mesh that every marker node shares";
    // Each marker is a node whose transform puts its pivot at the marker's pose, the centre of its face (issue
    // 46 point 2): at the height the plan gives it, not under the ceiling drawn at 6 m.
    std::map<std::string, aiMatrix4x4> nodes;
    std::function<void(const aiNode*)> walk = [&](const aiNode* n) {
      nodes[n->mName.C_Str()] = n->mTransformation;
      for (unsigned i = 0; i < n->mNumChildren; ++i) walk(n->mChildren[i]);
    };
    walk(s->mRootNode);
    for (const auto& r : list.rows) {
      const std::string name =
          std::to_string(r.number) + " " + r.id + " (" + list.family + " " + std::to_string(r.code) + ")";
      ASSERT_TRUE(nodes.count(name)) << name;
      const auto& m = nodes[name];
      EXPECT_NEAR(m.a4, r.x, 1e-5);
      EXPECT_NEAR(m.b4, r.z, 1e-5);
      EXPECT_NEAR(m.c4, -r.y, 1e-5);
    }
    double ymax = -1;
    for (unsigned v = 0; v < s->mMeshes[0]->mNumVertices; ++v)
      ymax = std::max<double>(ymax, s->mMeshes[0]->mVertices[v].y);
    EXPECT_NEAR(ymax, 6.0, 1e-5);
    // No extension is declared that nothing uses.
    if (fmt == exports::ExportFormat::gltf) EXPECT_EQ(slurp(out).find("extensionsUsed"), std::string::npos);
  }
}

TEST(Export, Nav350Layout) {
  const auto p = example();
  const fs::path out = test_support::scratch_file("export", "layout.txt");
  exports::ExportOptions o;
  o.nav350.type = 2;
  o.nav350.subtype = 3;
  o.nav350.size_mm = 80;
  o.nav350.layer = 4;
  const auto rep = exports::export_plan(p, exports::ExportFormat::nav350, out, o);
  const auto list = installation::installation_list(p, {});
  std::istringstream in(slurp(out));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.rfind("globID x_mm y_mm type subtype size_mm", 0), 0u) << "the header SOPAS writes";
  size_t n = 0;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    long id, x, y, type, sub, size, layer;
    ASSERT_TRUE(f >> id >> x >> y >> type >> sub >> size >> layer) << line;
    const auto& r = list.rows[n];
    EXPECT_EQ(id, r.number);
    EXPECT_EQ(x, std::lround(r.x * 1000));
    EXPECT_EQ(y, std::lround(r.y * 1000));
    EXPECT_EQ(type, 2);
    EXPECT_EQ(sub, 3);
    EXPECT_EQ(size, 80);
    EXPECT_EQ(layer, 4);
    ++n;
  }
  EXPECT_EQ(n, p.landmarks.size());
  // The example's profile is no laser scanner: said; and reflectors go in the scan plane.
  ASSERT_EQ(rep.notes.size(), 2u);
  EXPECT_NE(rep.notes[0].find("not a laser scanner's"), std::string::npos);
  EXPECT_NE(rep.notes[1].find("scanner's plane"), std::string::npos);
}
