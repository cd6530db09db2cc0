// analyze --json carries every figure an outside check needs (issue 34 point 7): from the JSON alone,
// with none of Waymark's estimation code, the LQR gains and the decoupled recursion of 001 Alg. 1 for the
// slant-range (UWB) and camera-marker examples give back the S_t, a_t and t_max the file states.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/estimation/analysis.hpp"
#include "core/exports/analysis_json.hpp"
#include "support/examples.hpp"

using namespace waymark;
using nlohmann::json;

namespace {

Eigen::MatrixXd matrix(const json& rows) {
  Eigen::MatrixXd m(rows.size(), rows[0].size());
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j) m(i, j) = rows[i][j].get<double>();
  return m;
}

struct Recomputed {
  double worst_relative = 0.0;  // max over t of ||S_t - S_t(json)|| / ||S_t(json)||
  int t_max = -2;
  int visible_steps = 0;
};

// An outside check's own implementation, from docs/model.md's formulas and the JSON's fields only.
Recomputed recompute(const json& j, const json& tr) {
  const json& robot = j["robot"];
  const double dt = robot["dt"], sv = robot["sigma_v"], so = robot["sigma_omega"];
  const double sr = robot["sigma_r"], sb = robot["sigma_b"], sp = robot["sigma_p"], spsi = robot["sigma_psi"];
  const double hs = robot["sensor_height"];
  const bool yaw_row = robot["marker_yaw"];
  const std::string sensor = robot["sensor"];
  const Eigen::Matrix3d C = matrix(robot["C"]), Sigma0 = matrix(robot["Sigma0"]);
  const Eigen::Matrix2d D = matrix(robot["D"]), Q = Eigen::Vector2d(sv * sv, so * so).asDiagonal();
  std::map<std::string, Eigen::Vector3d> landmark;  // x, y, dz
  for (const auto& l : j["landmarks"])
    landmark[l["id"]] = Eigen::Vector3d(l["x"], l["y"], l["z"].is_null() ? 0.0 : l["z"].get<double>() - hs);

  const json& steps = tr["steps"];
  const int T = static_cast<int>(steps.size()) - 1;
  std::vector<Eigen::Vector3d> x(T + 1);
  std::vector<Eigen::Vector2d> u(T + 1, Eigen::Vector2d::Zero());
  for (int t = 0; t <= T; ++t) {
    x[t] = Eigen::Vector3d(steps[t]["x"][0], steps[t]["x"][1], steps[t]["x"][2]);
    if (t > 0) u[t] = Eigen::Vector2d(steps[t]["u"][0], steps[t]["u"][1]);
  }
  std::vector<Eigen::Matrix3d> A(T + 1, Eigen::Matrix3d::Identity());
  std::vector<Eigen::Matrix<double, 3, 2>> B(T + 1, Eigen::Matrix<double, 3, 2>::Zero());
  for (int t = 1; t <= T; ++t) {
    const double c = std::cos(x[t - 1][2]), s = std::sin(x[t - 1][2]);
    A[t](0, 2) = -dt * u[t][0] * s, A[t](1, 2) = dt * u[t][0] * c;
    B[t] << dt * c, 0.0, dt * s, 0.0, 0.0, dt;
  }
  // LQR, backward: L_t = -(B'PB + D)^-1 B'PA, P_{t-1} = C + A'P(A + BL).
  std::vector<Eigen::Matrix<double, 2, 3>> L(T + 1);
  Eigen::Matrix3d P = C;
  for (int t = T; t >= 1; --t) {
    L[t] = -(B[t].transpose() * P * B[t] + D).ldlt().solve(B[t].transpose() * P * A[t]);
    P = C + A[t].transpose() * P * (A[t] + B[t] * L[t]);
  }
  Recomputed out;
  const double c_p = j["c"];
  Eigen::Matrix3d Sigma = Sigma0, M = Eigen::Matrix3d::Zero();
  bool holds = true;
  auto check = [&](int t, const Eigen::Matrix3d& S) {
    const Eigen::Matrix3d given = matrix(steps[t]["S"]);
    out.worst_relative = std::max(out.worst_relative, (S - given).norm() / given.norm());
    const double a =
        c_p * std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(S.topLeftCorner<2, 2>()).eigenvalues()[1]);
    if (holds && !(a <= steps[t]["d_max"].get<double>())) holds = false, out.t_max = t - 1;
  };
  check(0, Sigma0);
  for (int t = 1; t <= T; ++t) {
    const Eigen::Matrix3d ABL = A[t] + B[t] * L[t];
    const Eigen::Matrix3d Mbar = ABL * M * ABL.transpose();
    const Eigen::Matrix3d Sbar = A[t] * Sigma * A[t].transpose() + B[t] * Q * B[t].transpose();
    check(t, Sbar + Mbar);
    std::vector<Eigen::RowVector3d> rows;
    std::vector<double> r;
    for (const auto& id : steps[t]["visible"]) {
      const Eigen::Vector3d& l = landmark.at(id);
      const double dx = l[0] - x[t][0], dy = l[1] - x[t][1], c = std::cos(x[t][2]), s = std::sin(x[t][2]);
      if (sensor == "range" || sensor == "range-bearing") {
        const double z = std::sqrt(dx * dx + dy * dy + l[2] * l[2]);  // slant range
        rows.emplace_back(-dx / z, -dy / z, 0.0), r.push_back(sr * sr);
      }
      if (sensor == "bearing" || sensor == "range-bearing") {
        const double q = dx * dx + dy * dy;
        rows.emplace_back(dy / q, -dx / q, -1.0), r.push_back(sb * sb);
      }
      if (sensor == "camera-marker") {
        rows.emplace_back(-c, -s, -s * dx + c * dy), r.push_back(sp * sp);
        rows.emplace_back(s, -c, -c * dx - s * dy), r.push_back(sp * sp);
        if (yaw_row) rows.emplace_back(0.0, 0.0, -1.0), r.push_back(spsi * spsi);
      }
    }
    out.visible_steps += !steps[t]["visible"].empty();
    if (rows.empty()) {
      Sigma = Sbar, M = Mbar;
      continue;
    }
    Eigen::MatrixXd H(rows.size(), 3);
    for (size_t k = 0; k < rows.size(); ++k) H.row(k) = rows[k];
    const Eigen::MatrixXd R = Eigen::Map<const Eigen::VectorXd>(r.data(), r.size()).asDiagonal();
    const Eigen::MatrixXd K = (H * Sbar * H.transpose() + R).ldlt().solve(H * Sbar).transpose();
    M = Mbar + K * H * Sbar;
    Sigma = (Eigen::Matrix3d::Identity() - K * H) * Sbar;
  }
  if (holds) out.t_max = T;
  return out;
}

void expect_recomputable(const std::string& example) {
  const auto p = test_support::load_example(example);
  const json j = exports::analysis_json(p, estimation::analyze(p));
  for (const char* key : {"sigma_p", "sigma_psi", "sensor_height", "r_min", "marker_yaw"})
    EXPECT_TRUE(j["robot"].contains(key)) << key;
  for (const auto& l : j["landmarks"])
    for (const char* key : {"z", "yaw", "r_min", "r_max"}) ASSERT_TRUE(l.contains(key)) << key;
  for (const auto& tr : j["trajectories"]) {
    const auto r = recompute(j, tr);
    EXPECT_LT(r.worst_relative, 1e-9) << example << " " << tr["name"];
    EXPECT_EQ(r.t_max, tr["t_max"].get<int>()) << example << " " << tr["name"];
    EXPECT_GT(r.visible_steps, 0) << "the check must see measurements to mean anything";
  }
}

}  // namespace

TEST(AnalysisJson, CameraMarkerRecursionFromTheJsonAlone) { expect_recomputable("t1-figure-eight-camera-marker"); }

TEST(AnalysisJson, SlantRangeRecursionFromTheJsonAlone) { expect_recomputable("warehouse-60x40-uwb"); }

TEST(AnalysisJson, PlanarLandmarksHaveNoHeight) {
  const auto p = test_support::load_example("t1-figure-eight-range-bearing");
  const json j = exports::analysis_json(p, estimation::analyze(p));
  ASSERT_FALSE(j["landmarks"].empty());
  EXPECT_TRUE(j["landmarks"][0]["z"].is_null());
  EXPECT_DOUBLE_EQ(j["landmarks"][0]["r_max"].get<double>(), p.robot.fov);
  expect_recomputable("t1-figure-eight-range-bearing");
}
