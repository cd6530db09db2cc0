// The local search's forecast (placement::SearchForecast), from made-up timings: its candidates at the means
// of their trials, its later rounds at a failed trial's cost and as many as the moves reach, its analyses scaled
// by the landmarks.
#include <gtest/gtest.h>

#include "core/placement/search_forecast.hpp"

using waymark::placement::SearchForecast;

TEST(SearchForecast, NothingTimedTellsNothing) {
  SearchForecast f;
  f.analysis(0.4, 100);
  EXPECT_LT(f.left(50, 50, -1, 2), 0.0);
}

TEST(SearchForecast, CandidatesLaterRoundsAndAnalyses) {
  SearchForecast f;
  f.analysis(0.4, 100);  // 4 ms per landmark
  for (int i = 0; i < 3; ++i) f.candidate(0.002, false);
  f.candidate(0.010, true);  // a quarter of the trials move: the later rounds retry 3/4 of the set
  const double mean = (3 * 0.002 + 0.010) / 4.0;
  // 50 landmarks, 20 of the first round to go, the later rounds' count from the moves, 2 analyses.
  EXPECT_NEAR(f.left(50, 20, -1, 2), 20 * mean + 37 * 0.002 + 2 * 0.004 * 50, 1e-12);
  // In a later round its own count stands.
  EXPECT_NEAR(f.left(50, 0, 7, 1), 7 * 0.002 + 0.004 * 50, 1e-12);
  // Without failed trials, a later one is taken at the mean.
  SearchForecast moves;
  moves.candidate(0.010, true);
  EXPECT_NEAR(moves.left(10, 0, 4, 0), 4 * 0.010, 1e-12);
}
