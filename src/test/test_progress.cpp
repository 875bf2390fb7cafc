#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "lamarck_core/progress.hpp"

namespace {

constexpr double kMin = 30.0;
constexpr double kMax = 60.0;

}  // namespace

TEST(ProgressEstimate, RateAndTimeLeftAtTheAveragePace) {
  lamarck::ProgressCounts counts;
  counts.generation_done = 10;
  counts.generation_total = 25;
  counts.later_individuals = 50;  // two more generations of 25
  counts.learned_here = 8;        // two of the ten came from the bag
  counts.evaluations_here = 800;
  counts.elapsed_seconds = 400.0;  // 50 s per newborn
  const lamarck::ProgressEstimate e = lamarck::estimateProgress(counts);
  EXPECT_DOUBLE_EQ(e.evaluations_per_second, 2.0);
  EXPECT_DOUBLE_EQ(e.eta_generation_seconds, 15 * 50.0);
  EXPECT_DOUBLE_EQ(e.eta_run_seconds, (15 + 50) * 50.0);
}

TEST(ProgressEstimate, UnknownBeforeTheFirstNewbornAndZeroWhenNothingIsLeft) {
  lamarck::ProgressCounts counts;
  counts.generation_total = 25;
  counts.later_individuals = 25;
  const lamarck::ProgressEstimate start = lamarck::estimateProgress(counts);
  EXPECT_DOUBLE_EQ(start.evaluations_per_second, 0.0);
  EXPECT_DOUBLE_EQ(start.eta_generation_seconds, lamarck::kUnknownSeconds);
  EXPECT_DOUBLE_EQ(start.eta_run_seconds, lamarck::kUnknownSeconds);

  // A resumed generation that the bag held whole: its time left is known, the run's is not.
  counts.generation_done = 25;
  counts.elapsed_seconds = 3.0;
  const lamarck::ProgressEstimate resumed = lamarck::estimateProgress(counts);
  EXPECT_DOUBLE_EQ(resumed.eta_generation_seconds, 0.0);
  EXPECT_DOUBLE_EQ(resumed.eta_run_seconds, lamarck::kUnknownSeconds);

  counts.later_individuals = 0;
  EXPECT_DOUBLE_EQ(lamarck::estimateProgress(counts).eta_run_seconds, 0.0);

  // The end of a run this process learned.
  counts.learned_here = 5;
  counts.evaluations_here = 30;
  const lamarck::ProgressEstimate end = lamarck::estimateProgress(counts);
  EXPECT_DOUBLE_EQ(end.eta_generation_seconds, 0.0);
  EXPECT_DOUBLE_EQ(end.eta_run_seconds, 0.0);
  EXPECT_DOUBLE_EQ(end.evaluations_per_second, 10.0);
}

TEST(ProgressEstimate, NewbornsWithoutHingesTakeNoTime) {
  // A tiny run's first newborns without hinges are done at once: they set no pace.
  lamarck::ProgressCounts counts;
  counts.generation_done = 3;
  counts.generation_total = 5;
  counts.later_individuals = 10;
  counts.elapsed_seconds = 0.5;
  counts.learned_here = 0;  // the three done had no hinges
  counts.share_without_hinges = 0.4;
  EXPECT_DOUBLE_EQ(lamarck::estimateProgress(counts).eta_run_seconds, lamarck::kUnknownSeconds);
  // Then one with hinges, in 60 s: one more is left in the generation (the other has none), and
  // 10 x 0.6 = 6 in the later generations.
  counts.generation_done = 4;
  counts.learned_here = 1;
  counts.evaluations_here = 40;
  counts.elapsed_seconds = 60.0;
  counts.generation_left_without_hinges = 0;
  lamarck::ProgressEstimate e = lamarck::estimateProgress(counts);
  EXPECT_DOUBLE_EQ(e.eta_generation_seconds, 60.0);
  EXPECT_DOUBLE_EQ(e.eta_run_seconds, 60.0 + 6.0 * 60.0);
  counts.generation_left_without_hinges = 1;
  e = lamarck::estimateProgress(counts);
  EXPECT_DOUBLE_EQ(e.eta_generation_seconds, 0.0);
  EXPECT_DOUBLE_EQ(e.eta_run_seconds, 6.0 * 60.0);
  counts.generation_left_without_hinges = 2;  // only one is left
  EXPECT_THROW(lamarck::estimateProgress(counts), std::invalid_argument);
  counts.generation_left_without_hinges = 0;
  counts.share_without_hinges = 1.5;
  EXPECT_THROW(lamarck::estimateProgress(counts), std::invalid_argument);
}

TEST(ProgressEstimate, RejectsImpossibleCounts) {
  lamarck::ProgressCounts counts;
  counts.generation_done = 3;
  counts.generation_total = 2;
  EXPECT_THROW(lamarck::estimateProgress(counts), std::invalid_argument);
  counts.generation_done = 1;
  counts.elapsed_seconds = -1.0;
  EXPECT_THROW(lamarck::estimateProgress(counts), std::invalid_argument);
  counts.elapsed_seconds = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(lamarck::estimateProgress(counts), std::invalid_argument);
}

TEST(ProgressEstimate, LaterIndividualsCountTheGenerationsAfterTheCurrentOne) {
  // 3 generations: the initial population (0), then 1 and 2 with 5 offspring each.
  EXPECT_EQ(lamarck::laterIndividuals(3, 5, 0), 10U);
  EXPECT_EQ(lamarck::laterIndividuals(3, 5, 1), 5U);
  EXPECT_EQ(lamarck::laterIndividuals(3, 5, 2), 0U);
  EXPECT_EQ(lamarck::laterIndividuals(3, 5, 3), 0U);
  EXPECT_EQ(lamarck::laterIndividuals(30, 25, 0), 29U * 25U);
}

TEST(ProgressEstimate, DurationsForPeople) {
  EXPECT_EQ(lamarck::formatDuration(0.0), "0 s");
  EXPECT_EQ(lamarck::formatDuration(44.6), "45 s");
  EXPECT_EQ(lamarck::formatDuration(59.4), "59 s");
  EXPECT_EQ(lamarck::formatDuration(59.6), "1 min 00 s");
  EXPECT_EQ(lamarck::formatDuration(12 * 60 + 5), "12 min 05 s");
  EXPECT_EQ(lamarck::formatDuration(3 * 3600 + 7 * 60 + 59), "3 h 07 min");
  EXPECT_EQ(lamarck::formatDuration(2 * 86400 + 4 * 3600 + 1), "2 d 04 h");
  EXPECT_EQ(lamarck::formatDuration(lamarck::kUnknownSeconds), "unknown");
  EXPECT_EQ(lamarck::formatDuration(std::numeric_limits<double>::infinity()), "unknown");
}

TEST(ProgressClock, AtMostEveryMinIntervalAndOnlyWithNews) {
  lamarck::ProgressClock clock(kMin, kMax, 100.0);
  EXPECT_FALSE(clock.due(100.0));
  clock.changed();
  EXPECT_FALSE(clock.due(100.0 + kMin - 0.001));  // news, but too soon
  EXPECT_TRUE(clock.due(100.0 + kMin));
  clock.logged(131.0);
  EXPECT_FALSE(clock.due(131.0 + kMin));  // no news since: wait for the max interval
  clock.changed();
  EXPECT_TRUE(clock.due(131.0 + kMin));
}

TEST(ProgressClock, AtLeastEveryMaxIntervalWithoutNews) {
  lamarck::ProgressClock clock(kMin, kMax, 0.0);
  EXPECT_DOUBLE_EQ(clock.nextDue(), kMax);
  EXPECT_FALSE(clock.due(kMax - 0.001));
  EXPECT_TRUE(clock.due(kMax));
  clock.logged(kMax + 2.0);  // a late check: the next interval counts from the line
  EXPECT_DOUBLE_EQ(clock.nextDue(), 2 * kMax + 2.0);
  clock.changed();
  EXPECT_DOUBLE_EQ(clock.nextDue(), kMax + 2.0 + kMin);
}

TEST(ProgressClock, LinesFollowTheRuleOverALongStretch) {
  // A newborn every 7 s for 10 minutes, then nothing for 5 minutes, checked every second.
  lamarck::ProgressClock clock(kMin, kMax, 0.0);
  double last = 0.0;
  int lines = 0;
  for (int t = 1; t <= 900; ++t) {
    if (t <= 600 && t % 7 == 0) {
      clock.changed();
    }
    if (clock.due(t)) {
      EXPECT_GE(t - last, kMin);
      EXPECT_LE(t - last, kMax);
      clock.logged(t);
      last = t;
      ++lines;
    }
  }
  EXPECT_LT(900 - last, kMax);
  // 600 s with news: a line every 30 s (20); then 300 s without: one every 60 s (5).
  EXPECT_EQ(lines, 20 + 5);
}

TEST(ProgressClock, RejectsIntervalsOutOfOrder) {
  EXPECT_THROW(lamarck::ProgressClock(kMax, kMin, 0.0), std::invalid_argument);
  EXPECT_THROW(lamarck::ProgressClock(-1.0, kMax, 0.0), std::invalid_argument);
  EXPECT_THROW(lamarck::ProgressClock(0.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(lamarck::ProgressClock(kMin, std::numeric_limits<double>::infinity(), 0.0), std::invalid_argument);
  EXPECT_NO_THROW(lamarck::ProgressClock(0.0, kMax, 0.0));  // a line for every newborn, at least every kMax
  EXPECT_NO_THROW(lamarck::ProgressClock(kMax, kMax, 0.0));
}

TEST(Progress, AGenerationIsCountedFromOneOfAll) {
  // The fourth of 30: index 3 in the bag, as people count it in the progress lines.
  EXPECT_EQ(lamarck::generationLabel(3, 30), "generation 4 of 30");
  EXPECT_EQ(lamarck::generationLabel(0, 1), "generation 1 of 1");
  EXPECT_EQ(lamarck::generationLabel(29, 30), "generation 30 of 30");
}
