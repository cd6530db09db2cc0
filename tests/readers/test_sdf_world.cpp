// Issue 32 point 7: `export --format sdf` read by libsdformat (Debian's libsdformat-dev, the library
// Gazebo loads worlds with): it loads without an error, holds a plate for every marker at the marker's
// pose (position, face and yaw as the localizer maps have them), the occluding layers' walls to their
// heights, and each plate's texture is the marker's own tag, which the detector of the library that owns
// its family reads back (libapriltag's, OpenCV's ArUco module).
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>
#include <sdf/sdf.hh>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>

#include "core/exports/export_plan.hpp"
#include "core/installation/installation_list.hpp"
#include "core/installation/marker_codes.hpp"
#include "core/project/project_file.hpp"
#include "support/aruco.hpp"
#include "support/pgm.hpp"

namespace waymark {
namespace {

namespace fs = std::filesystem;

const fs::path source = WAYMARK_SOURCE_DIR;

fs::path scratch(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("waymark_sdf_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// The angle between two rotations, rad.
double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

Eigen::Matrix3d rotation_of(const ignition::math::Pose3d& pose) {
  const auto& q = pose.Rot();
  return Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).toRotationMatrix();
}

TEST(SdfWorld, GazebosReaderFindsEveryMarkerAtItsPoseAndTheWalls) {
  auto p = project::load_project(source / "projects/two-halls-60x40-camera.json").project;
  for (size_t i = 0; i < p.landmarks.size(); ++i) p.landmarks[i].yaw = 0.1 * static_cast<double>(i) - 2.0;
  const fs::path out = scratch("two-halls.sdf");
  fs::remove_all(scratch("two-halls_tags"));
  exports::ExportOptions o;
  o.sheet.installation.family = "apriltag_36h11";
  // The project's own ArUco codes give textured plates too.
  const auto aruco = exports::export_plan(p, exports::ExportFormat::sdf, out);
  EXPECT_EQ(aruco.companions.size(), 1u);
  EXPECT_FALSE(std::any_of(aruco.notes.begin(), aruco.notes.end(),
                           [](const auto& n) { return n.find("the marker plates are plain") != std::string::npos; }));
  const auto rep = exports::export_plan(p, exports::ExportFormat::sdf, out, o);
  ASSERT_EQ(rep.companions.size(), 1u);
  EXPECT_EQ(rep.companions[0], scratch("two-halls_tags"));

  sdf::Root root;
  const sdf::Errors errors = root.Load(out.string());
  for (const auto& e : errors) ADD_FAILURE() << e.Message();
  ASSERT_EQ(root.WorldCount(), 1u);
  const sdf::World* world = root.WorldByIndex(0);

  const auto list = installation::installation_list(p, o.sheet.installation);
  const auto poses = exports::marker_poses(p, list);
  std::map<std::string, const sdf::Model*> markers;
  const sdf::Model* occluders = nullptr;
  for (uint64_t i = 0; i < world->ModelCount(); ++i) {
    const sdf::Model* m = world->ModelByIndex(i);
    if (m->Name().rfind("marker_", 0) == 0) markers[m->Name()] = m;
    if (m->Name() == "occluders") occluders = m;
    EXPECT_TRUE(m->Static()) << m->Name();
  }
  ASSERT_EQ(markers.size(), p.landmarks.size());
  ASSERT_EQ(poses.size(), p.landmarks.size());
  for (size_t k = 0; k < poses.size(); ++k) {
    const std::string name = "marker_" + exports::tf_frame_name(poses[k].name) + "_" + std::to_string(k + 1);
    ASSERT_TRUE(markers.count(name)) << name;
    const auto pose = markers[name]->RawPose();
    EXPECT_NEAR(pose.Pos().X(), poses[k].position.x(), 1e-6) << name;
    EXPECT_NEAR(pose.Pos().Y(), poses[k].position.y(), 1e-6) << name;
    EXPECT_NEAR(pose.Pos().Z(), (poses[k].position - 0.001 * poses[k].R.col(2)).z(), 1e-6) << name;
    EXPECT_LT(angle_between(rotation_of(pose), poses[k].q.toRotationMatrix()), 1e-6) << name;
    // The plate is the printed image: 10 cells of 36h11 for the 8 of the black border's 0.2 m.
    const sdf::Visual* v = markers[name]->LinkByIndex(0)->VisualByIndex(0);
    ASSERT_EQ(v->Geom()->Type(), sdf::GeometryType::BOX);
    EXPECT_NEAR(v->Geom()->BoxShape()->Size().X(), 0.25, 1e-9);
    ASSERT_NE(v->Material(), nullptr);
    ASSERT_NE(v->Material()->PbrMaterial(), nullptr);
    const auto* metal = v->Material()->PbrMaterial()->Workflow(sdf::PbrWorkflowType::METAL);
    ASSERT_NE(metal, nullptr);
    EXPECT_TRUE(fs::is_regular_file(out.parent_path() / metal->AlbedoMap())) << metal->AlbedoMap();
  }
  // One wall per segment of the occluding layers, standing on the floor to its layer's height.
  ASSERT_NE(occluders, nullptr);
  size_t segments = 0;
  for (const auto& layer : p.floorplan->layers)
    if (layer.occludes)
      for (const auto& line : layer.outlines)
        for (size_t i = 1; i < line.size(); ++i) segments += (line[i] - line[i - 1]).norm() > 1e-6;
  EXPECT_EQ(occluders->LinkCount(), segments);
  for (uint64_t i = 0; i < occluders->LinkCount(); ++i) {
    const auto* link = occluders->LinkByIndex(i);
    const double h = link->VisualByIndex(0)->Geom()->BoxShape()->Size().Z();
    EXPECT_NEAR(link->RawPose().Pos().Z(), 0.5 * h, 1e-6);
    EXPECT_GT(h, 0.5);
  }
}

// Each texture of T1's world as a grey image padded white, as the plate's surroundings would be, with the
// code its marker has, for `family`.
std::vector<std::pair<test_support::Gray, int>> textures(const std::string& family) {
  auto p = project::load_project(source / "projects/t1-figure-eight-camera-marker.json").project;
  const fs::path out = scratch("t1.sdf");
  fs::remove_all(scratch("t1_tags"));
  exports::ExportOptions o;
  o.sheet.installation.family = family;
  exports::export_plan(p, exports::ExportFormat::sdf, out, o);
  const auto list = installation::installation_list(p, o.sheet.installation);
  std::vector<std::pair<test_support::Gray, int>> out_images;
  for (size_t k = 0; k < list.rows.size(); ++k) {
    const fs::path png =
        scratch("t1_tags") / (exports::tf_frame_name(list.rows[k].id) + "_" + std::to_string(k + 1) + ".png");
    // The detectors read grey pixels: netpbm converts.
    const fs::path pgm = png.string() + ".pgm";
    EXPECT_EQ(std::system(("pngtopnm " + png.string() +
                           " | ppmtopgm | pnmpad -white -left 64 -right 64 -top 64 "
                           "-bottom 64 > " +
                           pgm.string())
                              .c_str()),
              0)
        << png;
    out_images.emplace_back(test_support::read_pgm(pgm), list.rows[k].code);
  }
  EXPECT_EQ(out_images.size(), p.landmarks.size());
  return out_images;
}

TEST(SdfWorld, EachTextureIsItsMarkersTag) {
  apriltag_family_t* fam = tag36h11_create();
  apriltag_detector_t* det = apriltag_detector_create();
  apriltag_detector_add_family(det, fam);
  for (auto& [g, code] : textures("apriltag_36h11")) {
    image_u8_t im{g.width, g.height, g.width, g.pixels.data()};
    zarray_t* found = apriltag_detector_detect(det, &im);
    ASSERT_EQ(zarray_size(found), 1) << "code " << code;
    apriltag_detection_t* d = nullptr;
    zarray_get(found, 0, &d);
    EXPECT_EQ(d->id, code);
    apriltag_detections_destroy(found);
  }
  apriltag_detector_destroy(det);
  tag36h11_destroy(fam);
}

TEST(SdfWorld, EachArUcoTextureIsItsMarkersTag) {
  for (auto& [g, code] : textures("aruco_5x5_100")) {
    const auto found = test_support::detect_aruco(g, "aruco_5x5_100");
    ASSERT_EQ(found.size(), 1u) << "code " << code;
    EXPECT_EQ(found[0].id, code);
    // The image's top is the marker's top edge.
    EXPECT_TRUE(test_support::upright(found[0].corners)) << "code " << code;
  }
}

}  // namespace
}  // namespace waymark
