// Issue 32: every document gives each marker's yaw, read back by that document's own reader and compared
// with the plan to 0.1 deg: the CSV and the JSON list (Python's csv and json), the DXF (ezdxf: the YAW
// attribute and the MARKER block's turn), the PDF (poppler: the table's "top deg"), the SVG (the drawn
// symbol's tip, to the drawing's precision) and fiducial_slam's map (its rz).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "cli/cli_run.hpp"
#include "core/installation/installation_list.hpp"
#include "core/installation/marker_codes.hpp"
#include "core/model/angles.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;
using test_cli::example;
using test_cli::have;
using test_cli::python;
using test_cli::run_waymark;
using test_cli::scratch;
using test_cli::shell;

namespace {

const std::string readers = std::string(WAYMARK_SOURCE_DIR) + "/tests/readers/";

struct Plan {
  std::string path;
  installation::InstallationList list;
  std::map<int, const installation::InstallationRow*> by_number;
};

// T1 with its ceiling AprilTags turned, every marker its own yaw (one near +-180 deg), and one marker
// below the sensor, face up.
Plan yawed_plan() {
  auto p = project::load_project(example("t1-figure-eight-camera-marker.json")).project;
  for (size_t k = 0; k < p.landmarks.size(); ++k) p.landmarks[k].yaw = model::wrap_angle(-3.1 + 0.77 * k);
  p.landmarks.back().height = 0.2;
  Plan plan;
  plan.path = scratch("yawed.json").string();
  project::save_project(p, plan.path);
  p = project::load_project(plan.path).project;
  installation::InstallationOptions io;
  io.family = installation::default_marker_family(p);
  plan.list = installation::installation_list(p, io);
  for (const auto& r : plan.list.rows) plan.by_number[r.number] = &r;
  return plan;
}

double error_deg(double a, double b) {
  return std::abs(model::rad_to_deg(model::wrap_angle(model::deg_to_rad(a - b))));
}

std::string exported(const Plan& plan, const std::string& format, const std::string& name) {
  const auto out = scratch(name);
  const auto r = run_waymark("export " + plan.path + " --format " + format + " -o " + out.string());
  EXPECT_EQ(r.rc, 0) << format << ": " << r.err;
  return out.string();
}

}  // namespace

TEST(MarkerYaw, ThePlanHasEveryKindOfMarker) {
  const auto plan = yawed_plan();
  int down = 0, up = 0;
  for (const auto& r : plan.list.rows) (r.facing == installation::Facing::down ? down : up)++;
  EXPECT_GT(down, 0);
  EXPECT_EQ(up, 1);
  for (const auto& r : plan.list.rows) {
    // The top edge is the marker's y axis: turned a quarter from x, the sense set by the face.
    EXPECT_NEAR(error_deg(installation::degrees(installation::top_edge(r)), installation::degrees(r.yaw)), 90.0, 1e-9);
  }
}

TEST(MarkerYaw, CsvAndJsonThroughPython) {
  if (!have(python)) GTEST_SKIP() << "python3 is not installed";
  const auto plan = yawed_plan();
  for (const std::string format : {"csv", "json"}) {
    const auto [rc, out] =
        shell(python + " " + readers + "check_yaw.py " + format + " " + exported(plan, format, "plan." + format));
    ASSERT_EQ(rc, 0) << out;
    std::istringstream in(out);
    size_t n = 0;
    for (std::string line; std::getline(in, line); ++n) {
      std::istringstream f(line);
      int number = 0;
      double yaw = 0, top = 0;
      std::string face;
      ASSERT_TRUE(f >> number >> yaw >> top >> face) << line;
      const auto& r = *plan.by_number.at(number);
      EXPECT_LT(error_deg(yaw, installation::degrees(r.yaw)), 0.1) << format << " " << line;
      EXPECT_LT(error_deg(top, installation::degrees(installation::top_edge(r))), 0.1) << format << " " << line;
      EXPECT_EQ(face, installation::to_string(r.facing));
    }
    EXPECT_EQ(n, plan.list.rows.size()) << format;
  }
}

TEST(MarkerYaw, DxfThroughEzdxf) {
  if (shell(python + " -c 'import ezdxf'").first != 0) GTEST_SKIP() << "python3-ezdxf is not installed";
  const auto plan = yawed_plan();
  const auto [rc, out] = shell(python + " " + readers + "check_dxf.py " + exported(plan, "dxf", "plan.dxf"));
  ASSERT_EQ(rc, 0) << out;
  std::istringstream in(out);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("yaw\t", 0) != 0) continue;
    std::vector<std::string> v;
    std::istringstream fields(line);
    for (std::string w; std::getline(fields, w, '\t');) v.push_back(w);
    ASSERT_EQ(v.size(), 5u) << line;
    const auto& r = *plan.by_number.at(std::stoi(v[1]));
    EXPECT_LT(error_deg(std::stod(v[2]), installation::degrees(r.yaw)), 0.1) << line;
    EXPECT_EQ(v[3], r.facing == installation::Facing::down ? "DOWN" : "UP");
    // The block's +y (its point) turned by the insert's rotation is the top edge.
    EXPECT_LT(error_deg(std::stod(v[4]) + 90.0, installation::degrees(installation::top_edge(r))), 0.1) << line;
    ++n;
  }
  EXPECT_EQ(n, plan.list.rows.size());
}

TEST(MarkerYaw, PdfTableThroughPoppler) {
  if (!have("pdftotext")) GTEST_SKIP() << "poppler-utils is not installed";
  const auto plan = yawed_plan();
  // The column right of the drawing (A4 landscape: from 563 pt), so that no grid number of the drawing
  // shares a line with a row.
  const auto [rc, out] =
      shell("pdftotext -layout -f 1 -l 1 -x 560 -y 0 -W 282 -H 595 " + exported(plan, "pdf", "plan.pdf") + " -");
  ASSERT_EQ(rc, 0) << out;
  // The table's rows: # code id x y h top A B.
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line) &&
         !(line.find("code") != std::string::npos && line.find("top deg") != std::string::npos)) {
  }
  size_t n = 0;
  for (; n < plan.list.rows.size() && std::getline(in, line); ++n) {
    std::istringstream f(line);
    int number = 0, code = 0;
    std::string id;
    double x, y, h, top;
    ASSERT_TRUE(f >> number >> code >> id >> x >> y >> h >> top) << line;
    const auto& r = *plan.by_number.at(number);
    EXPECT_EQ(id, r.id);
    EXPECT_LT(error_deg(top, installation::degrees(installation::top_edge(r))), 0.1) << line;
  }
  EXPECT_EQ(n, plan.list.rows.size());
}

TEST(MarkerYaw, SvgSymbolsPointAtTheTopEdge) {
  if (!have(python)) GTEST_SKIP() << "python3 is not installed";
  const auto plan = yawed_plan();
  const auto [rc, out] = shell(python + " " + readers + "check_yaw.py svg " + exported(plan, "svg", "plan.svg"));
  ASSERT_EQ(rc, 0) << out;
  std::istringstream in(out);
  size_t n = 0;
  for (std::string line; std::getline(in, line); ++n) {
    std::istringstream f(line);
    int number = 0;
    double top = 0;
    ASSERT_TRUE(f >> number >> top) << line;
    // The symbol is a few points wide, written to 0.01 pt: its direction to a few tenths of a degree.
    EXPECT_LT(error_deg(top, installation::degrees(installation::top_edge(*plan.by_number.at(number)))), 0.5) << line;
  }
  EXPECT_EQ(n, plan.list.rows.size());
}

TEST(MarkerYaw, FiducialSlamRz) {
  const auto plan = yawed_plan();
  std::istringstream in(test_cli::slurp(exported(plan, "fiducial-slam", "map.txt")));
  size_t k = 0;
  // fiducial_slam's loadMap: id x y z rx ry rz variance numObs, degrees.
  for (std::string line; std::getline(in, line); ++k) {
    std::istringstream f(line);
    int id = 0, obs = 0;
    double x, y, z, rx, ry, rz, var;
    ASSERT_TRUE(f >> id >> x >> y >> z >> rx >> ry >> rz >> var >> obs) << line;
    const auto& r = plan.list.rows.at(k);
    EXPECT_LT(error_deg(rz, installation::degrees(r.yaw)), 0.1) << line;
    EXPECT_DOUBLE_EQ(rx, r.facing == installation::Facing::down ? 180.0 : 0.0);
  }
  EXPECT_EQ(k, plan.list.rows.size());
}
