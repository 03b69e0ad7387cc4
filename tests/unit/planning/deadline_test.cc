#include <gtest/gtest.h>

#include <chrono>
#include <limits>

#include "igmpc/planning/plan.h"

namespace igmpc {
namespace {

TEST(DurationOf, IsExactForOptionsAndCapsHugeOnesWithoutOverflow) {
  EXPECT_EQ(durationOf(1.5), std::chrono::milliseconds(1500));
  EXPECT_EQ(durationOf(0.0), Clock::duration::zero());
  // "No limit" options: the cap, 1e9 s, not a wrapped-around negative duration.
  EXPECT_EQ(durationOf(1e300), std::chrono::seconds(1'000'000'000));
  EXPECT_EQ(durationOf(std::numeric_limits<double>::infinity()),
            std::chrono::seconds(1'000'000'000));
  EXPECT_GT(Clock::now() + durationOf(1e300), Clock::now());
}

TEST(Deadline, InAndEarlierMoveByTheGivenSecondsAndNeverStaysNever) {
  const Deadline soon = Deadline::in(2.0);
  EXPECT_GT(soon.secondsLeft(), 1.5);
  EXPECT_LE(soon.secondsLeft(), 2.0);
  EXPECT_EQ(soon.at - soon.earlier(0.5).at, std::chrono::milliseconds(500));
  EXPECT_EQ(Deadline::in(1e9).at, Deadline::never().at);
  EXPECT_EQ(Deadline::never().earlier(5.0).at, Deadline::never().at);
}

}  // namespace
}  // namespace igmpc
