#include "core/placement/placement.hpp"

#include <chrono>
#include <set>

#include "core/base/error.hpp"
#include "core/placement/context.hpp"
#include "core/project/numbering.hpp"

namespace waymark::placement {

std::string_view to_string(Method m) {
  switch (m) {
    case Method::greedy: return "greedy";
    case Method::on_trajectory: return "on-trajectory";
    case Method::on_grid: return "on-grid";
    case Method::random: return "random";
  }
  return "greedy";
}

Method method_from_string(std::string_view name) {
  for (Method m : {Method::greedy, Method::on_trajectory, Method::on_grid, Method::random})
    if (name == to_string(m)) return m;
  throw Error("unknown placement method \"" + std::string(name) + "\" (greedy, on-trajectory, on-grid, random)");
}

namespace {

// New landmarks keep the id of a replaced one within 0.25 m (stable marker codes across re-plans),
// the rest get the next free "L<n>".
std::vector<project::Landmark> name_landmarks(const project::Project& p, std::span<const Eigen::Vector2d> set,
                                              int fixed_count, bool keep_all) {
  std::vector<project::Landmark> out;
  std::set<std::string> used;
  std::vector<const project::Landmark*> old;
  for (const auto& l : p.landmarks) {
    if (l.fixed || keep_all) {
      out.push_back(l);
      used.insert(l.id);
      // A fresh plan is numbered afresh around the installed markers; an extension keeps every number.
    } else {
      old.push_back(&l);
    }
  }
  int next = 1;
  for (size_t i = fixed_count; i < set.size(); ++i) {
    project::Landmark l;
    l.x = set[i].x();
    l.y = set[i].y();
    for (auto& o : old)
      if (o && (o->position() - set[i]).norm() < 0.25 && !used.count(o->id)) {
        l.id = o->id, l.label = o->label, l.height = o->height;  // the code follows the id; the number is new
        o = nullptr;
        break;
      }
    while (l.id.empty()) {
      const std::string id = "L" + std::to_string(next++);
      bool taken = used.count(id) > 0;
      for (const auto* o : old) taken = taken || (o && o->id == id);
      if (!taken) l.id = id;
    }
    used.insert(l.id);
    out.push_back(l);
  }
  project::number_landmarks(out, p.trajectories);
  return out;
}

}  // namespace

Planner::Planner(const project::Project& p, const Options& options)
    : p_(p), options_(options), start_(std::chrono::steady_clock::now()) {
  if (p.trajectories.empty() && p.areas.empty())
    throw Error("/trajectories: placement needs at least one trajectory or area; draw a route first");
  if (!(options_.target_scale > 0.0 && options_.target_scale <= 1.0))
    throw Error("placement: target_scale must be in (0, 1]");
  ctx_ = std::make_unique<Context>(p, options_);
  Context& ctx = *ctx_;
  for (const auto& l : p.landmarks)
    if (l.fixed || options_.extend) set_.push_back(l.position());
  ctx.fixed_count = static_cast<int>(set_.size());

  Result& r = r_;
  r.fixed_count = ctx.fixed_count;
  r.surface_candidates = static_cast<int>(ctx.constraints.surface.size());
  r.surface_layers = ctx.constraints.surface_layers;
  if (!p.mounting_surfaces().empty() && !ctx.constraints.on_surfaces()) {
    Infeasibility f;
    f.message = "the mounting surfaces give no candidate: no route passes within the field of view of a face";
    r.infeasible = f;
    r.trajectories.clear();
    r.landmarks = name_landmarks(p, set_, ctx.fixed_count, options_.extend);
    early_ = true;
    return;
  }
  if (options_.method == Method::greedy) {
    r.infeasible = greedy(ctx, set_);
    // The greedy adds one landmark at a time where the bound is worst; a min_visible of many may need several
    // at once, which the baselines' dense sets give. It should not give up where one of them succeeds.
    if (r.infeasible && p.robot.min_visible > 1) {
      for (const Method m : {Method::on_grid, Method::random}) {
        std::vector<Eigen::Vector2d> tried(set_.begin(), set_.begin() + ctx.fixed_count);
        if (!baseline(ctx, m, tried)) continue;
        r.greedy_gave_up = r.infeasible->message;
        r.fallback = std::string(to_string(m));
        r.infeasible.reset();
        set_ = std::move(tried);
        ctx.reset_all(set_);
        break;
      }
    }
    if (!r.infeasible && options_.redundancy) r.infeasible = make_redundant(ctx, set_);
    r.greedy_count = static_cast<int>(set_.size()) - ctx.fixed_count;
    r.greedy_seconds = seconds();
  } else {
    if (!baseline(ctx, options_.method, set_)) {
      Infeasibility f;
      f.message = std::string(to_string(options_.method)) + " found no valid set within the cap of " +
                  std::to_string(options_.max_landmarks > 0 ? options_.max_landmarks : 300) + " landmarks";
      r.infeasible = f;
    }
    r.greedy_count = static_cast<int>(set_.size()) - ctx.fixed_count;
  }
}

Planner::~Planner() = default;

bool Planner::found() const { return !r_.infeasible; }

std::vector<project::Landmark> Planner::landmarks() const {
  return name_landmarks(p_, set_, ctx_->fixed_count, options_.extend);
}

double Planner::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool Planner::prunes() const { return !early_ && options_.method == Method::greedy && !r_.infeasible && options_.prune; }

void Planner::remove_landmarks() {
  if (removed_) return;
  removed_ = true;
  if (!prunes()) return;
  greedy_set_ = set_;
  placement::remove_landmarks(*ctx_, set_);
  r_.removal_seconds = ctx_->removal_seconds;
}

Result Planner::finish() {
  if (early_) return r_;
  Context& ctx = *ctx_;
  Result& r = r_;
  remove_landmarks();
  if (prunes()) {
    local_search(ctx, set_, greedy_set_);  // ends with the states from scratch
    r.local_search_seconds = ctx.local_search_seconds;
  } else {
    ctx.reset_all(set_);
  }
  r.placed_count = static_cast<int>(set_.size()) - ctx.fixed_count;
  // The states are the set's from scratch: their t_max is what a recursion from scratch gives.
  r.valid = !r.infeasible && (options_.redundancy ? acceptable(ctx, set_) : ctx.first_failing() < 0);
  for (size_t k = 0; k < ctx.trajectories.size(); ++k)
    r.trajectories.push_back({ctx.names[k], ctx.trajectories[k].T(), ctx.trajectories[k].t_max()});
  r.landmarks = landmarks();
  r.seconds = seconds();
  return r;
}

Result place_landmarks(const project::Project& p, const Options& options) { return Planner(p, options).finish(); }

}  // namespace waymark::placement
