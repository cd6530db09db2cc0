#include "core/session/editor_jobs.hpp"

#include <algorithm>

#include "core/jobs/place.hpp"

namespace waymark::session {

void PlacementJob::run(const JobContext& context) {
  placement::Options o = options_;
  o.progress = [&context](const placement::Growth& g) {
    if (context.progress) context.progress(g);
    if (context.provisional) context.provisional(g.positions);
  };
  o.cancel = context.cancel;
  result_ = jobs::place(snapshot_->project, {o, std::nullopt, o.seed}).result;
}

void RepairJob::run(const JobContext& context) {
  jobs::RepairOptions o = options_;
  o.cancel = context.cancel;
  o.placement.cancel = context.cancel;
  o.placement.progress = [&context](const placement::Growth& g) {
    if (context.progress) context.progress(g);
    if (context.provisional) context.provisional(g.positions);
  };
  o.on_round = [&context, rounds = o.max_rounds](const jobs::RepairRound& r) {
    if (context.progress)
      context.progress({"repair", std::min(1.0, (r.round + 1.0) / std::max(rounds, 1)), jobs::repair_round_text(r)});
  };
  result_ = jobs::validate_and_repair(snapshot_->project, o);
}

void FormationOptimizeJob::run(const JobContext& context) {
  result_ = formation::optimize_formation(team_, options_, context.progress, context.cancel);
}

}  // namespace waymark::session
