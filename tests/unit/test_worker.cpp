// The editor's background worker: revisions never mix, the last one always arrives, cancellation works
// mid-stage, explicit jobs report and cancel. Meant to run under ThreadSanitizer too.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "core/session/editor_jobs.hpp"
#include "core/session/worker.hpp"
#include "core/project/project_file.hpp"

namespace waymark::session {
namespace {

project::Project load(const char* name) {
  return project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/" + name).project;
}

montecarlo::Settings small_run(std::int64_t episodes = 40) {
  montecarlo::Settings s;
  s.episodes = episodes;
  s.batch = 10;
  s.threads = 1;
  return s;
}

// A snapshot whose content says which revision it is: the name, and one or two trajectories by parity,
// so a result mixing two revisions shows up as a count mismatch.
std::shared_ptr<const Snapshot> tagged(const project::Project& base, std::uint64_t revision, std::int64_t episodes) {
  auto s = std::make_shared<Snapshot>();
  s->project = base;
  s->project.name = std::to_string(revision);
  if (revision % 2 == 0) {
    auto copy = base.trajectories.front();
    copy.name += "-copy";
    for (auto& w : copy.waypoints) w.p.x() += 0.3;
    s->project.trajectories.push_back(copy);
  }
  if (!s->project.landmarks.empty()) s->project.landmarks.front().x += 0.001 * static_cast<double>(revision % 100);
  s->montecarlo = small_run(episodes);
  return s;
}

void expect_consistent(const Results& r) {
  ASSERT_TRUE(r.snapshot);
  EXPECT_EQ(r.snapshot->project.name, std::to_string(r.revision));
  const size_t n = r.snapshot->project.trajectories.size();
  if (r.analysis) {
    EXPECT_EQ(r.analysis->trajectories.size(), n);
  }
  if (r.montecarlo) {
    EXPECT_EQ(r.montecarlo->trajectories.size(), n);
  }
}

TEST(Worker, PublishesAnalysisThenMonteCarlo) {
  const auto p = load("t1-figure-eight-range-bearing.json");
  Worker w;
  EXPECT_EQ(w.latest(), nullptr);
  w.submit(tagged(p, 1, 40), 1);
  ASSERT_TRUE(w.wait_for(1, Stage::done, 60.0));
  const auto r = w.latest();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->revision, 1u);
  EXPECT_EQ(r->stage, Stage::done);
  ASSERT_TRUE(r->analysis);
  ASSERT_TRUE(r->montecarlo);
  EXPECT_EQ(r->montecarlo->episodes_done, 40);
  EXPECT_TRUE(r->montecarlo->complete());
  expect_consistent(*r);
}

// Issue 30: after an edit only the routes it touches run their episodes again; the others come from the
// last run's memo, and the result equals a fresh run's.
TEST(Worker, AnEditRerunsOnlyTheRoutesItTouches) {
  auto p = load("warehouse-60x40.json");
  Worker w;
  auto first = std::make_shared<Snapshot>();
  first->project = p;
  first->montecarlo = small_run(60);
  first->montecarlo->threads = 0;
  w.submit(first, 1);
  ASSERT_TRUE(w.wait_for(1, Stage::done, 120.0));
  ASSERT_TRUE(w.latest()->montecarlo);
  EXPECT_EQ(w.latest()->montecarlo->reused_trajectories, 0);

  // Move the marker nearest the first aisle loop's start a little: the perimeter and the other loops keep theirs.
  auto edited = std::make_shared<Snapshot>(*first);
  const Eigen::Vector2d start = edited->project.trajectories.front().waypoints.front().p;
  auto nearest = std::min_element(
      edited->project.landmarks.begin(), edited->project.landmarks.end(), [&](const auto& a, const auto& b) {
        return (Eigen::Vector2d(a.x, a.y) - start).norm() < (Eigen::Vector2d(b.x, b.y) - start).norm();
      });
  nearest->x += 0.05;
  w.submit(edited, 2);
  ASSERT_TRUE(w.wait_for(2, Stage::done, 120.0));
  const auto r = w.latest();
  ASSERT_TRUE(r->montecarlo);
  const int routes = static_cast<int>(p.trajectories.size());
  EXPECT_GE(r->montecarlo->reused_trajectories, 1);
  EXPECT_LT(r->montecarlo->reused_trajectories, routes);
  const auto fresh = montecarlo::validate(edited->project, *edited->montecarlo);
  for (int i = 0; i < routes; ++i) {
    EXPECT_EQ(r->montecarlo->trajectories[i].inside, fresh.trajectories[i].inside) << i;
    EXPECT_EQ(r->montecarlo->trajectories[i].misses, fresh.trajectories[i].misses) << i;
  }
}

// Issue 21: one stray click (a one-point route) never stops the analysis of the others; the broken route
// keeps its place with a placeholder that says why, in the analysis and in the Monte Carlo result.
TEST(Worker, ABrokenRouteNeverStopsTheOthers) {
  const auto p = load("t1-figure-eight-range-bearing.json");
  auto snap = std::make_shared<Snapshot>();
  snap->project = p;
  model::TrajectorySpec stray;
  stray.name = "stray click";
  stray.waypoints = {{{3.0, 3.0}}};
  snap->project.trajectories.insert(snap->project.trajectories.begin(), stray);
  snap->montecarlo = small_run(20);
  Worker w;
  w.submit(snap, 1);
  ASSERT_TRUE(w.wait_for(1, Stage::done, 60.0));
  const auto r = w.latest();
  ASSERT_TRUE(r && r->analysis);
  EXPECT_TRUE(r->analysis_error.empty()) << r->analysis_error;
  ASSERT_EQ(r->broken.size(), 1u);
  EXPECT_EQ(r->broken[0].first, 0);
  EXPECT_NE(r->broken[0].second.find("/trajectories/0: "), std::string::npos) << r->broken[0].second;
  ASSERT_EQ(r->analysis->trajectories.size(), 2u);
  EXPECT_FALSE(r->analysis->trajectories[0].broken.empty());
  EXPECT_FALSE(r->analysis->trajectories[0].guarantee_holds());
  EXPECT_EQ(r->analysis->trajectories[0].first_failure(), -1);
  // The good route is analysed as it is alone.
  const auto alone = estimation::analyze(p);
  EXPECT_EQ(r->analysis->trajectories[1].apriori.t_max, alone.trajectories[0].apriori.t_max);
  ASSERT_TRUE(r->montecarlo);
  ASSERT_EQ(r->montecarlo->trajectories.size(), 2u);
  EXPECT_EQ(r->montecarlo->trajectories[0].episodes, 0);
  EXPECT_EQ(r->montecarlo->trajectories[1].episodes, 20);
}

TEST(Worker, RapidEditsNeverMixAndTheLastArrives) {
  const auto p = load("t1-figure-eight-range-bearing.json");
  Worker w;
  std::atomic<bool> done{false};
  std::atomic<int> seen{0};
  // The UI thread's role: fetch every "frame", never wait, check what it got.
  std::thread ui([&] {
    std::uint64_t last = 0;
    while (!done.load()) {
      if (auto r = w.latest()) {
        EXPECT_GE(r->revision, last);  // never goes back to an older revision
        last = r->revision;
        expect_consistent(*r);
        seen.fetch_add(1);
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  const std::uint64_t n = 400;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t rev = 1; rev <= n; ++rev) {
    w.submit(tagged(p, rev, 200), rev);
    std::this_thread::sleep_for(std::chrono::microseconds(2000));  // a few hundred edits per second
  }
  const double submit_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(n / submit_s, 100.0);
  w.submit(tagged(p, n - 5, 200), n - 5);  // an older revision is ignored
  ASSERT_TRUE(w.wait_for(n, Stage::done, 120.0));
  done = true;
  ui.join();
  const auto r = w.latest();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->revision, n);
  EXPECT_EQ(r->stage, Stage::done);
  ASSERT_TRUE(r->montecarlo);
  EXPECT_EQ(r->montecarlo->episodes_done, 200);
  expect_consistent(*r);
  EXPECT_GT(seen.load(), 0);
}

TEST(Worker, NewRevisionCancelsMonteCarloMidRun) {
  const auto p = load("t1-figure-eight-range-bearing.json");
  Worker w;
  w.submit(tagged(p, 1, 2'000'000), 1);  // far too long to finish
  ASSERT_TRUE(w.wait_for(1, Stage::montecarlo, 60.0));
  // Wait for at least one batch so the cancel lands in the middle of the stage.
  for (int i = 0; i < 2000; ++i) {
    auto r = w.latest();
    if (r && r->montecarlo) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const auto t0 = std::chrono::steady_clock::now();
  w.submit(tagged(p, 2, 20), 2);
  ASSERT_TRUE(w.wait_for(2, Stage::analysing, 30.0));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 5.0) << "the old revision was not cancelled between batches";
  ASSERT_TRUE(w.wait_for(2, Stage::done, 60.0));
  EXPECT_EQ(w.latest()->revision, 2u);
  expect_consistent(*w.latest());
}

TEST(Worker, PlacementJobCancelsAndTheLiveRevisionResumes) {
  auto p = load("t1-figure-eight-range-bearing.json");
  for (auto& l : p.landmarks) l.fixed = false;
  Worker w;
  auto snap = tagged(p, 1, 20);
  w.submit(snap, 1);
  placement::Options o;
  o.threads = 1;
  ASSERT_TRUE(w.start(std::make_shared<session::PlacementJob>(snap, o), 1));
  EXPECT_FALSE(w.start(std::make_shared<session::PlacementJob>(snap, o), 1)) << "one explicit job at a time";
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  w.cancel_job();
  std::shared_ptr<const JobResult> jr;
  for (int i = 0; i < 6000 && !jr; ++i) {
    jr = w.take_job_result();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(jr);
  ASSERT_TRUE(jr->as<session::PlacementJob>()) << "the result is the job that ran";
  EXPECT_TRUE(jr->cancelled || jr->as<session::PlacementJob>()->result().has_value());
  EXPECT_FALSE(w.job_running());
  ASSERT_TRUE(w.wait_for(1, Stage::done, 60.0)) << "the revision cancelled for the job runs again";
  EXPECT_EQ(w.take_job_result(), nullptr) << "handed over once";
}

TEST(Worker, PlacementJobFinishes) {
  auto p = load("t1-figure-eight-range-bearing.json");
  Worker w;
  std::shared_ptr<Snapshot> snap = std::make_shared<Snapshot>();
  snap->project = p;
  snap->run_montecarlo = false;
  placement::Options o;
  o.prune = false;
  ASSERT_TRUE(w.start(std::make_shared<session::PlacementJob>(snap, o), 7));
  std::shared_ptr<const JobResult> jr;
  for (int i = 0; i < 24000 && !jr; ++i) {
    jr = w.take_job_result();
    if (!jr) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(jr);
  EXPECT_EQ(jr->revision, 7u);
  EXPECT_TRUE(jr->error.empty()) << jr->error;
  const auto* job = jr->as<session::PlacementJob>();
  ASSERT_TRUE(job && job->result());
  EXPECT_FALSE(job->result()->landmarks.empty());
  EXPECT_EQ(job->snapshot(), snap) << "it keeps what it started from, to rebase onto later edits";
  EXPECT_FALSE(jr->as<session::FormationOptimizeJob>());
}

TEST(Worker, FormationSteadyStateAndEkfCheck) {
  const auto p = load("formation-n3.json");
  Worker w;
  auto snap = std::make_shared<Snapshot>();
  snap->project = p;
  w.submit(snap, 1);
  ASSERT_TRUE(w.wait_for(1, Stage::done, 60.0));
  const auto r = w.latest();
  ASSERT_TRUE(r->has_formation);
  ASSERT_TRUE(r->formation) << r->formation_error;
  EXPECT_GT(r->formation->trace, 0.0);
  ASSERT_TRUE(r->ekf);
  EXPECT_FALSE(r->ekf->trace_P.empty());
}

TEST(Worker, BadProjectReportsInsteadOfThrowing) {
  auto p = load("t1-figure-eight-range-bearing.json");
  p.trajectories.front().waypoints.resize(1);  // fewer than two waypoints
  Worker w;
  auto snap = std::make_shared<Snapshot>();
  snap->project = p;
  w.submit(snap, 3);
  ASSERT_TRUE(w.wait_for(3, Stage::done, 30.0));
  const auto r = w.latest();
  EXPECT_EQ(r->stage, Stage::failed);
  EXPECT_FALSE(r->analysis_error.empty());
}

}  // namespace
}  // namespace waymark::session
