// Issue 32: the printed tags are the real ones at their real size. Each sheet of `export --format tags-pdf`
// is rasterised at print resolution by poppler, as a printer would, and the detector of the library that
// owns the family reads it (libapriltag's for AprilTag, OpenCV's ArUco module for ArUco, the one
// aruco_detect runs): every marker's code is found, on its sheet, and its black border measures the
// plan's size to 1%.
#include <apriltag/apriltag.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

#include "cli/cli_run.hpp"
#include "core/exports/apriltag_families.hpp"
#include "core/installation/installation_list.hpp"
#include "core/installation/marker_codes.hpp"
#include "core/jobs/export.hpp"
#include "core/project/project_file.hpp"
#include "support/aruco.hpp"
#include "support/pgm.hpp"

namespace fs = std::filesystem;
using namespace waymark;
using test_cli::example;
using test_cli::have;
using test_cli::run_waymark;
using test_cli::scratch;
using test_cli::shell;

namespace {

constexpr int dpi = 300;

using test_support::Gray;
using test_support::read_pgm;

struct Found {
  int id;
  double side_mm;
  bool upright;  // the image's top edge at the top of the sheet, where the TOP arrow points
};

double mean_side_mm(const double (*p)[2]) {
  double side = 0;
  for (int k = 0; k < 4; ++k) side += std::hypot(p[(k + 1) % 4][0] - p[k][0], p[(k + 1) % 4][1] - p[k][1]);
  return 0.25 * side * 25.4 / dpi;
}

std::vector<Found> detect_aruco_tags(const Gray& g, const std::string& family) {
  std::vector<Found> out;
  for (const auto& f : test_support::detect_aruco(g, family)) {
    double p[4][2];
    for (int k = 0; k < 4; ++k) p[k][0] = f.corners[k].x, p[k][1] = f.corners[k].y;
    out.push_back({f.id, mean_side_mm(p), test_support::upright(f.corners)});
  }
  return out;
}

std::vector<Found> detect(const Gray& g, const std::string& family) {
  if (family.rfind("aruco_", 0) == 0) return detect_aruco_tags(g, family);
  const auto fam = exports::apriltag_family(family);
  apriltag_detector_t* td = apriltag_detector_create();
  apriltag_detector_add_family(td, fam.get());
  td->quad_decimate = 2.0f;
  td->nthreads = 2;
  image_u8_t im{g.width, g.height, g.width, const_cast<uint8_t*>(g.pixels.data())};
  zarray_t* detections = apriltag_detector_detect(td, &im);
  std::vector<Found> out;
  for (int i = 0; i < zarray_size(detections); ++i) {
    apriltag_detection_t* d = nullptr;
    zarray_get(detections, i, &d);
    // libapriltag's corners wrap counter-clockwise from the tag's bottom left (tag coordinates (-1, 1),
    // (1, 1), (1, -1), (-1, -1), y down): its top left is p[3], its top right p[2].
    const std::vector<cv::Point2f> c{{static_cast<float>(d->p[3][0]), static_cast<float>(d->p[3][1])},
                                     {static_cast<float>(d->p[2][0]), static_cast<float>(d->p[2][1])},
                                     {static_cast<float>(d->p[1][0]), static_cast<float>(d->p[1][1])},
                                     {static_cast<float>(d->p[0][0]), static_cast<float>(d->p[0][1])}};
    out.push_back({d->id, mean_side_mm(d->p), test_support::upright(c)});
  }
  apriltag_detections_destroy(detections);
  apriltag_detector_destroy(td);
  return out;
}

void expect_printed(const std::string& family, double size) {
  if (!have("pdftoppm")) GTEST_SKIP() << "poppler-utils is not installed";
  const std::string proj = example("t1-figure-eight-camera-marker.json");
  const auto pdf = scratch(family + ".pdf");
  const auto r = run_waymark("export " + proj + " --format tags-pdf --family " + family + " --marker-size " +
                             std::to_string(size) + " -o " + pdf.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto prefix = scratch(family + "-page");
  const auto [rc, out] = shell("pdftoppm -gray -r " + std::to_string(dpi) + " " + pdf.string() + " " + prefix.string());
  ASSERT_EQ(rc, 0) << out;
  const auto p = project::load_project(proj).project;
  installation::InstallationOptions io;
  io.family = family;
  io.marker_size = size;
  const auto list = installation::installation_list(p, io);
  std::multiset<int> expected, found;
  for (const auto& row : list.rows) expected.insert(row.code);
  int pages = 0;
  for (const auto& e : fs::directory_iterator(prefix.parent_path()))
    if (e.path().filename().string().rfind(prefix.filename().string() + "-", 0) == 0) {
      ++pages;
      for (const auto& f : detect(read_pgm(e.path()), family)) {
        found.insert(f.id);
        EXPECT_NEAR(f.side_mm, 1000.0 * size, 0.01 * 1000.0 * size) << family << " code " << f.id << " on " << e.path();
        EXPECT_TRUE(f.upright) << family << " code " << f.id << " is printed turned";
      }
    }
  EXPECT_GT(pages, 0);
  EXPECT_EQ(found, expected) << family << ": every marker's code, once";
}

}  // namespace

TEST(PrintedTags, AprilTag36h11ReadsBackAtItsSize) { expect_printed("apriltag_36h11", 0.08); }

TEST(PrintedTags, AprilTagStandard41h12ReadsBackAtItsSize) { expect_printed("apriltag_standard41h12", 0.06); }

TEST(PrintedTags, ArUco4x4ReadsBackAtItsSize) { expect_printed("aruco_4x4_50", 0.08); }

TEST(PrintedTags, ArUcoOriginalReadsBackAtItsSize) { expect_printed("aruco_original", 0.06); }

// Without --family the tags printed, the world's plates and the installation list carry the same codes:
// the plan's, the stored ArUco dictionary here, not an AprilTag family chosen because it could be printed.
TEST(PrintedTags, WithoutAFamilyPrintTheCodesOfTheList) {
  auto p = project::load_project(example("two-halls-60x40-camera.json")).project;
  p.installation = project::MarkerCodes{"aruco_5x5_250", {}};
  jobs::ExportRequest r;
  r.format = "csv";
  const std::string list = jobs::export_options(p, r).sheet.installation.family.value_or("(none)");
  EXPECT_EQ(list.rfind("aruco_", 0), 0u) << list;
  for (const char* format : {"tags-pdf", "sdf", "pdf", "dxf"}) {
    r.format = format;
    EXPECT_EQ(jobs::export_options(p, r).sheet.installation.family.value_or("(none)"), list) << format;
  }
}

TEST(PrintedTags, WhatCannotBePrintedIsRefused) {
  const std::string proj = example("t1-figure-eight-camera-marker.json");
  const auto pdf = scratch("refused.pdf");
  fs::remove(pdf);
  auto r = run_waymark("export " + proj + " --format tags-pdf --marker-size 0.5 -o " + pdf.string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("prints 625 mm wide with its white border, too large for A3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(pdf));
  // Too large for A4, not for A3: printed on A3, and said so.
  r = run_waymark("export " + proj + " --format tags-pdf --marker-size 0.16 -o " + scratch("a3.pdf").string());
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("does not fit on A4: printed on A3"), std::string::npos) << r.err;
}
