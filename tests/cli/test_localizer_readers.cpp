// The localizers' marker maps read by their consumers' own rules (tests/readers/check_ros.py: rosparam and
// apriltag_ros for ROS 1; rcl's parameter file parser, apriltag_ros' AprilTagNode and ros2 launch's XML
// front end for ROS 2), and compared with the plan: every marker, its code, its frame, its pose and yaw.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "cli/cli_run.hpp"
#include "core/installation/installation_list.hpp"
#include "core/installation/marker_codes.hpp"
#include "core/model/angles.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;
using test_cli::example;
using test_cli::python;
using test_cli::run_waymark;
using test_cli::scratch;
using test_cli::shell;

namespace {

const std::string reader = std::string(WAYMARK_SOURCE_DIR) + "/tests/readers/check_ros.py";

bool have_yaml() { return shell(python + " -c 'import yaml'").first == 0; }

// T1 with its ceiling AprilTags turned: every marker its own yaw, one near +-180 deg.
std::string yawed_project() {
  auto p = project::load_project(example("t1-figure-eight-camera-marker.json")).project;
  for (size_t k = 0; k < p.landmarks.size(); ++k) p.landmarks[k].yaw = model::wrap_angle(-3.1 + 0.77 * k);
  const auto path = scratch("yawed.json");
  project::save_project(p, path);
  return path.string();
}

std::vector<std::vector<std::string>> lines_of(const std::string& out, const std::string& key) {
  std::vector<std::vector<std::string>> v;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream f(line);
    std::vector<std::string> w;
    for (std::string s; f >> s;) w.push_back(s);
    if (!w.empty() && w[0] == key) v.push_back(w);
  }
  return v;
}

// The yaw of a face-down tag's x axis from its quaternion, deg.
double yaw_deg(double qw, double qx, double qy, double qz) {
  const Eigen::Vector3d x = Eigen::Quaterniond(qw, qx, qy, qz).normalized() * Eigen::Vector3d::UnitX();
  return model::rad_to_deg(std::atan2(x.y(), x.x()));
}

double angle_error_deg(double a, double b) {
  return std::abs(model::rad_to_deg(model::wrap_angle(model::deg_to_rad(a - b))));
}

}  // namespace

TEST(LocalizerReaders, RosOneThroughRosparamAndApriltagRos) {
  if (!have_yaml()) GTEST_SKIP() << "python3-yaml is not installed";
  const std::string proj = yawed_project();
  const auto p = project::load_project(proj).project;
  const auto tags = scratch("tags.yaml"), settings = scratch("settings.yaml");
  const auto r = run_waymark("export " + proj + " --format apriltag-ros -o " + tags.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + settings.string()), std::string::npos) << r.out;
  const auto [rc, out] = shell(python + " " + reader + " ros1 " + tags.string() + " " + settings.string());
  ASSERT_EQ(rc, 0) << out;
  installation::InstallationOptions io;
  io.family = installation::default_marker_family(p);
  const auto list = installation::installation_list(p, io);
  EXPECT_EQ(lines_of(out, "family").at(0).at(1), installation::apriltag_library_name(list.family));
  const auto standalone = lines_of(out, "tag"), bundle = lines_of(out, "bundle");
  ASSERT_EQ(standalone.size(), list.rows.size());
  ASSERT_EQ(bundle.size(), list.rows.size());
  for (size_t k = 0; k < list.rows.size(); ++k) {
    const auto& row = list.rows[k];
    EXPECT_EQ(std::stoi(standalone[k][1]), row.code);
    EXPECT_EQ(standalone[k][2], row.id) << "T1's ids are frame names as they are";
    const auto& b = bundle[k];
    EXPECT_EQ(std::stoi(b[1]), row.code);
    EXPECT_NEAR(std::stod(b[3]), row.x, 1e-3);
    EXPECT_NEAR(std::stod(b[4]), row.y, 1e-3);
    EXPECT_NEAR(std::stod(b[5]), *row.height, 1e-3);
    EXPECT_LT(angle_error_deg(yaw_deg(std::stod(b[6]), std::stod(b[7]), std::stod(b[8]), std::stod(b[9])),
                              installation::degrees(row.yaw)),
              0.1)
        << row.id;
  }
}

TEST(LocalizerReaders, RosTwoThroughRclApriltagNodeAndLaunch) {
  if (!have_yaml()) GTEST_SKIP() << "python3-yaml is not installed";
  const std::string proj = yawed_project();
  const auto p = project::load_project(proj).project;
  const auto params = scratch("apriltag.yaml"), launch = scratch("apriltag_tf.launch.xml");
  auto r = run_waymark("export " + proj + " --format apriltag-ros2 -o " + params.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + launch.string()), std::string::npos) << r.out;
  // As apriltag_ros' own launch file runs the node: /apriltag/apriltag; the file is for every node.
  const auto [rc, out] =
      shell(python + " " + reader + " ros2 " + params.string() + " " + launch.string() + " /apriltag/apriltag");
  ASSERT_EQ(rc, 0) << out;
  installation::InstallationOptions io;
  io.family = installation::default_marker_family(p);
  const auto list = installation::installation_list(p, io);
  EXPECT_EQ(lines_of(out, "family").at(0).at(1), installation::apriltag_library_name(list.family).substr(3));
  EXPECT_NEAR(std::stod(lines_of(out, "size").at(0).at(1)), p.robot.marker_size, 1e-9);
  const auto tags = lines_of(out, "tag"), tf = lines_of(out, "tf");
  ASSERT_EQ(tags.size(), list.rows.size());
  ASSERT_EQ(tf.size(), list.rows.size());
  for (size_t k = 0; k < list.rows.size(); ++k) {
    const auto& row = list.rows[k];
    EXPECT_EQ(std::stoi(tags[k][1]), row.code);
    EXPECT_EQ(tags[k][2], row.id + "_detected") << "the detector's frame is not the map's";
    EXPECT_EQ(tf[k][1], "map");
    EXPECT_EQ(tf[k][2], row.id);
    EXPECT_NEAR(std::stod(tf[k][3]), row.x, 1e-3);
    EXPECT_NEAR(std::stod(tf[k][4]), row.y, 1e-3);
    EXPECT_NEAR(std::stod(tf[k][5]), *row.height, 1e-3);
    EXPECT_LT(
        angle_error_deg(yaw_deg(std::stod(tf[k][6]), std::stod(tf[k][7]), std::stod(tf[k][8]), std::stod(tf[k][9])),
                        installation::degrees(row.yaw)),
        0.1)
        << row.id;
  }
  // Under a node name of the user's: that node reads it, apriltag_ros' default name does not.
  r = run_waymark("export " + proj + " --format apriltag-ros2 --node-name /robot1/apriltag --map-frame site -o " +
                  params.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(
      shell(python + " " + reader + " ros2 " + params.string() + " " + launch.string() + " /robot1/apriltag").first, 0);
  const auto other =
      shell(python + " " + reader + " ros2 " + params.string() + " " + launch.string() + " /apriltag/apriltag");
  EXPECT_EQ(other.first, 1);
  EXPECT_NE(other.second.find("no parameters for node /apriltag/apriltag"), std::string::npos) << other.second;
  EXPECT_NE(test_cli::slurp(launch).find("--frame-id site "), std::string::npos);
  r = run_waymark("export " + proj + " --format apriltag-ros2 --node-name '1 bad' -o " + params.string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("is not a ROS node name"), std::string::npos) << r.err;
}

// The distribution centre's 1,600-odd markers: without --family, one AprilTag 3 family with a code for each,
// so the detector keeps every one; asked for 36h11 (587 codes), refused.
TEST(LocalizerReaders, ASiteGetsAFamilyWithACodeForEveryMarker) {
  if (!have_yaml()) GTEST_SKIP() << "python3-yaml is not installed";
  const std::string dc = example("distribution-centre-240x160.json");
  const auto params = scratch("dc.yaml"), launch = scratch("dc_tf.launch.xml");
  auto r = run_waymark("export " + dc + " --format apriltag-ros2 --marker-size 0.2 -o " + params.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto [rc, out] =
      shell(python + " " + reader + " ros2 " + params.string() + " " + launch.string() + " /apriltag/apriltag");
  ASSERT_EQ(rc, 0) << out;
  EXPECT_EQ(lines_of(out, "family").at(0).at(1), "Standard41h12");
  const auto tags = lines_of(out, "tag");
  std::set<int> ids;
  for (const auto& t : tags) ids.insert(std::stoi(t[1]));
  EXPECT_EQ(ids.size(), tags.size());
  EXPECT_EQ(tags.size(), project::load_project(dc).project.landmarks.size());

  const auto map = scratch("map.txt");
  std::filesystem::remove(map);
  r = run_waymark("export " + dc + " --format apriltag-ros --marker-size 0.2 --family apriltag_36h11 -o " +
                  map.string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find(" markers share "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("apriltag_standard41h12 (2115)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(map)) << "nothing written";
  // Issue 46 point 3: the centre's one family is Standard41h12, which aruco_detect cannot detect: refused,
  // naming the family fiducial_slam reads with a code for every marker, not a silent other family.
  r = run_waymark("export " + dc + " --format fiducial-slam -o " + map.string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("not \"apriltag_standard41h12\": no family every reader detects has a code for each of the " +
                       std::to_string(project::load_project(dc).project.landmarks.size()) +
                       " markers; for this map choose --family apriltag_36h10"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(map)) << "nothing written";
  r = run_waymark("export " + dc + " --format fiducial-slam --family apriltag_36h10 --marker-size 0.2 -o " +
                  map.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("parameters dictionary: 19 and fiducial_len: 0.2000"), std::string::npos)
      << r.err;  // DICT_APRILTAG_36h10
}

// Issue 46 point 4: map.txt cannot carry the markers' side, and aruco_detect's fiducial_len (0.14 m unless
// set) scales every pose it measures. The launch file beside the map sets it and the dictionary, read as
// roslaunch reads it; without a known side roslaunch asks for it instead of assuming 0.14 m.
TEST(LocalizerReaders, FiducialSlamLaunchGivesTheMarkersSideAndDictionary) {
  if (!have_yaml()) GTEST_SKIP() << "python3-yaml is not installed";
  const std::string wh = example("warehouse-60x40.json");
  const auto map = scratch("map.txt"), launch = scratch("map_fiducials.launch");
  auto r = run_waymark("export " + wh + " --format fiducial-slam -o " + map.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + launch.string()), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("parameters dictionary: 20 and fiducial_len: the markers' side in metres (not known"),
            std::string::npos)
      << r.err;
  auto [rc, out] = shell(python + " " + reader + " fiducial " + launch.string());
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("arg 'fiducial_len' is not set"), std::string::npos) << out;
  std::tie(rc, out) = shell(python + " " + reader + " fiducial " + launch.string() + " fiducial_len:=0.16");
  ASSERT_EQ(rc, 0) << out;
  EXPECT_EQ(lines_of(out, "dictionary").at(0).at(1), "20") << "DICT_APRILTAG_36h11, the plan's one family";
  EXPECT_EQ(lines_of(out, "map_file").at(0).at(1), std::filesystem::absolute(map).string());

  r = run_waymark("export " + wh + " --format fiducial-slam --marker-size 0.16 -o " + map.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  std::tie(rc, out) = shell(python + " " + reader + " fiducial " + launch.string());
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NEAR(std::stod(lines_of(out, "fiducial_len").at(0).at(1)), 0.16, 1e-9);
  EXPECT_EQ(lines_of(out, "dictionary").at(0).at(1), "20");
}
