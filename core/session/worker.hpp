#pragma once
// The editor's background worker (ARCHITECTURE.md, MuJoCo lesson, simplified): one thread receives
// immutable snapshots tagged with a revision and publishes immutable results tagged with the same
// revision. A newer revision cancels the older job between batches. The UI fetches the latest result
// with a call that only copies a shared_ptr under a short-held mutex: it never waits on the work.
//
// Live stages per revision: the a-priori analysis (published at once), the formation's steady state
// (003) and its EKF check, then the Monte Carlo batches (000 V-B) streamed as they come.
// Explicit jobs (auto-place, formation optimize) run on the same thread with progress and cancel;
// while one runs, newer snapshots wait (the newest only) and run when it ends.
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/base/cancel.hpp"
#include "core/estimation/analysis.hpp"
#include "core/formation/ekf_check.hpp"
#include "core/formation/optimizer.hpp"
#include "core/formation/steady_state.hpp"
#include "core/session/job.hpp"
#include "core/montecarlo/montecarlo.hpp"
#include "core/placement/placement.hpp"
#include "core/project/project.hpp"

namespace waymark::session {

// What the worker computes from: a copy of the project and the run's switches.
struct Snapshot {
  project::Project project;
  bool run_montecarlo = true;
  std::optional<montecarlo::Settings> montecarlo;  // empty: the project's "montecarlo" section
  bool run_ekf_check = true;                       // formations: trace(P_k) against trace(P_inf)
  // Seconds the Monte Carlo waits after the analysis is published for a newer revision to come instead:
  // while a marker is dragged it leaves the cores to the analysis and the canvas (the editor).
  double montecarlo_delay = 0.0;
};

enum class Stage { queued, analysing, formation, montecarlo, done, failed, cancelled };
std::string_view to_string(Stage s);

// Everything known about one revision. Never mixes revisions: every field was computed from `snapshot`.
struct Results {
  std::uint64_t revision = 0;
  std::shared_ptr<const Snapshot> snapshot;
  Stage stage = Stage::queued;
  std::shared_ptr<const estimation::ProjectAnalysis> analysis;  // null until analysed or on error
  std::string analysis_error;
  // Routes that cannot be analysed (index, why): the others are analysed without them, and their entries in
  // `analysis` and `montecarlo` are placeholders that say so (TrajectoryAnalysis::broken).
  std::vector<std::pair<int, std::string>> broken;
  bool has_formation = false;  // the project holds a formation section
  std::shared_ptr<const formation::SteadyState> formation;
  std::shared_ptr<const formation::Team> team;  // the team the steady state holds for
  std::string formation_error;
  std::shared_ptr<const formation::EkfCheck> ekf;
  std::shared_ptr<const montecarlo::Result> montecarlo;  // cumulative so far; null before the first batch
  std::string montecarlo_error;
  double analysis_seconds = 0.0;
};

// An explicit job's outcome; revision: the snapshot it started from (the UI applies it as one command).
struct JobResult {
  std::uint64_t revision = 0;
  bool cancelled = false;
  std::string error;
  std::shared_ptr<const Job> job;  // the job, its own result in it
  // The job as one of the types a front end knows (null when it is another).
  template <class J>
  const J* as() const {
    return dynamic_cast<const J*>(job.get());
  }
};

// What the worker is doing, for the status bar.
struct Status {
  bool busy = false;
  std::uint64_t revision = 0;  // the revision being computed (live stages)
  Stage stage = Stage::queued;
  std::string job;                           // the explicit job running (its name), if any
  base::Progress progress;                   // of the explicit job, or of the Monte Carlo run
  std::vector<Eigen::Vector2d> provisional;  // auto-place: the landmark set so far, shown as it grows
};

class Worker {
 public:
  Worker();
  ~Worker();  // cancels and joins
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // A new revision to compute; an older one still running is cancelled at its next check.
  // Revisions must increase; an older or equal one is ignored, except with `again`: the same revision with
  // other settings ("Run more" episodes), whose Monte Carlo takes the batches already run from the memo.
  void submit(std::shared_ptr<const Snapshot> snapshot, std::uint64_t revision, bool again = false);

  // The newest published result (null before the first). Non-blocking in practice: one pointer copy.
  std::shared_ptr<const Results> latest() const;
  Status status() const;

  // An explicit job (job.hpp) for `revision`: false when one is already running or queued. The live revision
  // waits and runs again after it.
  bool start(std::shared_ptr<Job> job, std::uint64_t revision);
  void cancel_job();
  bool job_running() const;
  // Hands over a finished job's result once (null when none is waiting).
  std::shared_ptr<const JobResult> take_job_result();

  // For tests and the screenshot: blocks until revision `r` reached `at_least` (or a later revision was
  // published) or the timeout passed. The UI thread never calls this.
  bool wait_for(std::uint64_t r, Stage at_least, double timeout_s) const;

 private:
  struct PendingJob {
    std::shared_ptr<Job> job;
    std::uint64_t revision = 0;
  };
  void loop();
  void compute(const std::shared_ptr<const Snapshot>& snap, std::uint64_t revision);
  // compute's stages, each publishing what it adds (worker.cpp says what each does).
  project::Project analyse(const std::shared_ptr<const Snapshot>& snap, Results& r);
  bool check_ekf(std::shared_ptr<Results>& r, const formation::FormationSection& section, bool then_montecarlo);
  bool newer_comes_first(double delay);
  void run_montecarlo(const Snapshot& snap, const project::Project& sound, std::shared_ptr<Results> r);
  void run_job(PendingJob& job);
  void publish(std::shared_ptr<const Results> r);

  mutable std::mutex mutex_;                   // guards everything below; held only to swap pointers and flags
  mutable std::condition_variable wake_;       // the worker sleeps on it
  mutable std::condition_variable published_;  // wait_for sleeps on it
  std::shared_ptr<const Snapshot> pending_;
  std::uint64_t pending_revision_ = 0;
  std::uint64_t last_submitted_ = 0;
  std::unique_ptr<PendingJob> job_;
  bool job_active_ = false;
  std::shared_ptr<const Results> latest_;
  std::shared_ptr<const JobResult> job_result_;
  Status status_;
  bool stop_ = false;

  // The last analysis and the snapshot it came from, touched by the worker thread alone: an edit
  // recomputes only what it changes.
  std::shared_ptr<const Snapshot> analysed_;
  std::shared_ptr<const estimation::ProjectAnalysis> analysis_;
  // The last Monte Carlo run's memo: after an edit, only the routes whose inputs changed run their episodes.
  std::shared_ptr<const montecarlo::RunMemo> montecarlo_memo_;

  base::CancelToken live_cancel_;  // cancels the live stages of the current revision
  base::CancelToken job_cancel_;   // cancels the explicit job
  std::thread thread_;             // last: starts after every member is ready
};

}  // namespace waymark::session
