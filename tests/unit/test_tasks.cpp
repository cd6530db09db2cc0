// The task runner (core/session/tasks.hpp) and the picture cache built on it: typed results, errors, progress,
// cancel, and no thread left behind.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "core/base/error.hpp"
#include "core/session/picture_cache.hpp"
#include "core/session/tasks.hpp"
#include "support/examples.hpp"

namespace waymark {
namespace {

template <class T>
void wait_done(const session::Task<T>& t) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!t.done() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(t.done());
}

TEST(Tasks, AResultAndItsProgressComeBackTyped) {
  session::TaskRunner runner;
  auto t = runner.run<int>("sum", [](const base::CancelToken&, const base::ProgressFn& progress) {
    int sum = 0;
    for (int i = 1; i <= 100; ++i) sum += i;
    progress({"summing", 1.0, "100 of 100"});
    return sum;
  });
  EXPECT_EQ(t.name(), "sum");
  wait_done(t);
  EXPECT_EQ(t.progress().stage, "summing");
  EXPECT_DOUBLE_EQ(t.progress().fraction, 1.0);
  EXPECT_EQ(t.take(), 5050);
  EXPECT_FALSE(t) << "taken once: the handle is empty";
}

TEST(Tasks, AnErrorIsRethrownWhereTheResultIsTaken) {
  session::TaskRunner runner;
  auto t = runner.run<int>("fails", [](const base::CancelToken&, const base::ProgressFn&) -> int {
    throw Error("plan.dxf: cannot read the floor plan");
  });
  wait_done(t);
  try {
    t.take();
    FAIL() << "the error must come back";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "plan.dxf: cannot read the floor plan");
  }
}

TEST(Tasks, CancelStopsAPollingTaskAndSaysSo) {
  session::TaskRunner runner;
  std::atomic<bool> started{false};
  auto t = runner.run<int>("spins", [&](const base::CancelToken& cancel, const base::ProgressFn&) {
    started = true;
    for (;;) {
      base::check(&cancel);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return 0;
  });
  while (!started) std::this_thread::yield();
  ASSERT_EQ(runner.running().size(), 1u);
  EXPECT_EQ(runner.running()[0].first, "spins");
  t.cancel();
  wait_done(t);
  EXPECT_THROW(t.take(), base::Cancelled);
  runner.reap();
  EXPECT_TRUE(runner.running().empty());
}

TEST(Tasks, ADroppedHandleCancelsAndTheRunnerJoinsWhatIsLeft) {
  std::atomic<int> finished{0};
  {
    session::TaskRunner runner;
    for (int i = 0; i < 3; ++i) {
      // Handles dropped at once: each task is cancelled, and still runs to its end on a thread the runner owns.
      (void)runner.run<int>("walked away from", [&](const base::CancelToken& cancel, const base::ProgressFn&) {
        while (!cancel.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ++finished;
        return 1;
      });
    }
    auto kept = runner.run<int>("kept", [&](const base::CancelToken& cancel, const base::ProgressFn&) {
      while (!cancel.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      ++finished;
      return 2;
    });
    EXPECT_EQ(runner.running().size(), 1u) << "cancelled tasks are no longer shown as running";
  }  // the runner's destructor cancels "kept" and joins all four
  EXPECT_EQ(finished.load(), 4);
}

TEST(PictureCache, DecodesInTheBackgroundAndStaysBounded) {
  // Three grey images (binary PGM, which the decoder reads as it reads ROS maps) of different widths; a
  // cache of two.
  std::vector<std::filesystem::path> files;
  for (int k = 1; k <= 3; ++k) {
    const auto f = test_support::scratch_file("tasks", "p" + std::to_string(k) + ".pgm");
    std::ofstream(f, std::ios::binary) << "P5\n"
                                       << 8 * k << " 4\n255\n"
                                       << std::string(static_cast<size_t>(32 * k), '\xc8');
    files.push_back(f);
  }
  session::PictureCache cache(2);
  for (int k = 1; k <= 3; ++k) {
    const auto px = cache.pixels(files[k - 1], true);
    ASSERT_TRUE(px) << files[k - 1];
    EXPECT_EQ(px->width, 8 * k);
    EXPECT_EQ(px->rgba[0], 0xc8);
  }
  EXPECT_EQ(cache.size(), 2u) << "the least recently used file went";
  EXPECT_FALSE(cache.pixels(test_support::scratch_file("tasks", "none.png"), true)) << "no such file: no pixels";
  // Never blocks: a file it has not seen returns null at once, then its pixels once decoded.
  const auto first = cache.pixels(files[0]);
  if (!first) {
    EXPECT_TRUE(cache.pixels(files[0], true));
  }
}

}  // namespace
}  // namespace waymark
