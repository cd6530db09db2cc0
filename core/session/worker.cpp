#include "core/session/worker.hpp"

#include <chrono>

#include "core/formation/formation_json.hpp"
#include "core/project/montecarlo_section.hpp"

namespace waymark::session {

std::string_view to_string(Stage s) {
  switch (s) {
    case Stage::queued: return "queued";
    case Stage::analysing: return "analysing";
    case Stage::formation: return "formation";
    case Stage::montecarlo: return "Monte Carlo";
    case Stage::done: return "done";
    case Stage::failed: return "failed";
    case Stage::cancelled: return "cancelled";
  }
  return "?";
}

namespace {

// Order of the stages one revision passes through; failed and done both end it.
int rank(Stage s) {
  switch (s) {
    case Stage::queued: return 0;
    case Stage::analysing: return 1;
    case Stage::formation: return 2;
    case Stage::montecarlo: return 3;
    case Stage::done:
    case Stage::failed:
    case Stage::cancelled: return 4;
  }
  return 0;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Worker::Worker() : thread_([this] { loop(); }) {}

Worker::~Worker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    live_cancel_.cancel();
    job_cancel_.cancel();
  }
  wake_.notify_all();
  thread_.join();
}

void Worker::submit(std::shared_ptr<const Snapshot> snapshot, std::uint64_t revision, bool again) {
  {
    std::lock_guard lock(mutex_);
    if (revision < last_submitted_ || (revision == last_submitted_ && !again)) return;
    last_submitted_ = revision;
    pending_ = std::move(snapshot);
    pending_revision_ = revision;
    live_cancel_.cancel();  // the running revision stops at its next batch boundary
  }
  wake_.notify_all();
}

std::shared_ptr<const Results> Worker::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

Status Worker::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

bool Worker::start(std::shared_ptr<Job> job, std::uint64_t revision) {
  {
    std::lock_guard lock(mutex_);
    if (job_ || job_active_) return false;
    job_ = std::make_unique<PendingJob>(PendingJob{std::move(job), revision});
    job_cancel_.reset();
    live_cancel_.cancel();  // the job goes first; the live revision is re-run after it
  }
  wake_.notify_all();
  return true;
}

void Worker::cancel_job() { job_cancel_.cancel(); }

bool Worker::job_running() const {
  std::lock_guard lock(mutex_);
  return job_ != nullptr || job_active_;
}

std::shared_ptr<const JobResult> Worker::take_job_result() {
  std::lock_guard lock(mutex_);
  return std::exchange(job_result_, nullptr);
}

bool Worker::wait_for(std::uint64_t r, Stage at_least, double timeout_s) const {
  std::unique_lock lock(mutex_);
  return published_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    return latest_ && (latest_->revision > r || (latest_->revision == r && rank(latest_->stage) >= rank(at_least)));
  });
}

void Worker::publish(std::shared_ptr<const Results> r) {
  {
    std::lock_guard lock(mutex_);
    latest_ = std::move(r);
    status_.stage = latest_->stage;
  }
  published_.notify_all();
}

void Worker::loop() {
  for (;;) {
    std::unique_ptr<PendingJob> job;
    std::shared_ptr<const Snapshot> snap;
    std::uint64_t revision = 0;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || job_ || pending_; });
      if (stop_) return;
      if (job_) {
        job = std::move(job_);
        job_active_ = true;
      } else {
        snap = std::exchange(pending_, nullptr);
        revision = pending_revision_;
        live_cancel_.reset();  // under the lock: a submit after this point cancels this revision
      }
      status_ = Status{};
      status_.busy = true;
      status_.revision = job ? 0 : revision;
      status_.stage = Stage::analysing;
      status_.job = job ? std::string(job->job->name()) : std::string();
    }
    if (job) {
      run_job(*job);
    } else {
      compute(snap, revision);
      std::lock_guard lock(mutex_);
      // Cancelled for an explicit job with nothing newer waiting: run this revision again afterwards.
      if (live_cancel_.cancelled() && !pending_ && !stop_) {
        pending_ = snap;
        pending_revision_ = revision;
      }
    }
    std::lock_guard lock(mutex_);
    status_.busy = false;
    status_.job.clear();
  }
}

namespace {

// The routes whose desired trajectory cannot be generated, each with why ("/trajectories/N: ...").
std::vector<std::pair<int, std::string>> broken_routes(const project::Project& p) {
  std::vector<std::pair<int, std::string>> out;
  for (size_t i = 0; i < p.trajectories.size(); ++i) {
    try {
      (void)model::generate_trajectory(p.trajectories[i], p.robot);
    } catch (const std::exception& e) {
      out.emplace_back(static_cast<int>(i), "/trajectories/" + std::to_string(i) + ": " + e.what());
    }
  }
  return out;
}

project::Project without_broken(const project::Project& p, const std::vector<std::pair<int, std::string>>& broken) {
  project::Project q = p;
  for (auto it = broken.rbegin(); it != broken.rend(); ++it) q.trajectories.erase(q.trajectories.begin() + it->first);
  return q;
}

// Placeholders at the broken routes' places, so that results are indexed as the project's routes are.
estimation::ProjectAnalysis with_placeholders(estimation::ProjectAnalysis a,
                                              const std::vector<std::pair<int, std::string>>& broken) {
  for (const auto& [i, why] : broken) {
    estimation::TrajectoryAnalysis ta;
    ta.broken = why;
    a.trajectories.insert(a.trajectories.begin() + i, std::move(ta));
  }
  return a;
}

montecarlo::Result with_placeholders(montecarlo::Result r, const std::vector<std::pair<int, std::string>>& broken) {
  for (const auto& [i, why] : broken) {
    if (i > static_cast<int>(r.trajectories.size())) break;
    montecarlo::TrajectoryResult t;
    t.name = why;
    r.trajectories.insert(r.trajectories.begin() + i, std::move(t));
  }
  return r;
}

// Stage 2 of compute: the formation's steady state (003 eq. 21), cheap enough to go with the analysis.
formation::FormationSection steady_formation(const project::Project& p, Results& r) {
  formation::FormationSection section;
  if (!p.formation) return section;
  try {
    section = *p.formation;
    formation::validate_section(section, p.name.empty() ? "project" : p.name);
    r.team = std::make_shared<const formation::Team>(section.team);
    r.formation = std::make_shared<const formation::SteadyState>(formation::steady_state(section.team));
  } catch (const std::exception& e) {
    r.formation_error = e.what();
  }
  return section;
}

}  // namespace

void Worker::compute(const std::shared_ptr<const Snapshot>& snap, std::uint64_t revision) {
  const auto t0 = std::chrono::steady_clock::now();
  const project::Project& p = snap->project;
  auto r = std::make_shared<Results>();
  r->revision = revision;
  r->snapshot = snap;
  r->has_formation = p.formation.has_value();

  const project::Project sound = analyse(snap, *r);
  r->analysis_seconds = seconds_since(t0);
  if (live_cancel_.cancelled()) return;  // a newer revision is waiting: this one would only flash

  const formation::FormationSection section = steady_formation(p, *r);
  // The live Monte Carlo runs the drawn routes; an area's truth is its missions (waymark validate).
  const bool mc = snap->run_montecarlo && r->analysis && r->analysis_error.empty() && !p.trajectories.empty();
  r->stage = !r->analysis_error.empty() && !r->formation ? Stage::failed
             : r->formation                              ? Stage::formation
             : mc                                        ? Stage::montecarlo
                                                         : Stage::done;
  if (r->stage == Stage::formation && !(snap->run_ekf_check) && !mc) r->stage = Stage::done;
  publish(r);

  if (r->formation && snap->run_ekf_check && !check_ekf(r, section, mc)) return;
  if (!mc || newer_comes_first(snap->montecarlo_delay)) return;
  run_montecarlo(*snap, sound, r);
}

// Stage 1: the a-priori analysis, published at once so the ellipses redraw within a frame or two. Returns the
// project without its broken routes where some had to be left out (else an empty one).
project::Project Worker::analyse(const std::shared_ptr<const Snapshot>& snap, Results& r) {
  const project::Project& p = snap->project;
  project::Project sound;
  try {
    if (!p.trajectories.empty() || !p.areas.empty()) {
      r.analysis = std::make_shared<const estimation::ProjectAnalysis>(
          analysed_ && analysis_ ? estimation::analyze(p, analysed_->project, *analysis_) : estimation::analyze(p));
      analysed_ = snap;
      analysis_ = r.analysis;
    }
  } catch (const std::exception& e) {
    // One stray click (a one-point route) must not stop the analysis of every other route.
    r.broken = broken_routes(p);
    if (r.broken.empty() || r.broken.size() == p.trajectories.size()) {
      r.analysis_error = e.what();
    } else {
      try {
        sound = without_broken(p, r.broken);
        r.analysis = std::make_shared<const estimation::ProjectAnalysis>(
            with_placeholders(estimation::analyze(sound), r.broken));
      } catch (const std::exception& again) {
        r.analysis_error = again.what();
      }
    }
  }
  return sound;
}

// Stage 3: the EKF check of the formation (003 Fig. 2). False: cancelled by a newer revision.
bool Worker::check_ekf(std::shared_ptr<Results>& r, const formation::FormationSection& section, bool then_montecarlo) {
  auto next = std::make_shared<Results>(*r);
  try {
    next->ekf =
        std::make_shared<const formation::EkfCheck>(formation::ekf_check(section.team, section.ekf, &live_cancel_));
  } catch (const base::Cancelled&) {
    return false;
  } catch (const std::exception& e) {
    next->formation_error = e.what();
  }
  next->stage = then_montecarlo ? Stage::montecarlo : Stage::done;
  r = next;
  publish(r);
  return true;
}

// Whether something newer (a revision, a job, a stop) comes within `delay` seconds: then the Monte Carlo waits.
bool Worker::newer_comes_first(double delay) {
  if (delay <= 0.0) return false;
  std::unique_lock lock(mutex_);
  return wake_.wait_for(lock, std::chrono::duration<double>(delay),
                        [&] { return stop_ || job_ || pending_ || live_cancel_.cancelled(); });
}

// Stage 4: Monte Carlo batches (000 V-B), each published as a new immutable result of this revision.
void Worker::run_montecarlo(const Snapshot& snap, const project::Project& sound, std::shared_ptr<Results> r) {
  const project::Project& p = snap.project;
  try {
    const montecarlo::Settings settings = snap.montecarlo ? *snap.montecarlo : p.montecarlo_settings();
    // From the analysis just published: its linearizations are the Monte Carlo's (no second pass).
    auto task =
        r->analysis ? montecarlo::make_task(p, *r->analysis) : montecarlo::make_task(r->broken.empty() ? p : sound);
    auto on_batch = [&](const montecarlo::Result& batch) {
      montecarlo_memo_ = batch.memo;
      auto next = std::make_shared<Results>(*r);
      next->montecarlo = std::make_shared<const montecarlo::Result>(with_placeholders(batch, r->broken));
      next->stage = batch.complete() ? Stage::done : Stage::montecarlo;
      r = next;
      publish(r);
      std::lock_guard lock(mutex_);
      status_.progress.stage = "Monte Carlo";
      // An automatic run stops when its verdict is decided: its cap is no measure of how far it has come.
      status_.progress.fraction = settings.until_decided || batch.episodes_total <= 0
                                      ? -1.0
                                      : double(batch.episodes_done) / double(batch.episodes_total);
      status_.progress.detail =
          std::to_string(batch.episodes_done) +
          (settings.until_decided ? " episodes, until decided (at most " + std::to_string(batch.episodes_total) + ")"
                                  : " / " + std::to_string(batch.episodes_total) + " episodes");
    };
    const auto final_result = montecarlo::run(task, settings, on_batch, &live_cancel_, montecarlo_memo_);
    montecarlo_memo_ = final_result.memo;
    if (!r->montecarlo || r->montecarlo->episodes_done != final_result.episodes_done || r->stage != Stage::done) {
      auto next = std::make_shared<Results>(*r);
      next->montecarlo = std::make_shared<const montecarlo::Result>(with_placeholders(final_result, r->broken));
      next->stage = Stage::done;
      publish(next);
    }
  } catch (const base::Cancelled&) {
    return;
  } catch (const std::exception& e) {
    auto next = std::make_shared<Results>(*r);
    next->montecarlo_error = e.what();
    next->stage = Stage::done;
    publish(next);
  }
}

void Worker::run_job(PendingJob& pending) {
  auto result = std::make_shared<JobResult>();
  result->revision = pending.revision;
  const std::string name(pending.job->name());
  JobContext context;
  context.progress = [this, name](const base::Progress& pr) {
    std::lock_guard lock(mutex_);
    status_.busy = true;
    status_.job = name;
    status_.progress = pr;
  };
  context.provisional = [this](std::vector<Eigen::Vector2d> set) {
    std::lock_guard lock(mutex_);
    status_.provisional = std::move(set);
  };
  context.cancel = &job_cancel_;
  try {
    pending.job->run(context);
  } catch (const base::Cancelled&) {
    result->cancelled = true;
  } catch (const std::exception& e) {
    result->error = e.what();
  }
  result->job = std::move(pending.job);
  std::lock_guard lock(mutex_);
  job_result_ = std::move(result);
  job_active_ = false;
}

}  // namespace waymark::session
