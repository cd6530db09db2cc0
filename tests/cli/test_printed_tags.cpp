// Issue 32: the printed tags are the real ones at their real size. Each sheet of `export --format tags-pdf`
// is rasterised at print resolution by poppler, as a printer would, and libapriltag's own detector reads
// it: every marker's code is found, on its sheet, and its black border measures the plan's size to 1%.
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
#include "core/project/project_file.hpp"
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
};

std::vector<Found> detect(const Gray& g, const std::string& family) {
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
    double side = 0;
    for (int k = 0; k < 4; ++k)
      side += std::hypot(d->p[(k + 1) % 4][0] - d->p[k][0], d->p[(k + 1) % 4][1] - d->p[k][1]);
    out.push_back({d->id, 0.25 * side * 25.4 / dpi});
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
      }
    }
  EXPECT_GT(pages, 0);
  EXPECT_EQ(found, expected) << family << ": every marker's code, once";
}

}  // namespace

TEST(PrintedTags, AprilTag36h11ReadsBackAtItsSize) { expect_printed("apriltag_36h11", 0.08); }

TEST(PrintedTags, AprilTagStandard41h12ReadsBackAtItsSize) { expect_printed("apriltag_standard41h12", 0.06); }

TEST(PrintedTags, WhatCannotBePrintedIsRefused) {
  const std::string proj = example("t1-figure-eight-camera-marker.json");
  const auto pdf = scratch("refused.pdf");
  fs::remove(pdf);
  auto r = run_waymark("export " + proj + " --format tags-pdf --family aruco_4x4_50 -o " + pdf.string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("ArUco dictionaries are OpenCV's"), std::string::npos) << r.err;
  r = run_waymark("export " + proj + " --format tags-pdf --marker-size 0.5 -o " + pdf.string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("prints 625 mm wide with its white border, too large for A3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(pdf));
  // Too large for A4, not for A3: printed on A3, and said so.
  r = run_waymark("export " + proj + " --format tags-pdf --marker-size 0.16 -o " + scratch("a3.pdf").string());
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("does not fit on A4: printed on A3"), std::string::npos) << r.err;
}
