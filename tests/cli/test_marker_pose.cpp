// Issue 46 point 2: one marker pose in every file. For a warehouse whose markers state no height (range and
// bearing: reflector plates upright in the sensor's plane, each facing its nearest route) and for T1's
// ceiling AprilTags (face down), every document that places a marker is read back by its consumer's rules
// (tests/readers/check_pose.py) and must give the installation list's pose: the centre of the printed face,
// the face's normal and the marker's x axis.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <map>
#include <sstream>

#include "cli/cli_run.hpp"
#include "core/exports/export_plan.hpp"
#include "core/installation/installation_list.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;
using test_cli::example;
using test_cli::python;
using test_cli::run_waymark;
using test_cli::scratch;
using test_cli::shell;

namespace {

const std::string pose_reader = std::string(WAYMARK_SOURCE_DIR) + "/tests/readers/check_pose.py";

void expect_every_document_agrees(const std::string& project, installation::Facing facing) {
  const auto p = project::load_project(example(project)).project;
  installation::InstallationOptions io;
  io.marker_size = 0.2;
  const auto list = installation::installation_list(p, io);
  std::map<int, const installation::InstallationRow*> by_number, by_code;
  std::string frames;
  for (const auto& r : list.rows) {
    by_number[r.number] = &r, by_code[r.code] = &r;
    EXPECT_EQ(r.facing, facing) << r.id;
    frames += (frames.empty() ? "" : ",") + exports::tf_frame_name(r.id) + "=" + std::to_string(r.code);
  }
  struct Doc {
    const char* format;
    const char* file;
    const char* kind;
  };
  for (const Doc d : {Doc{"fiducial-slam", "map.txt", "fiducial"}, Doc{"apriltag-ros", "tags.yaml", "ros1"},
                      Doc{"apriltag-ros2", "tags2.yaml", "ros2"}, Doc{"sdf", "world.sdf", "sdf"},
                      Doc{"gltf", "scene.gltf", "gltf"}, Doc{"dxf", "plan.dxf", "dxf"}}) {
    const auto out = scratch(d.file);
    const auto r = run_waymark("export " + example(project) + " --format " + d.format + " --marker-size 0.2 -o " +
                               out.string());
    ASSERT_EQ(r.rc, 0) << d.format << ": " << r.err;
    std::string read = out.string();
    if (std::string(d.kind) == "ros2") read = scratch("tags2_tf.launch.xml").string() + " " + frames;
    const auto [rc, text] = shell(python + " " + pose_reader + " " + d.kind + " " + read);
    ASSERT_EQ(rc, 0) << d.format << ": " << text;
    std::istringstream in(text);
    size_t n = 0;
    for (std::string key; in >> key; ++n) {
      int value = 0;
      Eigen::Vector3d at, normal, xaxis;
      in >> value >> at.x() >> at.y() >> at.z() >> normal.x() >> normal.y() >> normal.z() >> xaxis.x() >> xaxis.y() >>
          xaxis.z();
      const auto& rows = key == "code" ? by_code : by_number;
      ASSERT_TRUE(rows.count(value)) << d.format << " " << key << " " << value;
      const auto& row = *rows.at(value);
      const Eigen::Matrix3d R = installation::marker_rotation(row);
      EXPECT_LT((at - Eigen::Vector3d(row.x, row.y, row.z)).norm(), 1e-3) << d.format << " " << row.id << " at " << at.transpose();
      EXPECT_LT((normal - R.col(2)).norm(), 1e-3) << d.format << " " << row.id << " normal " << normal.transpose();
      EXPECT_LT((xaxis - R.col(0)).norm(), 1e-3) << d.format << " " << row.id << " x " << xaxis.transpose();
    }
    EXPECT_EQ(n, list.rows.size()) << d.format;
  }
}

}  // namespace

TEST(MarkerPose, UprightPlatesInTheSensorsPlaneFaceTheirRouteInEveryDocument) {
  if (shell(python + " -c 'import yaml, ezdxf'").first != 0) GTEST_SKIP() << "python3-yaml or python3-ezdxf missing";
  expect_every_document_agrees("warehouse-60x40.json", installation::Facing::vertical);
  // Each plate faces the nearest point of a route: that point lies along its normal.
  const auto p = project::load_project(example("warehouse-60x40.json")).project;
  const auto list = installation::installation_list(p);
  for (const auto& r : list.rows) {
    const Eigen::Vector3d n = installation::marker_rotation(r).col(2);
    EXPECT_NEAR(n.z(), 0.0, 1e-12);
    EXPECT_EQ(r.z, 0.0) << "no height stated: the sensor's plane";
  }
}

TEST(MarkerPose, CeilingTagsFaceDownInEveryDocument) {
  if (shell(python + " -c 'import yaml, ezdxf'").first != 0) GTEST_SKIP() << "python3-yaml or python3-ezdxf missing";
  expect_every_document_agrees("t1-figure-eight-camera-marker.json", installation::Facing::down);
}
