#include "core/estimation/analysis.hpp"

#include "core/base/compare_text.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <span>

#include "core/base/error.hpp"
#include "core/base/parallel.hpp"
#include "core/estimation/entry_covariance.hpp"
#include "core/estimation/lanes.hpp"

namespace waymark::estimation {

bool ProjectAnalysis::guarantee_holds() const {
  return std::all_of(trajectories.begin(), trajectories.end(), [](const auto& t) { return t.guarantee_holds(); });
}

namespace {

// Errors name the trajectory's place in the project ("/trajectories/2: ..."); the caller adds the file.
void check_work(const project::Project& p, const std::vector<LaneRoute>& lanes) {
  try {
    model::check_project_steps(p.trajectories, p.robot);
  } catch (const Error& e) {
    throw Error(std::string("/trajectories: ") + e.what());
  }
  if (lanes.empty()) return;
  std::vector<model::TrajectorySpec> all = p.trajectories;
  for (const auto& l : lanes) all.push_back(l.spec);
  try {
    model::check_project_steps(all, p.robot);
  } catch (const Error& e) {
    throw Error(std::string("/areas: with the areas' lanes, ") + e.what());
  }
}

model::Trajectory desired_trajectory(const project::Project& p, size_t i) {
  try {
    return model::generate_trajectory(p.trajectories[i], p.robot);
  } catch (const Error& e) {
    throw Error("/trajectories/" + std::to_string(i) + ": " + e.what());
  }
}

}  // namespace

std::shared_ptr<const model::Occluders> project_occluders(const project::Project& p) {
  if (!p.floorplan) return nullptr;
  auto occ = std::make_shared<const model::Occluders>(p.floorplan->occluders());
  return occ->empty() ? nullptr : occ;
}

std::vector<model::Crossing> route_crossings(const model::Trajectory& tr, const model::Occluders* occ) {
  std::vector<model::Crossing> out;
  if (!occ || occ->empty()) return out;
  for (int t = 0; t < tr.T() && out.size() < max_route_crossings; ++t) {
    const Eigen::Vector2d a = tr.x[t].head<2>(), b = tr.x[t + 1].head<2>();
    double s = 0.0;
    int k = 0;
    if (occ->first_crossing(a, b, s, k)) out.push_back({t, a + s * (b - a), k});
  }
  return out;
}

std::string crossing_count(size_t n) {
  return (n >= max_route_crossings ? "at least " : "") + std::to_string(n) + (n == 1 ? " crossing" : " crossings");
}

std::string occluder_layer(const project::Project& p, const model::Occluders& occ, int occluder) {
  const int layer = occ.list().at(static_cast<size_t>(occluder)).layer;
  if (p.floorplan && layer >= 0 && layer < static_cast<int>(p.floorplan->layers.size()))
    return p.floorplan->layers[static_cast<size_t>(layer)].name;
  return "floor plan";
}

std::vector<std::string> route_occluder_warnings(const project::Project& p) {
  std::vector<std::string> out;
  const auto occ = project_occluders(p);
  if (!occ) return out;
  for (size_t i = 0; i < p.trajectories.size(); ++i) {
    model::Trajectory tr;
    try {
      tr = desired_trajectory(p, i);
    } catch (const std::exception&) {
      continue;  // the analysis says why
    }
    const auto crossings = route_crossings(tr, occ.get());
    if (crossings.empty()) continue;
    const auto& c = crossings.front();
    char buf[160];
    std::snprintf(buf, sizeof buf, "at t %d (x %.2f, y %.2f)", c.t, c.at.x(), c.at.y());
    out.push_back("route \"" + p.trajectories[i].name + "\" (/trajectories/" + std::to_string(i) +
                  ") crosses layer \"" + occluder_layer(p, *occ, c.occluder) + "\" of the floor plan " + buf + " (" +
                  crossing_count(crossings.size()) +
                  "): a robot cannot drive through it; move the route to the aisle or the plan's layer off occluding");
  }
  return out;
}

std::vector<Linearization> linearize_project(const project::Project& p, std::vector<model::Trajectory>* trajectories) {
  const auto lanes = area_lanes(p);
  check_work(p, lanes);
  std::vector<Linearization> out;
  const auto occluders = project_occluders(p);
  for (size_t i = 0; i < p.trajectories.size(); ++i) {
    model::Trajectory tr = desired_trajectory(p, i);
    out.push_back(linearize(tr, p.robot, p.sensor, p.p_min, p.regions, p.d_max, p.default_dz()));
    out.back().occluders = occluders;
    if (trajectories) trajectories->push_back(std::move(tr));
  }
  const Eigen::Vector3d sd = entry_sd(p.robot);
  const size_t first_lane = out.size();
  // The entry covariance takes half of the smallest d_max the area's lanes meet: the area's, or a tighter
  // region's inside it (a pick zone), so that one entry covariance serves every lane of the area.
  std::vector<double> entry_d_max(p.areas.size());
  for (size_t i = 0; i < p.areas.size(); ++i) entry_d_max[i] = p.area_d_max(i);
  for (const auto& lane : lanes) {
    model::Trajectory tr;
    try {
      tr = model::generate_trajectory(lane.spec, p.robot);
    } catch (const Error& e) {
      throw Error("/areas/" + std::to_string(lane.area) + ": lane \"" + lane.spec.name + "\": " + e.what());
    }
    out.push_back(linearize(tr, p.robot, p.sensor, p.p_min, p.regions, p.area_d_max(lane.area), p.default_dz()));
    auto& lin = out.back();
    lin.occluders = occluders;
    lin.area = lane.area;
    lin.turn = lane.turn;
    lin.entry_sd = sd;
    for (double d : lin.d_max) entry_d_max[lane.area] = std::min(entry_d_max[lane.area], d);
    if (trajectories) trajectories->push_back(std::move(tr));
  }
  for (size_t k = first_lane; k < out.size(); ++k) {
    auto& lin = out[k];
    lin.entry_scale = entry_scale(p.robot, p.p_min, entry_d_max[lin.area]);
    lin.Sigma0 = lin.entry_scale * sd.cwiseAbs2().asDiagonal();
  }
  return out;
}

double TrajectoryAnalysis::carry_at(int t) const {
  return t < static_cast<int>(apriori.carry.size()) ? apriori.carry[t] : 0.0;
}

bool TrajectoryAnalysis::holds_at(int t) const {
  const int seen = t < static_cast<int>(apriori.seen.size()) ? apriori.seen[t] : 0;
  return step_holds(t, guarantee_bound(lin, t, apriori.a[t], carry_at(t)), lin.d_max[t], seen, lin.profile.min_visible);
}

std::string TrajectoryAnalysis::failure_reason(int t) const {
  if (!(apriori.a[t] <= lin.d_max[t])) return "a " + base::compare_text(apriori.a[t], ">", lin.d_max[t], "m");
  if (carry_at(t) > 1.0) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "the filter covariance leaves the entry covariance (x%.2f)", carry_at(t));
    return buf;
  }
  const int seen = t < static_cast<int>(apriori.seen.size()) ? apriori.seen[t] : 0;
  return std::to_string(seen) + (seen == 1 ? " landmark" : " landmarks") + " in view < min_visible " +
         std::to_string(lin.profile.min_visible);
}

namespace {

void run_recursion(TrajectoryAnalysis& ta, std::span<const Eigen::Vector2d> landmarks, std::span<const double> dz) {
  ta.apriori = apriori_covariances(ta.lin, landmarks, true, dz);
  ta.worst_ratio = 0.0;
  ta.worst_t = 0;
  for (int t = 0; t <= ta.lin.T(); ++t) {
    const double ratio = ta.apriori.a[t] / ta.lin.d_max[t];
    if (ratio > ta.worst_ratio) ta.worst_ratio = ratio, ta.worst_t = t;
  }
}

std::vector<AreaEntry> area_entries(const project::Project& p, const ProjectAnalysis& a) {
  std::vector<AreaEntry> out(p.areas.size());
  for (size_t i = 0; i < p.areas.size(); ++i) {
    out[i].name = p.areas[i].name;
    out[i].scale = entry_scale(p.robot, p.p_min, p.area_d_max(i));
    out[i].Sigma_in = out[i].scale * entry_sd(p.robot).cwiseAbs2().asDiagonal();
  }
  for (const auto& ta : a.trajectories) {
    if (ta.lin.area < 0) continue;
    AreaEntry& e = out[static_cast<size_t>(ta.lin.area)];
    e.scale = ta.lin.entry_scale;  // linearize_project's: from the smallest d_max the lanes meet
    e.Sigma_in = ta.lin.Sigma0;
    (ta.lin.turn ? e.turns : e.lanes) += 1;
    (ta.lin.turn ? e.turns_holding : e.holding) += ta.guarantee_holds() ? 1 : 0;
    e.length += ta.trajectory.length;
    for (double c : ta.apriori.carry) e.carry = std::max(e.carry, c);
  }
  return out;
}

// Everything but the trajectories and landmarks that the desired states and linearizations depend on.
bool same_model(const project::Project& a, const project::Project& b) {
  return a.robot == b.robot && a.sensor == b.sensor && a.p_min == b.p_min && a.d_max == b.d_max &&
         a.regions == b.regions && a.ceiling_height == b.ceiling_height && a.floorplan == b.floorplan;
}

}  // namespace

ProjectAnalysis analyze(const project::Project& p) {
  ProjectAnalysis out;
  std::vector<model::Trajectory> trajectories;
  std::vector<Linearization> lins = linearize_project(p, &trajectories);
  const auto landmarks = p.landmark_positions();
  const auto dz = p.landmark_dz();
  out.trajectories.resize(lins.size());
  tbb::task_arena arena;  // an area has thousands of lanes
  base::parallel_for(arena, size_t{0}, lins.size(), [&](size_t i) {
    TrajectoryAnalysis& ta = out.trajectories[i];
    ta.trajectory = std::move(trajectories[i]);
    ta.lin = std::move(lins[i]);
    if (ta.lin.area < 0) ta.crossings = route_crossings(ta.trajectory, ta.lin.occluders.get());  // lanes keep clear
    run_recursion(ta, landmarks, dz);
  });
  out.areas = area_entries(p, out);
  return out;
}

ProjectAnalysis analyze(const project::Project& p, const project::Project& before, const ProjectAnalysis& previous) {
  // An area's lanes and turns follow from the model and the areas alone (their entry covariance too), after
  // the drawn routes in `previous`.
  if (!same_model(p, before) || p.areas != before.areas || previous.trajectories.size() < before.trajectories.size() ||
      (p.areas.empty() && previous.trajectories.size() != before.trajectories.size()))
    return analyze(p);
  const auto landmarks = p.landmark_positions();
  const auto dz = p.landmark_dz(), dz_before = before.landmark_dz();
  // Landmarks added, removed, moved or raised: those not present, with the same id, position and
  // height, on both sides.
  using Placed = std::pair<Eigen::Vector2d, std::optional<double>>;
  std::map<std::string, Placed> old_by_id, new_by_id;
  for (const auto& l : before.landmarks) old_by_id[l.id] = {l.position(), l.height};
  for (const auto& l : p.landmarks) new_by_id[l.id] = {l.position(), l.height};
  std::vector<Eigen::Vector2d> changed;
  for (const auto& [id, q] : new_by_id)
    if (auto it = old_by_id.find(id); it == old_by_id.end() || it->second != q) changed.push_back(q.first);
  for (const auto& [id, q] : old_by_id)
    if (auto it = new_by_id.find(id); it == new_by_id.end() || it->second != q) changed.push_back(q.first);
  // Where an unchanged landmark now sits in the list (its visible indices are renumbered).
  std::map<std::string, int> new_index;
  for (size_t i = 0; i < p.landmarks.size(); ++i) new_index[p.landmarks[i].id] = static_cast<int>(i);
  std::vector<int> renumber(before.landmarks.size(), -1);
  for (size_t i = 0; i < before.landmarks.size(); ++i)
    renumber[i] = new_index.count(before.landmarks[i].id) ? new_index[before.landmarks[i].id] : -1;

  // With the routes and areas as before, their steps passed the check before.
  const bool same_work = p.trajectories == before.trajectories;
  check_work(p, p.areas.empty() || same_work ? std::vector<LaneRoute>{} : area_lanes(p));
  // A trajectory analysed before: again where a changed landmark is within reach of a step, else renumbered.
  const auto again = [&](TrajectoryAnalysis ta) {
    bool touched = false;
    const double r = std::max(reach(ta.lin, dz), reach(ta.lin, dz_before));
    for (const auto& q : changed)
      for (size_t t = 0; t < ta.lin.x.size() && !touched; ++t)
        touched = (ta.lin.x[t].head<2>() - q).squaredNorm() <= r * r;
    if (touched) {
      run_recursion(ta, landmarks, dz);
    } else {
      for (auto& vis : ta.apriori.visible) {
        for (int& i : vis) i = renumber[i];
        std::sort(vis.begin(), vis.end());
      }
    }
    return ta;
  };
  ProjectAnalysis out;
  const auto occluders = project_occluders(p);  // indexed once for every route analysed anew
  std::vector<char> used(before.trajectories.size(), 0);
  for (size_t i = 0; i < p.trajectories.size(); ++i) {
    const auto& spec = p.trajectories[i];
    int match = -1;
    for (size_t k = 0; k < before.trajectories.size() && match < 0; ++k)
      if (!used[k] && before.trajectories[k] == spec) match = static_cast<int>(k);
    if (match < 0) {
      TrajectoryAnalysis ta;
      ta.trajectory = desired_trajectory(p, i);
      ta.lin = linearize(ta.trajectory, p.robot, p.sensor, p.p_min, p.regions, p.d_max, p.default_dz());
      ta.lin.occluders = occluders;
      ta.crossings = route_crossings(ta.trajectory, occluders.get());
      run_recursion(ta, landmarks, dz);
      out.trajectories.push_back(std::move(ta));
      continue;
    }
    used[match] = 1;
    out.trajectories.push_back(again(previous.trajectories[match]));
  }
  // The lanes and turns, in the order linearize_project gives them.
  out.trajectories.resize(out.trajectories.size() + previous.trajectories.size() - before.trajectories.size());
  tbb::task_arena arena;  // an area has thousands of lanes
  const size_t first = p.trajectories.size(), first_before = before.trajectories.size();
  base::parallel_for(arena, first, out.trajectories.size(),
                     [&](size_t i) { out.trajectories[i] = again(previous.trajectories[first_before + i - first]); });
  out.areas = area_entries(p, out);
  return out;
}

}  // namespace waymark::estimation
