#include "core/montecarlo/result_json.hpp"

namespace waymark::montecarlo {

using nlohmann::json;

json to_json(const Stretch& s) {
  return {{"t_begin", s.t_begin},           {"t_end", s.t_end},         {"peak_t", s.peak_t},
          {"peak_miss", s.peak_miss},       {"mean_miss", s.mean_miss}, {"length", s.length},
          {"from", {s.from[0], s.from[1]}}, {"to", {s.to[0], s.to[1]}}};
}

json result_json(const Result& r, const Settings& s, bool per_step) {
  json j;
  // Version 2: "interval" is over episodes (version 1's was over (episode, t) pairs, far too narrow);
  // p_run, p_run_interval and verdict are new, overall and per trajectory; so are run_verdict (p_run's
  // verdict) and "guarantee" (which of the two decides the exit code).
  j["waymark_validation"] = 2;
  j["settings"] = project::montecarlo_settings_json(s);
  j["p_min"] = r.p_min;
  j["episodes"] = r.episodes_done;
  // p_mc and interval: the control-variate estimate when it ran (docs/model.md, Control variate); the plain
  // share of (episode, t) pairs and its interval beside them.
  j["p_mc"] = r.p_mc;
  j["interval"] = {r.interval.lo, r.interval.hi};
  j["control_variate"] = s.control_variate;
  j["variance_reduction"] = r.variance_reduction;
  j["p_mc_plain"] = r.p_mc_plain;
  j["interval_plain"] = {r.interval_plain.lo, r.interval_plain.hi};
  j["p_run"] = r.p_run;
  j["p_run_interval"] = {r.p_run_interval.lo, r.p_run_interval.hi};
  j["verdict"] = std::string(to_string(r.verdict));
  j["run_verdict"] = std::string(to_string(r.run_verdict));
  j["guarantee"] = std::string(to_string(r.guarantee));
  j["stopped_early"] = r.stopped_early;
  j["pairs"] = r.pairs;
  j["inside"] = r.inside;
  j["diverged"] = r.diverged;
  j["meets_p_min"] = r.meets_p_min();
  j["seconds"] = r.seconds;
  j["threads"] = r.threads;
  const double episodes = static_cast<double>(r.episodes_done) * static_cast<double>(r.trajectories.size());
  j["episodes_per_second"] = r.seconds > 0.0 ? episodes / r.seconds : 0.0;
  j["trajectories"] = json::array();
  for (const auto& t : r.trajectories) {
    json jt = {{"name", t.name},
               {"T", t.T},
               {"episodes", t.episodes},
               {"p_mc", t.p_mc},
               {"interval", {t.interval.lo, t.interval.hi}},
               {"episode_se", t.episode_se},
               {"variance_reduction", t.variance_reduction},
               {"p_mc_plain", t.p_mc_plain},
               {"interval_plain", {t.interval_plain.lo, t.interval_plain.hi}},
               {"gamma", t.gamma},
               {"p_linear", t.pairs > 0 ? static_cast<double>(t.inside_linear) / static_cast<double>(t.pairs) : 0.0},
               {"beta", t.beta},
               {"p_run", t.p_run},
               {"p_run_interval", {t.p_run_interval.lo, t.p_run_interval.hi}},
               {"verdict", std::string(to_string(t.verdict))},
               {"run_verdict", std::string(to_string(t.run_verdict))},
               {"diverged", t.diverged},
               {"first_diverged", t.first_diverged},
               {"worst_stretch", to_json(t.worst)}};
    if (per_step) jt["miss_share"] = t.miss_share();
    j["trajectories"].push_back(std::move(jt));
  }
  return j;
}

}  // namespace waymark::montecarlo
