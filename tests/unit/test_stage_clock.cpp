// Issue 34 point 4: the time left that `place` prints stays honest across its stages. It used to divide
// the whole run's time by the current stage's fraction, so after the real-loop pilot the second placement
// said "about 39 s left" with 4 s to go.
#include <gtest/gtest.h>

#include "core/base/stage_clock.hpp"

namespace waymark {
namespace {

TEST(StageClock, EachStageIsTimedFromItsOwnStart) {
  base::StageClock c;
  // A first placement: 10% a second.
  EXPECT_FALSE(c.left("placing", 0.0, 0.0));
  EXPECT_FALSE(c.left("placing", 0.05, 0.5)) << "too early to tell";
  EXPECT_NEAR(*c.left("placing", 0.3, 3.0), 7.0, 1e-12);
  EXPECT_FALSE(c.left("placing", 1.0, 10.0)) << "done";
  // The pilot, with no fraction, then placing again at 20% a second: what came before does not count.
  EXPECT_FALSE(c.left("pilot", -1.0, 12.0));
  EXPECT_FALSE(c.left("placing", 0.0, 20.0));
  EXPECT_NEAR(*c.left("placing", 0.4, 22.0), 3.0, 1e-12);
  // The same stage begun again (its fraction falls) restarts the clock too.
  EXPECT_FALSE(c.left("placing", 0.1, 23.0));
  EXPECT_NEAR(*c.left("placing", 0.5, 25.0), 2.5, 1e-12);
}

TEST(StageClock, ASlowStartIsNotExtrapolatedFromZero) {
  base::StageClock c;
  // A stage that reports its first fraction at 40% (work done before its first report) is timed from
  // there, not as if 40% had taken no time.
  EXPECT_FALSE(c.left("pruning", 0.4, 100.0));
  EXPECT_NEAR(*c.left("pruning", 0.6, 104.0), 8.0, 1e-12);
}

}  // namespace
}  // namespace waymark
