// Raster floor plans are drawn, not only framed: the same pixels in the GL image, the SVG and the PDF.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/exports/export_plan.hpp"
#include "core/imports/floorplan_import.hpp"
#include "core/jobs/export.hpp"
#include "core/project/project_file.hpp"
#include "core/scene/build.hpp"
#include "render_fixture.hpp"
#include "ui/render/image.hpp"

using namespace waymark;
using waymark::test::channel_distance;
using waymark::test::headless_renderer;

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("waymark_picture_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// A 200 x 100 px plan: the left half magenta, the right half cyan; 0.05 m per pixel once placed, so it
// covers x 2..12 m, y 3..8 m with its top-left corner (pixel 1) at (2, 8).
struct PlanProject {
  fs::path file = scratch("plan-project.json");
  project::Project p;
  PlanProject() {
    render::Image img;
    img.width = 200;
    img.height = 100;
    img.rgba.resize(200 * 100 * 4);
    for (int y = 0; y < 100; ++y)
      for (int x = 0; x < 200; ++x) {
        auto* q = &img.rgba[(y * 200 + x) * 4];
        const bool left = x < 100;
        q[0] = left ? 255 : 0, q[1] = left ? 0 : 255, q[2] = 255, q[3] = 255;
      }
    const fs::path png = scratch("hall.png");
    render::write_png(img, png);
    imports::FloorplanImportOptions o;
    o.pixels = Eigen::Vector4d(0, 0, 200, 0);
    o.distance_m = 10.0;
    o.origin = {2.0, 8.0};
    o.opacity = 0.5;
    p.name = "raster plan";
    p.bounds = {0, 0, 14, 10};
    imports::attach_floorplan(p, imports::import_floorplan(png, o).plan, file);
    project::save_project(p, file);
  }
};

}  // namespace

TEST(RenderPicture, RasterPlanPixelsAtTheirWorldPlace) {
  PlanProject plan;
  const auto pic = imports::floorplan_picture(*plan.p.floorplan, plan.file);
  ASSERT_TRUE(pic) << "the raster plan's pixels load";
  EXPECT_NEAR(pic->corners[0].x(), 2.0, 1e-9);
  EXPECT_NEAR(pic->corners[0].y(), 8.0, 1e-9);
  EXPECT_NEAR(pic->corners[2].x(), 12.0, 1e-9);
  EXPECT_NEAR(pic->corners[2].y(), 3.0, 1e-9);
  auto in = scene::input_from_project(plan.p, nullptr);
  in.floorplan_picture = pic;
  const auto layers = scene::parse_layers("floorplan");
  const scene::View v = scene::View::fit({0, 0, 14, 10}, 700, 500, 0);
  const auto s = scene::build_scene(in, v, layers);
  const auto img = headless_renderer().render(s, v);
  auto at = [&](double x, double y) {
    const Eigen::Vector2d q = v.to_pixel({x, y});
    return img.at(static_cast<int>(q.x()), static_cast<int>(q.y()));
  };
  // Half opacity over the white page.
  EXPECT_LE(channel_distance(at(4.0, 5.5), scene::rgb(255, 128, 255)), 6) << "left half: magenta";
  EXPECT_LE(channel_distance(at(10.0, 5.5), scene::rgb(128, 255, 255)), 6) << "right half: cyan";
  EXPECT_LE(channel_distance(at(1.0, 5.5), s.background), 2) << "outside the plan: the page";
  EXPECT_LE(channel_distance(at(7.0, 9.0), s.background), 2) << "above it too";
}

TEST(RenderPicture, PrintedPlansEmbedTheImage) {
  PlanProject plan;
  // The export use case finds the plan's file from the project's.
  jobs::ExportRequest r;
  r.format = "svg";
  r.out = scratch("plan.svg");
  r.project_file = plan.file;
  jobs::run_export(plan.p, r);
  const fs::path svg = r.out;
  std::stringstream text;
  text << std::ifstream(svg).rdbuf();
  EXPECT_NE(text.str().find("<image"), std::string::npos) << "cairo embeds the raster plan";
  // Without the project file the plan cannot be found: the sheet shows its frame and says nothing false.
  const fs::path bare = scratch("bare.svg");
  exports::export_plan(plan.p, exports::ExportFormat::svg, bare, {});
  std::stringstream bare_text;
  bare_text << std::ifstream(bare).rdbuf();
  EXPECT_EQ(bare_text.str().find("<image"), std::string::npos);
  const fs::path pdf = scratch("plan.pdf");
  r.format = "pdf";
  r.out = pdf;
  jobs::run_export(plan.p, r);
  EXPECT_GT(fs::file_size(pdf), 2000u);
}
