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
#include "core/io/asbuilt.hpp"
#include "core/io/export_plan.hpp"
#include "core/io/floorplan_import.hpp"
#include "core/io/marker_codes.hpp"
#include "core/project/project_file.hpp"
#include "support/xml_check.hpp"

namespace fs = std::filesystem;
using namespace waymark;

namespace {

std::string fmt3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("waymark_export_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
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
  std::set<std::string> layers;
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
  EXPECT_EQ(io::parse_export_format("PDF"), io::ExportFormat::pdf);
  EXPECT_EQ(io::parse_export_format("nav350"), io::ExportFormat::nav350);
  EXPECT_THROW(io::parse_export_format("docx"), Error);
  EXPECT_EQ(io::marker_family("DICT_4X4_50").name, "aruco_4x4_50");
  EXPECT_EQ(io::marker_family("tag36h11").size, 587);
  EXPECT_THROW(io::marker_family("qr"), Error);
}

TEST(Export, CsvMatchesTheProject) {
  const auto p = example();
  const fs::path out = scratch("list.csv");
  io::ExportOptions o;
  o.sheet.installation.family = "apriltag_36h11";
  io::export_plan(p, io::ExportFormat::csv, out, o);
  auto rows = io::parse_csv(slurp(out));
  // Two note lines: the units and frame, and where the reference points are.
  ASSERT_EQ(rows.size(), p.landmarks.size() + 3);
  EXPECT_EQ(rows[0][0].rfind("# units: metres", 0), 0u) << rows[0][0];
  EXPECT_NE(rows[1][0].find("A at x " + fmt3(p.bounds[0]) + " y " + fmt3(p.bounds[1])), std::string::npos) << rows[1][0];
  EXPECT_NE(rows[1][0].find("B at x " + fmt3(p.bounds[2]) + " y " + fmt3(p.bounds[1])), std::string::npos) << rows[1][0];
  rows.erase(rows.begin(), rows.begin() + 2);
  const auto& head = rows[0];
  auto col = [&](const std::string& n) { return std::find(head.begin(), head.end(), n) - head.begin(); };
  ASSERT_LT(col("dist_B_m"), static_cast<long>(head.size()));
  ASSERT_LT(col("size_m"), static_cast<long>(head.size()));
  std::set<int> codes;
  for (size_t i = 0; i < p.landmarks.size(); ++i) {
    const auto& r = rows[i + 1];
    ASSERT_EQ(r.size(), head.size());
    EXPECT_EQ(r[col("number")], std::to_string(i + 1)) << "rows by number";
    const auto it = std::find_if(p.landmarks.begin(), p.landmarks.end(), [&](const auto& l) { return l.id == r[col("marker_id")]; });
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
  auto list = io::installation_list(p, {});
  io::CsvOptions o;
  o.excel = true;
  const std::string a = io::installation_csv(list, o);
  EXPECT_EQ(a.rfind("\xEF\xBB\xBF# units", 0), 0u);
  EXPECT_NE(a.find("\r\n"), std::string::npos);
  o.decimal_comma = true;
  const std::string b = io::installation_csv(list, o);
  EXPECT_NE(b.find("number;marker_id;"), std::string::npos);
  EXPECT_NE(b.find("\"S\xC3\xA4ule 3; Halle 2\""), std::string::npos) << "a ';' in a field is quoted";
  for (const std::string& text : {a, b}) {
    const auto survey = io::parse_survey_csv(text, "excel.csv");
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

TEST(Export, MarkerCodesStayForMarkersThatStay) {
  auto p = example("t4-sweep-range-bearing.json");
  const auto first = io::assign_marker_codes(p, "aruco_4x4_50");
  EXPECT_TRUE(first.changed);
  // Deterministic: the same ids give the same codes, whatever their order.
  auto shuffled = p;
  std::reverse(shuffled.landmarks.begin(), shuffled.landmarks.end());
  EXPECT_EQ(io::assign_marker_codes(shuffled, "aruco_4x4_50").codes, first.codes);
  io::store_code_table(p, first);
  EXPECT_FALSE(io::assign_marker_codes(p, "aruco_4x4_50").changed);
  // A re-plan: one marker goes, two come. The rest keep their codes.
  const std::string gone = p.landmarks[3].id;
  p.landmarks.erase(p.landmarks.begin() + 3);
  for (const char* id : {"N1", "N2"}) {
    project::Landmark l;
    l.id = id;
    l.x = 1, l.y = 1;
    p.landmarks.push_back(l);
  }
  const auto again = io::assign_marker_codes(p, "aruco_4x4_50");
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
    io::assign_marker_codes(p, "apriltag_16h5");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs at least"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("families that fit: aruco_4x4_50"), std::string::npos) << e.what();
  }
}

TEST(Export, MarkerCodesAreReusedOnlyByMarkersNeverSeenTogether) {
  // The 60 m x 40 m warehouse: 139 markers, aruco_4x4_50 has 50 codes.
  const auto p = project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/warehouse-60x40.json").project;
  const auto t = io::assign_marker_codes(p, "aruco_4x4_50");
  ASSERT_TRUE(t.reused);
  EXPECT_EQ(t.codes.size(), p.landmarks.size());
  const auto together = io::seen_together(p);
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
  io::store_code_table(q, t);
  q.landmarks[5].x += 0.05;
  const auto again = io::assign_marker_codes(q, "aruco_4x4_50");
  int kept = 0;
  for (const auto& [id, c] : t.codes) kept += again.codes.at(id) == c;
  EXPECT_EQ(kept, static_cast<int>(t.codes.size()));
}

TEST(Export, JsonList) {
  const auto p = example();
  const fs::path out = scratch("list.json");
  io::export_plan(p, io::ExportFormat::json, out);
  const auto j = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(j["format"], "waymark-installation");
  ASSERT_EQ(j["markers"].size(), p.landmarks.size());
  EXPECT_EQ(j["markers"][0]["marker_id"], p.landmarks[0].id);
  EXPECT_NEAR(j["markers"][0]["x"].get<double>(), p.landmarks[0].x, 1e-12);
  EXPECT_EQ(j["reference_points"].size(), 2u);
}

TEST(Export, SvgIsWellFormedXmlOnA4) {
  const auto p = example();
  const fs::path out = scratch("plan.svg");
  io::ExportOptions o;
  o.sheet.scale = 100;
  const auto rep = io::export_plan(p, io::ExportFormat::svg, out, o);
  const std::string svg = slurp(out);
  std::vector<test::XmlElement> els;
  ASSERT_NO_THROW(els = test::parse_xml(svg));
  ASSERT_FALSE(els.empty());
  EXPECT_EQ(els[0].name, "svg");
  // A4 landscape in pt.
  EXPECT_NEAR(std::stod(els[0].attributes["width"]), 841.89, 0.1);
  EXPECT_NEAR(std::stod(els[0].attributes["height"]), 595.28, 0.1);
  int paths = 0;
  for (const auto& e : els) paths += e.name == "path";
  EXPECT_GT(paths, 50);                                 // hall, routes, zones, markers, table, title block
  EXPECT_TRUE(rep.notes.empty()) << rep.notes.front();  // 15 m fits at 1:100 on A4
  // At 1:20 the 15 m hall does not fit: said, and clipped.
  o.sheet.scale = 20;
  EXPECT_FALSE(io::export_plan(p, io::ExportFormat::svg, out, o).notes.empty());
}

TEST(Export, PdfHasItsPagesAndTableContinues) {
  auto p = example();
  const fs::path out = scratch("plan.pdf");
  io::export_plan(p, io::ExportFormat::pdf, out);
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
  io::ExportOptions o;
  o.sheet.installation.family = "aruco_4x4_250";
  o.sheet.paper = io::Paper::a3;
  io::export_plan(p, io::ExportFormat::pdf, out, o);
  pdf = slurp(out);
  EXPECT_GE(pages(pdf), 2);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 1190.55"), std::string::npos);
}

TEST(Export, DxfReadsBackWithDxflib) {
  const auto p = example();
  const fs::path out = scratch("plan.dxf");
  io::ExportOptions o;
  o.sheet.fov = true;
  io::export_plan(p, io::ExportFormat::dxf, out, o);
  DxfCollector c;
  DL_Dxf dxf;
  ASSERT_TRUE(dxf.in(out.string(), &c));
  for (const char* l : {"MARKERS", "ROUTES", "ZONES", "FOV", "FLOORPLAN"}) EXPECT_TRUE(c.layers.count(l)) << l;
  ASSERT_EQ(c.points["MARKERS"].size(), p.landmarks.size());
  for (size_t i = 0; i < p.landmarks.size(); ++i)
    EXPECT_LT((c.points["MARKERS"][i] - p.landmarks[i].position()).norm(), 1e-6);
  EXPECT_EQ(c.circles["MARKERS"], static_cast<int>(p.landmarks.size()));
  EXPECT_EQ(c.circles["FOV"], static_cast<int>(p.landmarks.size()));
  EXPECT_GE(c.polylines["ROUTES"], static_cast<int>(p.trajectories.size()));
  EXPECT_GE(c.polylines["ZONES"], static_cast<int>(p.regions.size()));
  EXPECT_GE(c.polylines["FLOORPLAN"], 1);
  // Ids and plan numbers as text.
  EXPECT_NE(std::find(c.text_values.begin(), c.text_values.end(), p.landmarks[0].id), c.text_values.end());
  EXPECT_NE(std::find(c.text_values.begin(), c.text_values.end(), "1"), c.text_values.end());
}

// A second reader: the floor-plan import (assimp for LINE/POLYLINE, our own for the LWPOLYLINEs dxflib
// writes in R2000 files) reads the plan back in place; the header names AutoCAD 2000.
TEST(Export, DxfReadsBackThroughTheFloorPlanImport) {
  const auto p = example();
  const fs::path out = scratch("plan-reimport.dxf");
  io::export_plan(p, io::ExportFormat::dxf, out, {});
  std::stringstream text;
  text << std::ifstream(out).rdbuf();
  EXPECT_NE(text.str().find("$ACADVER"), std::string::npos);
  EXPECT_NE(text.str().find("AC1015"), std::string::npos);
  const auto layer = io::import_floorplan(out, {});
  ASSERT_FALSE(layer.outlines.empty());
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& o : layer.outlines)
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
  for (auto fmt : {io::ExportFormat::gltf, io::ExportFormat::glb}) {
    const fs::path out = scratch(fmt == io::ExportFormat::glb ? "ceiling.glb" : "ceiling.gltf");
    io::ExportOptions o;
    o.ceiling_height = 6.0;
    io::export_plan(p, fmt, out, o);
    Assimp::Importer imp;
    const aiScene* s = imp.ReadFile(out.string(), 0);
    ASSERT_TRUE(s) << imp.GetErrorString();
    EXPECT_EQ(s->mNumMeshes, p.landmarks.size() + 1);
    std::set<std::string> names;
    std::function<void(const aiNode*)> walk = [&](const aiNode* n) {
      names.insert(n->mName.C_Str());
      for (unsigned i = 0; i < n->mNumChildren; ++i) walk(n->mChildren[i]);
    };
    walk(s->mRootNode);
    bool found = false;
    for (const auto& n : names) found |= n.rfind(p.landmarks[0].id + " (", 0) == 0;
    EXPECT_TRUE(found);
    // Heights along +y: the ceiling at 6 m, markers just below.
    double ymax = -1;
    for (unsigned m = 0; m < s->mNumMeshes; ++m)
      for (unsigned v = 0; v < s->mMeshes[m]->mNumVertices; ++v)
        ymax = std::max<double>(ymax, s->mMeshes[m]->mVertices[v].y);
    EXPECT_NEAR(ymax, 6.0, 1e-5);
  }
}

TEST(Export, Nav350Layout) {
  const auto p = example();
  const fs::path out = scratch("layout.txt");
  io::ExportOptions o;
  o.nav350.type = 2;
  o.nav350.size_mm = 80;
  io::export_plan(p, io::ExportFormat::nav350, out, o);
  std::istringstream in(slurp(out));
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    long id, x, y, type, sub, size, layer;
    ASSERT_TRUE(f >> id >> x >> y >> type >> sub >> size >> layer) << line;
    EXPECT_EQ(id, static_cast<long>(n + 1));
    EXPECT_EQ(x, std::lround(p.landmarks[n].x * 1000));
    EXPECT_EQ(y, std::lround(p.landmarks[n].y * 1000));
    EXPECT_EQ(type, 2);
    EXPECT_EQ(size, 80);
    ++n;
  }
  EXPECT_EQ(n, p.landmarks.size());
}
