#include "core/session/editor_jobs.hpp"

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

void FormationOptimizeJob::run(const JobContext& context) {
  result_ = formation::optimize_formation(team_, options_, context.progress, context.cancel);
}

}  // namespace waymark::session
