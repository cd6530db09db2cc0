#include "core/jobs/repair.hpp"

#include <algorithm>
#include <set>

#include "core/base/error.hpp"
#include "core/base/format.hpp"
#include "core/base/text_escape.hpp"
#include "core/jobs/missions.hpp"

namespace waymark::jobs {
namespace {

RepairRound summarise_round(int round, const std::vector<project::Landmark>& set, int added, double scale,
                            double p_min_internal, bool valid, const montecarlo::Result& v) {
  RepairRound r;
  r.round = round;
  r.landmarks = static_cast<int>(set.size());
  r.added = added;
  r.target_scale = scale;
  r.p_min_internal = p_min_internal;
  r.placement_valid = valid;
  r.p_mc = v.p_mc;
  r.interval = v.interval;
  r.p_run = v.p_run;
  r.p_run_interval = v.p_run_interval;
  r.verdict = v.decisive();
  r.worst_p_mc = 1.0;
  for (const auto& t : v.trajectories)
    if (t.p_mc <= r.worst_p_mc) r.worst_p_mc = t.p_mc, r.worst_trajectory = t.name;
  return r;
}

}  // namespace

RepairResult validate_and_repair(const project::Project& p, const RepairOptions& o) {
  if (o.max_rounds < 1) throw Error("repair: max_rounds must be >= 1");
  if (!(o.scale_factor > 0.0 && o.scale_factor < 1.0)) throw Error("repair: scale_factor must be in (0, 1)");
  if (!(o.miss_factor > 0.0 && o.miss_factor <= 1.0)) throw Error("repair: miss_factor must be in (0, 1]");
  std::set<std::string> fixed_ids;
  for (const auto& l : p.landmarks)
    if (l.fixed) fixed_ids.insert(l.id);

  RepairResult out;
  project::Project work = p;  // its landmarks: the set of the current round
  double scale = o.placement.target_scale;
  double p_min_internal = o.placement.p_min.value_or(p.p_min);
  bool placed_once = false;  // the first round that places runs the pilot (jobs::place)
  // Free-navigation areas are judged by their random missions (docs/model.md, Free navigation), drawn once:
  // each round's Monte Carlo drives the routes and the missions together, so a mission that fails where the
  // lattice holds tightens the next round's target like a failing route.
  const auto missions = draw_missions(p, o.validation.seed, default_missions);
  for (int round = 0; round < o.max_rounds; ++round) {
    base::check(o.cancel);
    int added = 0;
    bool valid = true;
    if (round > 0 || o.place_first) {
      placement::Options po = o.placement;
      po.cancel = o.cancel ? o.cancel : po.cancel;
      po.target_scale = scale;
      po.p_min = p_min_internal;
      if (o.max_landmarks > 0)
        po.max_landmarks = po.max_landmarks > 0 ? std::min(po.max_landmarks, o.max_landmarks) : o.max_landmarks;
      project::Project input = work;
      // Later rounds keep what is there: every landmark so far is fixed for the placement, which adds.
      if (round > 0 && o.keep_placed)
        for (auto& l : input.landmarks) l.fixed = true;
      const int before = static_cast<int>(
          std::count_if(input.landmarks.begin(), input.landmarks.end(), [](const auto& l) { return l.fixed; }));
      if (!placed_once) {
        placed_once = true;
        PlaceOptions first{po, o.linearization_radius, o.validation.seed};
        PlacedPlan plan = place(input, first);
        out.placement = std::move(plan.result);
        out.radius = std::move(plan.radius);
      } else {
        po.linearization_radius = out.radius.radius;
        out.placement = placement::place_landmarks(input, po);
      }
      valid = out.placement.valid;
      added = static_cast<int>(out.placement.landmarks.size()) - before;
      work.landmarks = out.placement.landmarks;
      for (auto& l : work.landmarks) l.fixed = fixed_ids.count(l.id) > 0;
    }
    out.validation = montecarlo::validate(missions.empty() ? work : missions_project(work, missions, true),
                                          o.validation, {}, o.cancel);
    out.rounds.push_back(summarise_round(round, work.landmarks, added, scale, p_min_internal, valid, out.validation));
    if (o.on_round) o.on_round(out.rounds.back());
    out.reached = out.validation.decisive() == montecarlo::Verdict::meets;
    if (out.reached) {
      out.stop_reason = project::meets_reason(o.validation.guarantee == montecarlo::Guarantee::run);
      break;
    }
    if (o.max_landmarks > 0 && static_cast<int>(work.landmarks.size()) >= o.max_landmarks) {
      out.stop_reason = "landmark cap of " + std::to_string(o.max_landmarks) + " reached";
      break;
    }
    if (round + 1 == o.max_rounds) {
      out.stop_reason = "round limit of " + std::to_string(o.max_rounds) + " reached";
      break;
    }
    // 000 V-B: rerun the placement for a smaller d_max (here: a smaller internal target) or a larger p_min.
    scale *= o.scale_factor;
    p_min_internal = 1.0 - (1.0 - p_min_internal) * o.miss_factor;
  }
  out.landmarks = work.landmarks;
  return out;
}

std::string repair_round_text(const RepairRound& r) {
  return base::format(
      "round %d: %d landmarks (+%d), target %.3f x d_max, p_MC %.5f [%.5f, %.5f], p_run %.4f [%.4f, %.4f], %s, worst "
      "%s p_MC %.5f",
      r.round, r.landmarks, r.added, r.target_scale, r.p_mc, r.interval.lo, r.interval.hi, r.p_run, r.p_run_interval.lo,
      r.p_run_interval.hi, std::string(montecarlo::to_string(r.verdict)).c_str(),
      base::quoted_name(r.worst_trajectory).c_str(), r.worst_p_mc);
}

std::string repair_outcome_text(const RepairResult& r) {
  return r.reached ? r.stop_reason : "p_min not met: " + r.stop_reason;
}

}  // namespace waymark::jobs
