#include "core/io/analysis_json.hpp"

namespace waymark::io {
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

}  // namespace

json analysis_json(const project::Project& p, const estimation::ProjectAnalysis& a) {
  const auto& r = p.robot;
  json j;
  j["waymark_analysis"] = 1;
  j["p_min"] = p.p_min;
  j["c"] = estimation::confidence_scale(p.p_min);
  j["robot"] = {{"dt", r.dt},
                {"sigma_v", r.sigma_v},
                {"sigma_omega", r.sigma_omega},
                {"sigma_r", r.sigma_r},
                {"sigma_b", r.sigma_b},
                {"fov", r.fov},
                {"sensor", std::string(model::to_string(p.sensor))},
                {"Sigma0", matrix_json(r.Sigma0())},
                {"C", matrix_json(r.C())},
                {"D", matrix_json(r.D())}};
  j["landmarks"] = json::array();
  for (const auto& l : p.landmarks) j["landmarks"].push_back({{"id", l.id}, {"x", l.x}, {"y", l.y}});
  j["trajectories"] = json::array();
  for (const auto& ta : a.trajectories) {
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
    }
    j["trajectories"].push_back(
        {{"name", ta.trajectory.name}, {"T", T}, {"t_max", ta.apriori.t_max}, {"steps", std::move(steps)}});
  }
  return j;
}

}  // namespace waymark::io
