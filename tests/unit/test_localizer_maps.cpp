// The localizers' marker maps (issues 18 and 32): each read back by a small reader written here and
// compared with the plan; codes unique unless asked for; frames that TF takes. The consumers' own
// parsers run in tests/cli/test_localizer_readers.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "core/base/error.hpp"
#include "core/exports/export_plan.hpp"
#include "core/installation/marker_codes.hpp"
#include "core/project/project_file.hpp"
#include "support/examples.hpp"

namespace fs = std::filesystem;
using namespace waymark;

namespace {

using test_support::source_dir;

project::Project ceiling_plan() {
  auto p = project::load_project(source_dir / "projects/t1-figure-eight-camera-marker.json").project;
  p.landmarks[1].yaw = 0.5;
  return p;
}

installation::InstallationList list_of(const project::Project& p, const std::string& family) {
  installation::InstallationOptions o;
  o.family = family;
  return installation::installation_list(p, o);
}

}  // namespace

// Written, then read back by a reader of the tags.yaml layout: every marker at its plan position and
// height within 1 mm, facing down, with its code and its yaw.
TEST(LocalizerMaps, AprilTagRosRoundTrip) {
  const auto p = ceiling_plan();
  const fs::path out = test_support::scratch_file("localizer_maps", "tags.yaml");
  exports::ExportOptions o;
  o.sheet.installation.family = "apriltag_36h11";
  exports::export_plan(p, exports::ExportFormat::apriltag_ros, out, o);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto list = list_of(p, "apriltag_36h11");
  const std::regex entry(
      R"(\{id: (\d+), size: ([0-9.]+), x: (-?[0-9.]+), y: (-?[0-9.]+), z: (-?[0-9.]+), qw: (-?[0-9.]+), qx: (-?[0-9.]+), qy: (-?[0-9.]+), qz: (-?[0-9.]+)\})");
  size_t k = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it, ++k) {
    ASSERT_LT(k, list.rows.size());
    const auto& m = *it;
    const auto& row = list.rows[k];
    EXPECT_EQ(std::stoi(m[1]), row.code);
    EXPECT_NEAR(std::stod(m[2]), p.robot.marker_size, 1e-9);
    EXPECT_NEAR(std::stod(m[3]), row.x, 1e-3);
    EXPECT_NEAR(std::stod(m[4]), row.y, 1e-3);
    EXPECT_NEAR(std::stod(m[5]), *p.default_landmark_height(), 1e-3);
    const Eigen::Quaterniond q(std::stod(m[6]), std::stod(m[7]), std::stod(m[8]), std::stod(m[9]));
    const Eigen::Vector3d normal = q * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(normal.z(), -1.0, 1e-4) << "facing down";
    const double yaw = row.id == p.landmarks[1].id ? 0.5 : 0.0;
    const Eigen::Vector3d x_axis = q * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(std::atan2(x_axis.y(), x_axis.x()), yaw, 1e-3) << row.id;
  }
  EXPECT_EQ(k, p.landmarks.size());
  EXPECT_NE(text.find("standalone_tags:"), std::string::npos);
  EXPECT_NE(text.find("name: \"" + list.rows[0].id + "\""), std::string::npos);
}

TEST(LocalizerMaps, AprilTagRos2AndFiducialSlam) {
  const auto p = ceiling_plan();
  const auto list = list_of(p, "apriltag_36h11");
  const std::string ros2 = exports::localizer_map(p, list, exports::ExportFormat::apriltag_ros2, {});
  EXPECT_NE(ros2.find("    family: \"36h11\"\n"), std::string::npos) << ros2;
  std::string ids;
  for (const auto& r : list.rows) ids += (ids.empty() ? "" : ", ") + std::to_string(r.code);
  EXPECT_NE(ros2.find("ids: [" + ids + "]"), std::string::npos) << ros2;
  // fiducial_slam's map.txt, read as its loader reads it: id x y z rx ry rz variance numObs.
  const auto aruco = list_of(p, "aruco_4x4_50");
  std::istringstream lines(exports::localizer_map(p, aruco, exports::ExportFormat::fiducial_slam, {}));
  size_t k = 0;
  for (std::string line; std::getline(lines, line); ++k) {
    std::istringstream f(line);
    int id = 0, obs = 0;
    double x, y, z, rx, ry, rz, var;
    ASSERT_TRUE(f >> id >> x >> y >> z >> rx >> ry >> rz >> var >> obs) << line;
    EXPECT_EQ(id, aruco.rows[k].code);
    EXPECT_NEAR(x, aruco.rows[k].x, 1e-3);
    EXPECT_NEAR(y, aruco.rows[k].y, 1e-3);
    EXPECT_NEAR(z, *p.default_landmark_height(), 1e-3);
    EXPECT_DOUBLE_EQ(rx, 180.0);
    EXPECT_NEAR(rz, aruco.rows[k].id == p.landmarks[1].id ? 0.5 * 180.0 / M_PI : 0.0, 1e-3);
    EXPECT_NEAR(var, 0.005 * 0.005, 1e-12);
    EXPECT_EQ(obs, 1);
  }
  EXPECT_EQ(k, p.landmarks.size());
}

TEST(LocalizerMaps, AFamilyTheLocalizerCannotReadIsAnError) {
  const auto p = ceiling_plan();
  try {
    exports::localizer_map(p, list_of(p, "aruco_4x4_50"), exports::ExportFormat::apriltag_ros, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "/installation/family: apriltag_ros detects apriltag_16h5, apriltag_25h9, apriltag_36h11, apriltag_circle21h7, "
              "apriltag_circle49h12, apriltag_custom48h12, apriltag_standard41h12, apriltag_standard52h13, not "
              "\"aruco_4x4_50\": choose --family apriltag_36h11, which every document's reader detects (with "
              "--save-codes so that every document uses it)");
  }
  auto no_size = p;
  no_size.robot.marker_size = 0.0;
  EXPECT_THROW(
      exports::localizer_map(no_size, list_of(no_size, "apriltag_36h11"), exports::ExportFormat::apriltag_ros, {}),
      Error);
  installation::InstallationOptions sized;
  sized.family = "apriltag_36h11";
  sized.marker_size = 0.2;
  EXPECT_NO_THROW(exports::localizer_map(no_size, installation::installation_list(no_size, sized),
                                         exports::ExportFormat::apriltag_ros, {}));
  // Issue 46 point 3: one default family, the one both localizers read, whatever the camera.
  EXPECT_EQ(installation::default_marker_family(p), "apriltag_36h11");
  auto aruco_camera = p;
  aruco_camera.robot.name = "ceiling camera (ArUco)";
  EXPECT_EQ(installation::default_marker_family(aruco_camera), "apriltag_36h11");
  aruco_camera.installation = project::MarkerCodes{"aruco_4x4_50", {}};
  EXPECT_EQ(installation::default_marker_family(aruco_camera), "aruco_4x4_50") << "a stored table decides";
}

// Without --family every marker gets its own code, in a family the localizer reads; asked for a family
// that is too small, a localizer export refuses and names the families that fit.
TEST(LocalizerMaps, EveryMarkerHasItsOwnCodeUnlessAskedOtherwise) {
  const auto april = installation::MarkerReader::apriltag_ros, aruco = installation::MarkerReader::aruco_detect;
  EXPECT_EQ(installation::families_with_unique_codes(50), std::vector<std::string>{"apriltag_36h11"});
  EXPECT_EQ(installation::families_with_unique_codes(587), std::vector<std::string>{"apriltag_36h11"});
  EXPECT_TRUE(installation::families_with_unique_codes(588).empty()) << "no family both read has more codes";
  EXPECT_EQ(installation::families_with_unique_codes(1200, &aruco).front(), "apriltag_36h10");
  EXPECT_EQ(installation::families_with_unique_codes(700, &aruco).front(), "aruco_4x4_1000");
  EXPECT_EQ(installation::families_with_unique_codes(600, &april).front(), "apriltag_standard41h12");
  EXPECT_EQ(installation::families_with_unique_codes(3000, &april).front(), "apriltag_standard52h13");
  EXPECT_TRUE(installation::families_with_unique_codes(60000, &april).empty());
  EXPECT_EQ(installation::marker_family("tagStandard41h12").size, 2115);
  EXPECT_EQ(installation::marker_family("tagStandard52h13").size, 48714);
  EXPECT_EQ(installation::apriltag_library_name("apriltag_standard41h12"), "tagStandard41h12");
  EXPECT_EQ(installation::apriltag_library_name("apriltag_36h11"), "tag36h11");
  EXPECT_EQ(installation::opencv_dictionary("aruco_4x4_250"), 2);
  EXPECT_EQ(installation::opencv_dictionary("apriltag_36h11"), 20);
  EXPECT_EQ(installation::opencv_dictionary("apriltag_standard41h12"), -1);

  const auto p = project::load_project(source_dir / "projects/warehouse-60x40.json").project;
  ASSERT_GT(p.landmarks.size(), 100u);
  const std::string family = installation::default_marker_family(p);
  EXPECT_EQ(family, "apriltag_36h11");
  const auto unique = list_of(p, family);
  EXPECT_FALSE(unique.codes.reused);
  EXPECT_TRUE(installation::markers_sharing_codes(unique.codes).empty());
  EXPECT_NO_THROW(exports::localizer_map(p, unique, exports::ExportFormat::fiducial_slam, {}));

  const auto shared = list_of(p, "aruco_4x4_50");
  ASSERT_TRUE(shared.codes.reused);
  const auto sharing = installation::markers_sharing_codes(shared.codes);
  EXPECT_GT(sharing.size(), 50u);
  try {
    exports::localizer_map(p, shared, exports::ExportFormat::fiducial_slam, {});
    FAIL() << "shared codes written";
  } catch (const Error& e) {
    const std::string m = e.what();
    std::set<int> codes;
    for (const auto& r : shared.rows) codes.insert(r.code);
    // Issue 46 point 3: the shared codes are counted, not all the codes in use.
    std::map<int, int> users;
    for (const auto& r : shared.rows) ++users[r.code];
    int twice = 0;
    for (const auto& [code, n] : users) twice += n > 1;
    ASSERT_LT(twice, static_cast<int>(codes.size())) << "the plan has codes used once, or the counts cannot differ";
    EXPECT_EQ(m.rfind(std::to_string(sharing.size()) + " of " + std::to_string(p.landmarks.size()) +
                          " markers share " + std::to_string(twice) + " codes of aruco_4x4_50 (" +
                          std::to_string(codes.size()) + " codes in use, e.g. by ",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find("aruco_4x4_250 (250)"), std::string::npos) << m;
    EXPECT_NE(m.find("apriltag_36h11 (587)"), std::string::npos) << m;
    EXPECT_NE(m.find("--reuse-codes"), std::string::npos) << m;
  }
  exports::LocalizerOptions reuse;
  reuse.reuse_codes = true;
  std::istringstream lines(exports::localizer_map(p, shared, exports::ExportFormat::fiducial_slam, reuse));
  size_t n = 0;
  for (std::string line; std::getline(lines, line);) ++n;
  EXPECT_EQ(n, p.landmarks.size()) << "asked for: every marker written, codes shared";
  EXPECT_FALSE(exports::localizer_notes(shared, exports::ExportFormat::fiducial_slam, reuse).empty());
}

TEST(LocalizerMaps, FrameNamesAreWhatTfTakes) {
  EXPECT_EQ(exports::tf_frame_name("L12"), "L12");
  EXPECT_EQ(exports::tf_frame_name("aisle 3 (north)"), "aisle_3__north_");
  EXPECT_EQ(exports::tf_frame_name("7"), "m_7");
  EXPECT_EQ(exports::tf_frame_name(""), "m_");
  auto p = ceiling_plan();
  p.name = "Hall (north) / 2";
  p.landmarks[0].id = "a b";
  p.landmarks[1].id = "a-b";  // the same frame name: made unique
  const auto list = list_of(p, "apriltag_36h11");
  const std::string ros1 = exports::localizer_map(p, list, exports::ExportFormat::apriltag_ros, {});
  EXPECT_NE(ros1.find("name: \"Hall__north____2\""), std::string::npos) << ros1;
  EXPECT_NE(ros1.find("name: \"a_b\""), std::string::npos);
  EXPECT_NE(ros1.find("name: \"a_b_2\""), std::string::npos);
  exports::LocalizerOptions o;
  o.node_name = "1 bad";
  EXPECT_THROW(exports::localizer_map(p, list, exports::ExportFormat::apriltag_ros2, o), Error);
  o.node_name = "/robot1/apriltag";
  EXPECT_EQ(exports::localizer_map(p, list, exports::ExportFormat::apriltag_ros2, o)
                .find("\n/robot1/apriltag:\n  "
                      "ros__parameters:"),
            exports::localizer_map(p, list, exports::ExportFormat::apriltag_ros2, o).find('\n'));
}
