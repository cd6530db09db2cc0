#include "core/session/live_session.hpp"

namespace waymark::session {

montecarlo::Settings live_episodes(const project::Project& p, long long episodes) {
  return project::episode_settings(
      p.montecarlo, episodes > 0 ? project::EpisodeChoice::fixed(episodes) : project::EpisodeChoice{},
      project::EpisodeChoice::automatic());
}

LiveSession::LiveSession() : worker_(std::make_unique<Worker>()) {}
LiveSession::~LiveSession() = default;

void LiveSession::run_more(std::int64_t episodes, std::uint64_t revision) {
  more_episodes_ = episodes;
  more_revision_ = revision;
  more_pending_ = true;
}

std::vector<LiveEvent> LiveSession::sync(const project::Project& p, std::uint64_t revision, const LiveSettings& ls) {
  const bool more = more_pending_ && more_revision_ == revision;
  if (revision != submitted_ || more) {
    auto snap = std::make_shared<Snapshot>();
    snap->project = p;
    montecarlo::Settings mc = live_episodes(p, ls.montecarlo_episodes);
    // While the user looks, an automatic run goes on until every route is decided, not only the verdict.
    mc.every_route = true;
    if (runs_more(revision)) {
      // A fixed count, of which the batches already run come from the memo.
      mc.episodes = more_episodes_, mc.until_decided = false;
      if (mc.batch <= 0) mc.batch = montecarlo::auto_batch;
    }
    mc.threads = ls.montecarlo_threads;
    snap->montecarlo = mc;
    snap->run_montecarlo = ls.montecarlo_episodes != 0 || more;
    snap->montecarlo_delay = more ? 0.0 : ls.montecarlo_delay;
    worker_->submit(std::move(snap), revision, more);
    submitted_ = revision;
    more_pending_ = false;
  }
  if (auto r = worker_->latest(); r != results_) {
    results_ = r;
    if (r && r->revision != history_revision_) {
      history_.clear();
      history_revision_ = r->revision;
    }
    if (r && r->montecarlo && (history_.empty() || history_.back().episodes < r->montecarlo->episodes_done))
      history_.push_back({static_cast<double>(r->montecarlo->episodes_done), r->montecarlo->p_mc,
                          r->montecarlo->interval.lo, r->montecarlo->interval.hi});
  }
  // Auto-place shows its landmarks as they are added (the worker's progress carries the set so far).
  if (worker_->job_running()) {
    auto st = worker_->status();
    provisional_ = std::move(st.provisional);
  } else {
    provisional_.clear();
  }
  std::vector<LiveEvent> events;
  if (auto job = worker_->take_job_result()) {
    using K = LiveEvent::Kind;
    events.push_back({job->cancelled ? K::cancelled : job->error.empty() ? K::finished : K::failed, job, job->error});
  }
  return events;
}

}  // namespace waymark::session
