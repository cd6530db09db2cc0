#include "core/exports/analysis_json.hpp"

#include <cmath>

namespace waymark::exports {
namespace {

using nlohmann::json;

template <class M>
json matrix_json(const M& m) {
  json rows = json::array();
  for (int i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (int j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

json robot_json(const project::Project& p) {
  const auto& r = p.robot;
  return {{"dt", r.dt},
          {"sigma_v", r.sigma_v},
          {"sigma_omega", r.sigma_omega},
          {"sigma_r", r.sigma_r},
          {"sigma_b", r.sigma_b},
          {"fov", r.fov},
          // The hardware sensors' figures (docs/model.md, Hardware sensors): what an outside check
          // needs to recompute the slant-range and camera-marker recursions.
          {"r_min", r.r_min},
          {"sensor_height", r.sensor_height},
          {"sigma_p", r.sigma_p},
          {"sigma_psi", r.sigma_psi},
          {"marker_yaw", r.marker_yaw},
          {"opening_angle", r.opening_angle},
          {"marker_size", r.marker_size},
          {"paper_visibility", r.paper_visibility},
          {"p_detect", r.p_detect},
          {"min_visible", r.min_visible},
          {"sensor", std::string(model::to_string(p.sensor))},
          {"Sigma0", matrix_json(r.Sigma0())},
          {"C", matrix_json(r.C())},
          {"D", matrix_json(r.D())}};
}

// z: the mounting height the analysis used (its own, else the project's default; null: planar, at the
// sensor's height); r_min, r_max: its field of view, the horizontal annulus it is seen from.
json landmarks_json(const project::Project& p) {
  json out = json::array();
  const auto dz = p.landmark_dz();
  const auto default_height = p.default_landmark_height();
  for (size_t i = 0; i < p.landmarks.size(); ++i) {
    const auto& l = p.landmarks[i];
    const auto view = model::field_of_view(p.sensor, p.robot, dz[i]);
    const auto z = l.height ? l.height : default_height;
    out.push_back({{"id", l.id},
                   {"x", l.x},
                   {"y", l.y},
                   {"z", z ? json(*z) : json(nullptr)},
                   {"yaw", l.yaw ? json(*l.yaw) : json(nullptr)},
                   {"r_min", view.r_min},
                   {"r_max", view.r_max}});
  }
  return out;
}

json trajectory_json(const project::Project& p, const estimation::TrajectoryAnalysis& ta) {
  json steps = json::array();
  const int T = ta.trajectory.T();
  for (int t = 0; t <= T; ++t) {
    const auto& x = ta.trajectory.x[t];
    json visible = json::array();
    if (t < static_cast<int>(ta.apriori.visible.size()))
      for (int idx : ta.apriori.visible[t]) visible.push_back(p.landmarks[idx].id);
    steps.push_back({{"t", t},
                     {"x", {x[0], x[1], x[2]}},
                     {"u", t == 0 ? json(nullptr) : json{ta.trajectory.u[t][0], ta.trajectory.u[t][1]}},
                     {"S", matrix_json(ta.apriori.S[t])},
                     {"a", ta.apriori.a[t]},
                     {"d_max", ta.lin.d_max[t]},
                     {"visible", visible}});
    if (ta.lin.area >= 0) steps.back()["carry"] = ta.carry_at(t);
  }
  json jt = {{"name", ta.trajectory.name}, {"T", T}, {"t_max", ta.apriori.t_max}, {"steps", std::move(steps)}};
  // A lane of a free-navigation area starts from the area's entry covariance, not the robot's Sigma0.
  if (ta.lin.area >= 0) {
    jt["area"] = p.areas.at(static_cast<size_t>(ta.lin.area)).name;
    jt["Sigma0"] = matrix_json(ta.lin.Sigma0);
  }
  return jt;
}

// Line of sight (docs/model.md): exactly the occluders the analysis used, in world m; height null: full.
json occluders_json(const project::Project& p) {
  json out = json::array();
  if (p.floorplan)
    for (const auto& o : p.floorplan->occluders()) {
      json pts = json::array();
      for (const auto& q : o.points) pts.push_back({q.x(), q.y()});
      out.push_back({{"points", std::move(pts)},
                     {"closed", o.closed},
                     {"height", std::isinf(o.height) ? json(nullptr) : json(o.height)}});
    }
  return out;
}

}  // namespace

json analysis_json(const project::Project& p, const estimation::ProjectAnalysis& a) {
  json j;
  j["waymark_analysis"] = 1;
  j["p_min"] = p.p_min;
  j["c"] = estimation::confidence_scale(p.p_min);
  j["robot"] = robot_json(p);
  j["landmarks"] = landmarks_json(p);
  j["trajectories"] = json::array();
  for (const auto& ta : a.trajectories) j["trajectories"].push_back(trajectory_json(p, ta));
  // docs/model.md, Free navigation: per area, its entry covariance, and how far the lanes' filter covariance
  // comes to leaving it (above 1: it leaves it somewhere).
  if (!a.areas.empty()) {
    j["areas"] = json::array();
    for (const auto& e : a.areas)
      j["areas"].push_back({{"name", e.name},
                            {"lanes", e.lanes},
                            {"lanes_holding", e.holding},
                            {"turns", e.turns},
                            {"turns_holding", e.turns_holding},
                            {"length", e.length},
                            {"entry_scale", e.scale},
                            {"Sigma_in", matrix_json(e.Sigma_in)},
                            {"carry", e.carry}});
  }
  j["occluders"] = occluders_json(p);
  return j;
}

}  // namespace waymark::exports
