// Issue 48 point 2: the editor's live session without a window (session::LiveSession): what it sends the worker,
// the results and p_MC history it takes back, Run more, and the events of finished jobs.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/session/editor_jobs.hpp"
#include "core/session/live_session.hpp"
#include "core/project/project_file.hpp"

using namespace waymark;

namespace {

project::Project live_t1() {
  return project::load_project(std::string(WAYMARK_SOURCE_DIR) + "/projects/t1-figure-eight-range-bearing.json")
      .project;
}

// Syncs once a "frame" until `done` says so (or a minute passed); returns the events seen on the way.
template <class Done>
std::vector<session::LiveEvent> sync_until(session::LiveSession& live, const project::Project& p, std::uint64_t revision,
                                        const session::LiveSettings& ls, Done done) {
  std::vector<session::LiveEvent> seen;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < end) {
    for (auto& e : live.sync(p, revision, ls)) seen.push_back(std::move(e));
    if (done()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return seen;
}

}  // namespace

TEST(LiveSession, ARevisionIsAnalysedThenValidatedAndItsHistoryKept) {
  session::LiveSession live;
  const auto p = live_t1();
  const session::LiveSettings ls{200, 2, 0.0};
  sync_until(live, p, 1, ls, [&] { return live.current(1) && live.results()->stage == session::Stage::done; });
  ASSERT_TRUE(live.current(1));
  ASSERT_TRUE(live.results()->analysis);
  ASSERT_TRUE(live.results()->montecarlo);
  EXPECT_EQ(live.results()->montecarlo->episodes_done, 200);
  ASSERT_FALSE(live.mc_history().empty());
  EXPECT_EQ(live.mc_history().back().episodes, 200.0);
  EXPECT_EQ(live.mc_history().back().p, live.results()->montecarlo->p_mc);
  // The same revision again is not sent again: the results stay the ones published.
  const auto before = live.results();
  live.sync(p, 1, ls);
  EXPECT_EQ(live.results(), before);
  EXPECT_FALSE(live.runs_more(1));
}

TEST(LiveSession, RunMoreAddsEpisodesToTheSameRevision) {
  session::LiveSession live;
  const auto p = live_t1();
  const session::LiveSettings ls{250, 2, 0.0};
  sync_until(live, p, 1, ls, [&] { return live.current(1) && live.results()->stage == session::Stage::done; });
  ASSERT_TRUE(live.current(1) && live.results()->montecarlo);
  live.run_more(750, 1);
  EXPECT_TRUE(live.runs_more(1));
  EXPECT_FALSE(live.runs_more(2)) << "Run more belongs to the revision it was asked for";
  sync_until(live, p, 1, ls, [&] {
    return live.results()->montecarlo && live.results()->montecarlo->episodes_done == 750 &&
           live.results()->stage == session::Stage::done;
  });
  EXPECT_EQ(live.results()->montecarlo->episodes_done, 750);
  EXPECT_GE(live.mc_history().size(), 2u) << "the history of the revision goes on, it is not restarted";
  EXPECT_EQ(live.mc_history().back().episodes, 750.0);
  // A new revision starts a new history.
  sync_until(live, p, 2, ls, [&] { return live.current(2) && live.results()->stage == session::Stage::done; });
  ASSERT_TRUE(live.current(2));
  ASSERT_FALSE(live.mc_history().empty());
  for (const auto& point : live.mc_history()) EXPECT_LE(point.episodes, 250.0) << "revision 1's points are gone";
}

TEST(LiveSession, NoMonteCarloWhenTheSettingsSayNone) {
  session::LiveSession live;
  const auto p = live_t1();
  sync_until(live, p, 1, {0, 2, 0.0}, [&] { return live.current(1) && live.results()->stage == session::Stage::done; });
  ASSERT_TRUE(live.current(1));
  EXPECT_TRUE(live.results()->analysis);
  EXPECT_FALSE(live.results()->montecarlo);
  EXPECT_TRUE(live.mc_history().empty());
}

TEST(LiveSession, AFinishedPlacementIsOneEventAndItsProvisionalSetGoes) {
  session::LiveSession live;
  auto p = live_t1();
  p.landmarks.clear();
  const session::LiveSettings ls{0, 2, 0.0};
  live.sync(p, 1, ls);
  auto snap = std::make_shared<session::Snapshot>();
  snap->project = p;
  placement::Options o;
  o.threads = 2;
  ASSERT_TRUE(live.worker().start(std::make_shared<session::PlacementJob>(snap, o), 1));
  const auto events = sync_until(live, p, 1, ls, [&] { return !live.worker().job_running(); });
  // The job's result may come with the sync after the one that saw it stop.
  auto more = live.sync(p, 1, ls);
  std::vector<session::LiveEvent> all = events;
  all.insert(all.end(), more.begin(), more.end());
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].kind, session::LiveEvent::Kind::finished);
  const auto* placed = all[0].job->as<session::PlacementJob>();
  ASSERT_TRUE(placed && placed->result());
  EXPECT_TRUE(placed->result()->valid);
  EXPECT_EQ(all[0].job->revision, 1u);
  EXPECT_TRUE(live.provisional().empty());
  EXPECT_TRUE(live.sync(p, 1, ls).empty()) << "a job's result is handed over once";
}
