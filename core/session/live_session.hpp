#pragma once
// The editor's live session, free of any window: the worker, the revision last sent to it, its newest results,
// the p_MC history of the shown revision, "Run more", and what finished jobs hand back. The UI thread calls
// sync() once a frame with the document; everything slow runs in the worker. Unit-tested without a window.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/session/worker.hpp"

namespace waymark::session {

// p_MC after each batch of the shown revision (the plot of p_MC over episodes).
struct McPoint {
  double episodes = 0, p = 0, lo = 0, hi = 1;
};

// What a sync() found, for the front end to act on: a job that ended (its result: job->as<PlacementJob>(), ...).
struct LiveEvent {
  enum class Kind { finished, cancelled, failed };
  Kind kind = Kind::failed;
  std::shared_ptr<const JobResult> job;
  std::string message;  // failed: the job's error
};

// How the live check runs: the episodes a front end asks for (-1: the project's choice, else automatic until
// decided; 0: no Monte Carlo; N: always N), and the Monte Carlo's threads.
struct LiveSettings {
  long long montecarlo_episodes = -1;
  int montecarlo_threads = 0;
  // Seconds the Monte Carlo waits for a newer revision after the analysis (a drag's next step comes sooner).
  double montecarlo_delay = 0.3;
};

// The live check's episode rule (project::episode_settings): `episodes` above 0 is a count, else the project's, else
// an automatic run. The editor's repair validates by it too.
montecarlo::Settings live_episodes(const project::Project& p, long long episodes);

class LiveSession {
 public:
  LiveSession();
  ~LiveSession();

  // Sends the document to the worker when its revision changed or "Run more" asked, takes the newest results
  // (and the p_MC history with them), and hands over a finished job.
  std::vector<LiveEvent> sync(const project::Project& p, std::uint64_t revision, const LiveSettings& settings);

  // "Run more": `episodes` per route for `revision`, its batches so far taken from the memo.
  void run_more(std::int64_t episodes, std::uint64_t revision);
  // Whether "Run more" asked for episodes of `revision`, and how many.
  bool runs_more(std::uint64_t revision) const { return more_episodes_ > 0 && more_revision_ == revision; }
  std::int64_t more_episodes() const { return more_episodes_; }

  // Cancels and joins the worker (before what it reads goes); nothing may be called after it.
  void stop() { worker_.reset(); }

  Worker& worker() { return *worker_; }
  const Worker& worker() const { return *worker_; }
  // The newest published results (may be older than the document; null before the first).
  const std::shared_ptr<const Results>& results() const { return results_; }
  // Whether the newest results are of `revision`.
  bool current(std::uint64_t revision) const { return results_ && results_->revision == revision; }
  const std::vector<McPoint>& mc_history() const { return history_; }
  // Another project opened: the history of the one before goes at once, not with its next results.
  void clear_history() { history_.clear(); }
  // The running placement's landmark set so far (empty when none runs).
  const std::vector<Eigen::Vector2d>& provisional() const { return provisional_; }

 private:
  std::unique_ptr<Worker> worker_;
  std::shared_ptr<const Results> results_;
  std::uint64_t submitted_ = 0;  // the revision last sent to the worker
  std::vector<McPoint> history_;
  std::uint64_t history_revision_ = 0;
  std::int64_t more_episodes_ = 0;
  std::uint64_t more_revision_ = 0;
  bool more_pending_ = false;  // the Run-more request still has to go to the worker
  std::vector<Eigen::Vector2d> provisional_;
};

}  // namespace waymark::session
