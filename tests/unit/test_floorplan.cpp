// Floor plans in: files the tests write themselves (ASCII DXF, OBJ, IFC, PNG), imported through core/imports,
// checked for geometry and scale; the layer's place in the project file; errors that leave the project alone.
#include <cairo.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/base/error.hpp"
#include "core/base/progress.hpp"
#include "core/exports/export_plan.hpp"
#include "core/imports/floorplan_import.hpp"
#include "core/session/tasks.hpp"
#include "core/project/project_file.hpp"
#include "core/scene/input.hpp"
#include "support/examples.hpp"

namespace fs = std::filesystem;
using namespace waymark;

namespace {

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

Eigen::Vector4d bbox(const project::Floorplan& l) {
  Eigen::Vector4d b(1e300, 1e300, -1e300, -1e300);
  for (const auto& line : l.all_outlines())
    for (const auto& p : line)
      b = {std::min(b[0], p.x()), std::min(b[1], p.y()), std::max(b[2], p.x()), std::max(b[3], p.y())};
  return b;
}

std::string dxf_line(double x0, double y0, double x1, double y1) {
  return "0\nLINE\n8\nWALLS\n10\n" + std::to_string(x0) + "\n20\n" + std::to_string(y0) + "\n30\n0.0\n11\n" +
         std::to_string(x1) + "\n21\n" + std::to_string(y1) + "\n31\n0.0\n";
}

// A 10 m x 5 m hall drawn in millimetres as four LINEs, plus a CIRCLE and a TEXT that assimp does not read.
fs::path hall_dxf() {
  const fs::path p = test_support::scratch_file("floorplan", "hall.dxf");
  write(p, "0\nSECTION\n2\nENTITIES\n" + dxf_line(0, 0, 10000, 0) + dxf_line(10000, 0, 10000, 5000) +
               dxf_line(10000, 5000, 0, 5000) + dxf_line(0, 5000, 0, 0) +
               "0\nCIRCLE\n8\nWALLS\n10\n5000.0\n20\n2500.0\n30\n0.0\n40\n300.0\n"
               "0\nTEXT\n8\nWALLS\n10\n100.0\n20\n100.0\n30\n0.0\n40\n250.0\n1\nHall 1\n0\nENDSEC\n0\nEOF\n");
  return p;
}

// Four walls 0.2 m thick and 3 m high around a 10 m x 8 m room, y up (OBJ's convention): plan (x, -z).
fs::path room_obj() {
  const fs::path p = test_support::scratch_file("floorplan", "room.obj");
  std::string s = "# room\n";
  int base = 1;
  auto box = [&](double x0, double z0, double x1, double z1) {
    for (double y : {0.0, 3.0})
      for (auto [x, z] : {std::pair{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}})
        s += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    const int b = base;
    const int quads[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
    for (const auto& q : quads)
      s += "f " + std::to_string(b + q[0]) + " " + std::to_string(b + q[1]) + " " + std::to_string(b + q[2]) + " " +
           std::to_string(b + q[3]) + "\n";
    base += 8;
  };
  box(0, 0, 10, 0.2);
  box(0, 7.8, 10, 8);
  box(0, 0.2, 0.2, 7.8);
  box(9.8, 0.2, 10, 7.8);
  write(p, s);
  return p;
}

// One IFC2x3 wall: a 10 m x 0.2 m rectangle extruded 3 m, in metres.
fs::path wall_ifc() {
  const fs::path p = test_support::scratch_file("floorplan", "wall.ifc");
  write(p, R"(ISO-10303-21;
HEADER;
FILE_DESCRIPTION(('ViewDefinition [CoordinationView]'),'2;1');
FILE_NAME('wall.ifc','2024-01-01T00:00:00',('waymark'),('waymark'),'','','');
FILE_SCHEMA(('IFC2X3'));
ENDSEC;
DATA;
#1=IFCPROJECT('0YvctVUKr0kugbFTf53O9L',#6,'Hall',$,$,$,$,(#20),#10);
#2=IFCPERSONANDORGANIZATION(#3,#4,$);
#3=IFCPERSON($,$,'waymark',$,$,$,$,$);
#4=IFCORGANIZATION($,'waymark',$,$,$);
#5=IFCAPPLICATION(#4,'1','waymark','waymark');
#6=IFCOWNERHISTORY(#2,#5,$,.ADDED.,$,$,$,0);
#10=IFCUNITASSIGNMENT((#11));
#11=IFCSIUNIT(*,.LENGTHUNIT.,$,.METRE.);
#20=IFCGEOMETRICREPRESENTATIONCONTEXT($,'Model',3,1.E-05,#21,$);
#21=IFCAXIS2PLACEMENT3D(#22,$,$);
#22=IFCCARTESIANPOINT((0.,0.,0.));
#30=IFCSITE('1YvctVUKr0kugbFTf53O9L',#6,'Site',$,$,#31,$,$,.ELEMENT.,$,$,$,$,$);
#31=IFCLOCALPLACEMENT($,#21);
#32=IFCBUILDING('2YvctVUKr0kugbFTf53O9L',#6,'Building',$,$,#33,$,$,.ELEMENT.,$,$,$);
#33=IFCLOCALPLACEMENT(#31,#21);
#34=IFCBUILDINGSTOREY('3YvctVUKr0kugbFTf53O9L',#6,'Ground',$,$,#35,$,$,.ELEMENT.,0.);
#35=IFCLOCALPLACEMENT(#33,#21);
#40=IFCRELAGGREGATES('4YvctVUKr0kugbFTf53O9L',#6,$,$,#1,(#30));
#41=IFCRELAGGREGATES('5YvctVUKr0kugbFTf53O9L',#6,$,$,#30,(#32));
#42=IFCRELAGGREGATES('6YvctVUKr0kugbFTf53O9L',#6,$,$,#32,(#34));
#43=IFCRELCONTAINEDINSPATIALSTRUCTURE('7YvctVUKr0kugbFTf53O9L',#6,$,$,(#50),#34);
#50=IFCWALLSTANDARDCASE('8YvctVUKr0kugbFTf53O9L',#6,'Wall',$,$,#51,#60,$);
#51=IFCLOCALPLACEMENT(#35,#52);
#52=IFCAXIS2PLACEMENT3D(#53,$,$);
#53=IFCCARTESIANPOINT((5.,0.1,0.));
#60=IFCPRODUCTDEFINITIONSHAPE($,$,(#61));
#61=IFCSHAPEREPRESENTATION(#20,'Body','SweptSolid',(#62));
#62=IFCEXTRUDEDAREASOLID(#63,#66,#67,3.);
#63=IFCRECTANGLEPROFILEDEF(.AREA.,$,#64,10.,0.2);
#64=IFCAXIS2PLACEMENT2D(#65,$);
#65=IFCCARTESIANPOINT((0.,0.));
#66=IFCAXIS2PLACEMENT3D(#22,$,$);
#67=IFCDIRECTION((0.,0.,1.));
ENDSEC;
END-ISO-10303-21;
)");
  return p;
}

// A 200 x 100 px plan drawn by cairo (a grey frame) and written as PNG.
fs::path plan_png() {
  const fs::path p = test_support::scratch_file("floorplan", "plan.png");
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 200, 100);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_rectangle(cr, 5, 5, 190, 90);
  cairo_stroke(cr);
  cairo_destroy(cr);
  EXPECT_EQ(cairo_surface_write_to_png(s, p.c_str()), CAIRO_STATUS_SUCCESS);
  cairo_surface_destroy(s);
  return p;
}

}  // namespace

TEST(Floorplan, UnitsTable) {
  EXPECT_DOUBLE_EQ(imports::metres_per_unit("mm"), 0.001);
  EXPECT_DOUBLE_EQ(imports::metres_per_unit("cm"), 0.01);
  EXPECT_DOUBLE_EQ(imports::metres_per_unit("m"), 1.0);
  EXPECT_DOUBLE_EQ(imports::metres_per_unit("inch"), 0.0254);
  EXPECT_THROW(imports::metres_per_unit("furlong"), Error);
}

TEST(Floorplan, DxfInMillimetresWithOriginAndRotation) {
  imports::FloorplanImportOptions o;
  o.units = "mm";
  o.origin = {1.0, 2.0};
  o.rotation_deg = 90.0;
  const auto l = imports::import_floorplan(hall_dxf(), o).plan;
  EXPECT_EQ(l.kind, project::FloorplanKind::model);
  ASSERT_FALSE(l.all_outlines().empty());
  // The four LINEs share corners: one closed outline of five points.
  ASSERT_EQ(l.all_outlines().size(), 1u);
  EXPECT_EQ(l.all_outlines()[0].size(), 5u);
  EXPECT_LT((l.all_outlines()[0].front() - l.all_outlines()[0].back()).norm(), 1e-9);
  // 10 m x 5 m turned 90 degrees counter-clockwise about the plan origin, which sits at (1, 2).
  const auto b = bbox(l);
  EXPECT_NEAR(b[0], 1.0 - 5.0, 1e-9);
  EXPECT_NEAR(b[1], 2.0, 1e-9);
  EXPECT_NEAR(b[2], 1.0, 1e-9);
  EXPECT_NEAR(b[3], 2.0 + 10.0, 1e-9);
  EXPECT_FALSE(l.ceiling_height);  // a flat drawing has no ceiling
  // What assimp skipped is said, by name.
  std::string notes;
  for (const auto& n : l.notes) notes += n + "\n";
  EXPECT_NE(notes.find("CIRCLE"), std::string::npos) << notes;
  EXPECT_NE(notes.find("TEXT"), std::string::npos) << notes;
}

TEST(Floorplan, ObjRoomIsCutToWallOutlinesWithCeiling) {
  const auto l = imports::import_floorplan(room_obj(), {}).plan;
  ASSERT_TRUE(l.ceiling_height);
  EXPECT_NEAR(*l.ceiling_height, 3.0, 1e-6);
  ASSERT_TRUE(l.cut_height);
  EXPECT_NEAR(*l.cut_height, 1.2, 1e-9);
  // Each wall cut at 1.2 m is a 10 x 0.2 (or 0.2 x 7.6) rectangle; where walls touch, their outlines join,
  // so the test counts length, not pieces: 2 x 20.4 + 2 x 15.6 = 72 m.
  double length = 0;
  for (const auto& line : l.all_outlines())
    for (size_t i = 1; i < line.size(); ++i) length += (line[i] - line[i - 1]).norm();
  EXPECT_NEAR(length, 72.0, 1e-6);
  const auto b = bbox(l);
  EXPECT_NEAR(b[0], 0.0, 1e-6);
  EXPECT_NEAR(b[2], 10.0, 1e-6);
  EXPECT_NEAR(b[1], -8.0, 1e-6);
  EXPECT_NEAR(b[3], 0.0, 1e-6);
}

TEST(Floorplan, ObjInCentimetresScales) {
  imports::FloorplanImportOptions o;
  o.units = "cm";
  const auto l = imports::import_floorplan(room_obj(), o).plan;
  const auto b = bbox(l);
  EXPECT_NEAR(b[2] - b[0], 0.10, 1e-8);
  EXPECT_FALSE(l.ceiling_height) << "3 cm of height is no hall: no ceiling";
}

TEST(Floorplan, IfcWall) {
  project::Floorplan l;
  try {
    l = imports::import_floorplan(wall_ifc(), {}).plan;
  } catch (const Error& e) {
    FAIL() << e.what();
  }
  ASSERT_TRUE(l.ceiling_height);
  EXPECT_NEAR(*l.ceiling_height, 3.0, 1e-4);
  const auto b = bbox(l);
  EXPECT_NEAR(b[2] - b[0], 10.0, 1e-4);
  EXPECT_NEAR(b[3] - b[1], 0.2, 1e-4);
}

TEST(Floorplan, PngPlacedByTwoPixelsAndDistance) {
  imports::FloorplanImportOptions o;
  o.pixels = Eigen::Vector4d(10, 50, 110, 50);  // 100 px apart
  o.distance_m = 5.0;                           // 0.05 m per pixel
  o.origin = {3.0, 4.0};                        // where pixel (10, 50) lands
  const auto l = imports::import_floorplan(plan_png(), o).plan;
  EXPECT_EQ(l.kind, project::FloorplanKind::raster);
  ASSERT_TRUE(l.raster);
  EXPECT_EQ(l.raster->width, 200);
  EXPECT_EQ(l.raster->height, 100);
  EXPECT_NEAR(l.transform.scale, 0.05, 1e-12);
  EXPECT_LT((l.transform.apply({10, 50}) - Eigen::Vector2d(3, 4)).norm(), 1e-12);
  EXPECT_LT((l.transform.apply({110, 50}) - Eigen::Vector2d(8, 4)).norm(), 1e-12);
  // Image y points down: the top row is north of the clicked point.
  EXPECT_LT((l.transform.apply({10, 0}) - Eigen::Vector2d(3, 6.5)).norm(), 1e-12);
  const auto b = bbox(l);
  EXPECT_NEAR(b[2] - b[0], 10.0, 1e-9);
  EXPECT_NEAR(b[3] - b[1], 5.0, 1e-9);
  // Without the two pixels the image cannot be placed.
  EXPECT_THROW(imports::import_floorplan(plan_png(), {}).plan, Error);
}

TEST(Floorplan, MissingUnreadableAndTooLargeFilesSayWhy) {
  auto message = [](const fs::path& f, const imports::FloorplanImportOptions& o) {
    try {
      imports::import_floorplan(f, o).plan;
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(test_support::scratch_file("floorplan", "nope.dxf"), {}).find("not found"), std::string::npos);
  const fs::path junk = test_support::scratch_file("floorplan", "junk.obj");
  write(junk, "this is not a model\n");
  EXPECT_NE(message(junk, {}).find("junk.obj"), std::string::npos);
  imports::FloorplanImportOptions small;
  small.max_bytes = 16;
  EXPECT_NE(message(hall_dxf(), small).find("too large"), std::string::npos);
  // Issue 19: an OBJ with NaN vertices imported with exit 0 and wrote null coordinates.
  const fs::path nan_obj = test_support::scratch_file("floorplan", "nan.obj");
  write(nan_obj, "v 0 0 0\nv 10 0 0\nv nan 0 -5\nv 0 0 -5\nf 1 2 3\nf 1 3 4\n");
  const std::string nan_message = message(nan_obj, {});
  EXPECT_NE(nan_message.find("nan.obj: mesh"), std::string::npos) << nan_message;
  EXPECT_NE(nan_message.find("vertex 3: not a number (NaN or infinite); nothing was imported"), std::string::npos)
      << nan_message;
  // Issue 17: a DXF cut short imported the part before the cut without a word.
  const fs::path cut = test_support::scratch_file("floorplan", "cut.dxf");
  write(cut, "0\nSECTION\n2\nENTITIES\n" + dxf_line(0, 0, 10, 0) + dxf_line(10, 0, 10, 5));
  EXPECT_EQ(message(cut, {}),
            cut.string() +
                ": the DXF is truncated (it does not end with EOF); nothing was imported: copy or export "
                "the file again");
}

TEST(Floorplan, CancelAndBackgroundWithProgress) {
  auto token = std::make_shared<base::CancelToken>();
  token->cancel();
  EXPECT_THROW(imports::import_floorplan(room_obj(), {}, token.get()).plan, base::Cancelled);
  token->reset();
  std::atomic<int> calls{0};
  std::atomic<bool> done{false};
  // As the editor runs it: a task, polled.
  session::TaskRunner runner;
  auto task = runner.run<imports::ImportedFloorplan>(
      "import", [&](const base::CancelToken& cancel, const base::ProgressFn& progress) {
        return imports::import_floorplan(room_obj(), {}, &cancel, [&](const base::Progress& p) {
          ++calls;
          if (p.stage == "done") done = true;
          progress(p);
        });
      });
  while (!task.done()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(task.progress().stage, "done");
  const auto l = task.take().plan;
  EXPECT_FALSE(l.all_outlines().empty());
  EXPECT_GT(calls.load(), 1);
  EXPECT_TRUE(done.load());
}

TEST(Floorplan, LayerRoundTripsThroughTheProjectFile) {
  auto loaded = project::load_project(fs::path(WAYMARK_SOURCE_DIR) / "projects/t1-figure-eight-range-bearing.json");
  project::Project p = loaded.project;
  p.installation = project::MarkerCodes{"aruco_4x4_50", {{"L1", 3}}};  // the code table stays
  imports::FloorplanImportOptions o;
  o.units = "mm";
  o.opacity = 0.3;
  const fs::path file = hall_dxf();
  const fs::path proj = file.parent_path() / "sub" / "hall-project.json";
  fs::create_directories(proj.parent_path());
  imports::attach_floorplan(p, imports::import_floorplan(file, o).plan, proj);
  EXPECT_EQ(p.floorplan->path, "../hall.dxf");
  project::save_project(p, proj);
  const auto back = project::load_project(proj);
  EXPECT_TRUE(back.warnings.empty()) << back.warnings.front();
  ASSERT_TRUE(back.project.floorplan);
  EXPECT_EQ(project::floorplan_json(*back.project.floorplan), project::floorplan_json(*p.floorplan))
      << "the typed section comes back as it was written";
  EXPECT_EQ(back.project.installation->codes.at("L1"), 3);
  const auto& l = *back.project.floorplan;
  EXPECT_EQ(l.units, "mm");
  EXPECT_DOUBLE_EQ(l.opacity, 0.3);
  EXPECT_DOUBLE_EQ(l.transform.scale, 0.001);
  EXPECT_EQ(imports::resolve_from_project(l.path, proj).lexically_normal(), file.lexically_normal());
  // The scene reads the same outlines.
  const auto outlines = scene::input_from_project(back.project, nullptr).floorplan;
  ASSERT_EQ(outlines.size(), 1u);
  EXPECT_NEAR(outlines[0][2].x(), 10.0, 1e-9);
  // A bad value is named by its JSON pointer.
  auto bad = project::to_json(back.project);
  bad["floorplan"]["opacity"] = 2.0;
  try {
    project::from_json(bad, "x.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.json: /floorplan/opacity"), std::string::npos) << e.what();
  }
}

// AutoCAD writes walls as LWPOLYLINEs, which assimp 5.2 skips: they come through all the same, in the same
// place as the LINEs of the same rectangle, and an arc segment (bulge) is reported.
TEST(Floorplan, DxfLwpolylinesComeThrough) {
  const fs::path p = test_support::scratch_file("floorplan", "lw.dxf");
  write(p,
        "0\nSECTION\n2\nENTITIES\n0\nLWPOLYLINE\n8\nWALLS\n90\n4\n70\n1\n"
        "10\n0.0\n20\n0.0\n10\n10000.0\n20\n0.0\n42\n0.5\n10\n10000.0\n20\n5000.0\n10\n0.0\n20\n5000.0\n"
        "0\nENDSEC\n0\nEOF\n");
  imports::FloorplanImportOptions o;
  o.units = "mm";
  const auto lw = imports::import_floorplan(p, o).plan;
  const auto lines = imports::import_floorplan(hall_dxf(), o).plan;
  const Eigen::Vector4d a = bbox(lw), b = bbox(lines);
  EXPECT_LT((a - b).norm(), 1e-9) << "LWPOLYLINE and LINE drawings of one hall agree";
  EXPECT_NEAR(a[2], 10.0, 1e-9);
  EXPECT_NEAR(a[3], 5.0, 1e-9);
  bool noted = false;
  for (const auto& n : lw.notes) noted |= n.find("arc segment") != std::string::npos;
  EXPECT_TRUE(noted);
}

// Issue 32: an old layout kept on a frozen layer, and a switched-off one, are not part of the drawing CAD
// shows: the import skips them and says so, unless --layers names them.
TEST(Floorplan, DxfFrozenAndOffLayersAreSkipped) {
  const fs::path p = test_support::scratch_file("floorplan", "hidden.dxf");
  auto rect = [](const std::string& layer, double w) {
    const std::string x = std::to_string(w);
    return "0\nLWPOLYLINE\n8\n" + layer + "\n90\n4\n70\n1\n10\n0.0\n20\n0.0\n10\n" + x + "\n20\n0.0\n10\n" + x +
           "\n20\n5.0\n10\n0.0\n20\n5.0\n";
  };
  write(p,
        "0\nSECTION\n2\nTABLES\n0\nTABLE\n2\nLAYER\n70\n3\n"
        "0\nLAYER\n2\nWALLS\n70\n0\n62\n7\n6\nCONTINUOUS\n"
        "0\nLAYER\n2\nOLD_LAYOUT\n70\n1\n62\n3\n6\nCONTINUOUS\n"
        "0\nLAYER\n2\nGHOST\n70\n0\n62\n-5\n6\nCONTINUOUS\n0\nENDTAB\n0\nENDSEC\n"
        "0\nSECTION\n2\nENTITIES\n" +
            rect("WALLS", 10.0) + rect("OLD_LAYOUT", 40.0) + rect("OLD_LAYOUT", 30.0) + rect("GHOST", 50.0) +
            "0\nENDSEC\n0\nEOF\n");
  const auto hidden = imports::dxf_hidden_layers(p);
  ASSERT_EQ(hidden.size(), 2u);
  EXPECT_EQ(hidden.at("OLD_LAYOUT"), "frozen");
  EXPECT_EQ(hidden.at("GHOST"), "off");
  imports::FloorplanImportOptions o;
  o.units = "m";
  const auto plan = imports::import_floorplan(p, o).plan;
  EXPECT_NEAR(bbox(plan)[2], 10.0, 1e-9) << "only WALLS drawn";
  bool noted = false;
  for (const auto& n : plan.notes)
    noted |= n ==
             "DXF: hidden layers skipped: GHOST (off), OLD_LAYOUT (frozen), 3 entities (name them in --layers to "
             "read them)";
  EXPECT_TRUE(noted) << (plan.notes.empty() ? "" : plan.notes[0]);
  o.layers = {"WALLS", "OLD_LAYOUT"};
  EXPECT_NEAR(bbox(imports::import_floorplan(p, o).plan)[2], 40.0, 1e-9) << "named: read";
}

// Issue 34: a coordinate that is not a number is refused with its line, not read as 0 or dropped.
TEST(Floorplan, DxfNanCoordinatesAreRefused) {
  const fs::path p = test_support::scratch_file("floorplan", "nan.dxf");
  write(p,
        "0\nSECTION\n2\nENTITIES\n0\nLWPOLYLINE\n8\nWALLS\n90\n3\n70\n1\n"
        "10\n0.0\n20\n0.0\n10\nnan\n20\n0.0\n10\n10.0\n20\n5.0\n0\nENDSEC\n0\nEOF\n");
  try {
    imports::import_floorplan(p, {});
    FAIL() << "imported";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              p.string() + ": line 18: coordinate (group 10) \"nan\" is not a finite number; nothing was imported");
  }
}

// Issue 17: a DXF says its units in $INSUNITS; the import follows it, warns where it is missing, and keeps
// the user's choice where they gave one.
TEST(Floorplan, DxfUnitsFromTheHeader) {
  auto dxf = [](const std::string& header) {
    std::string s = header.empty() ? "" : "0\nSECTION\n2\nHEADER\n" + header + "0\nENDSEC\n";
    s += "0\nSECTION\n2\nENTITIES\n" + dxf_line(0, 0, 15000, 0) + dxf_line(15000, 0, 15000, 10000) +
         "0\nENDSEC\n0\nEOF\n";
    return s;
  };
  const auto mm = test_support::scratch_file("floorplan", "insunits-mm.dxf");
  write(mm, dxf("9\n$INSUNITS\n70\n4\n"));
  auto l = imports::import_floorplan(mm, {}).plan;
  EXPECT_EQ(l.units, "mm");
  EXPECT_NEAR(bbox(l)[2], 15.0, 1e-9) << "15,000 mm is 15 m, not a 15 km hall";
  EXPECT_TRUE(l.notes.empty() || l.notes[0].find("INSUNITS") == std::string::npos);
  const auto bare = test_support::scratch_file("floorplan", "insunits-none.dxf");
  write(bare, dxf(""));
  l = imports::import_floorplan(bare, {}).plan;
  EXPECT_EQ(l.units, "m");
  ASSERT_FALSE(l.notes.empty());
  EXPECT_NE(l.notes[0].find("no $INSUNITS"), std::string::npos) << l.notes[0];
  imports::FloorplanImportOptions o;
  o.units = "cm";
  l = imports::import_floorplan(mm, o).plan;
  EXPECT_NEAR(bbox(l)[2], 150.0, 1e-9);
  EXPECT_NE(l.notes[0].find("its header says mm"), std::string::npos) << l.notes[0];
}

// Issue 17: the layers to read are chosen; a Waymark drawing comes back as its floor plan, not its routes.
TEST(Floorplan, DxfLayersAreChosen) {
  const auto f = test_support::scratch_file("floorplan", "layers.dxf");
  auto on = [](const std::string& layer, double x0, double y0, double x1, double y1) {
    std::string s = dxf_line(x0, y0, x1, y1);
    return s.replace(s.find("WALLS"), 5, layer);
  };
  write(f, "0\nSECTION\n2\nENTITIES\n" + on("WALLS", 0, 0, 10, 0) + on("WALLS", 10, 0, 10, 5) +
               on("Racks", 2, 2, 4, 2) + on("TEXT", 50, 50, 60, 60) + "0\nENDSEC\n0\nEOF\n");
  const auto counts = imports::dxf_layer_counts(f);
  EXPECT_EQ(counts, (std::map<std::string, int>{{"Racks", 1}, {"TEXT", 1}, {"WALLS", 2}}));
  imports::FloorplanImportOptions o;
  o.layers = {"walls", "RACKS"};
  auto l = imports::import_floorplan(f, o).plan;
  EXPECT_NEAR(bbox(l)[2], 10.0, 1e-9) << "the TEXT layer's line at x 60 is left out";
  EXPECT_EQ(l.layer_names(), (std::vector<std::string>{"RACKS", "WALLS"})) << "one layer each, with its own lines";
  EXPECT_EQ(l.layers[1].outlines.size(), 1u) << "the two WALLS lines chain into one outline";
  o.layers = {"DOORS"};
  try {
    imports::import_floorplan(f, o).plan;
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no layer \"DOORS\" in the DXF; its layers: Racks (1), TEXT (1), WALLS (2)"),
              std::string::npos)
        << e.what();
  }
  // A plan exported by Waymark: its FLOORPLAN layer, not ROUTES, ZONES or MARKERS.
  auto p = project::load_project(fs::path(WAYMARK_SOURCE_DIR) / "projects/t5-pick-place-range.json").project;
  const auto out = test_support::scratch_file("floorplan", "waymark.dxf");
  exports::export_plan(p, exports::ExportFormat::dxf, out, {});
  l = imports::import_floorplan(out, {}).plan;
  EXPECT_EQ(l.layer_names(), std::vector<std::string>{"FLOORPLAN"});
  const auto b = bbox(l);
  EXPECT_NEAR(b[0], p.bounds[0], 1e-6);
  EXPECT_NEAR(b[2], p.bounds[2], 1e-6);
  // Only the hall's outline: no route polyline came back as a wall.
  EXPECT_EQ(l.all_outlines().size(), 1u);
}

// Issue 21: a plan placed wrongly is moved, turned and scaled afterwards, and lands where an import with
// those settings would have put it.
TEST(Floorplan, PlacedAgainAfterTheImport) {
  imports::FloorplanImportOptions o;
  o.units = "mm";
  project::Project p;
  imports::attach_floorplan(p, imports::import_floorplan(hall_dxf(), o).plan,
                            test_support::scratch_file("floorplan", "p.json"));
  project::PlanTransform t = p.floorplan->transform;
  t.origin = {1.0, 2.0};
  t.rotation_deg = 90.0;
  imports::place_floorplan(p, t);
  o.origin = {1.0, 2.0};
  o.rotation_deg = 90.0;
  const auto direct = imports::import_floorplan(hall_dxf(), o).plan;
  const auto moved = *p.floorplan;
  const auto a = bbox(moved), b = bbox(direct);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], 1e-9) << i;
  t.scale *= 2.0;
  imports::place_floorplan(p, t);
  const auto c = bbox(*p.floorplan);
  EXPECT_NEAR(c[3] - c[1], 2.0 * (b[3] - b[1]), 1e-9);
  project::Project none;
  EXPECT_THROW(imports::place_floorplan(none, t), Error);
}
