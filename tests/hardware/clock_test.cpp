#include "hardware/clock.hpp"

#include <gtest/gtest.h>

namespace {

using genu::hardware::RealClock;
using genu::hardware::VirtualClock;

TEST(VirtualClock, SleepingJumpsToTheDeadlineAndNeverBackwards)
{
    VirtualClock clock(1'000);
    clock.sleepUntilNs(5'000);
    EXPECT_EQ(clock.nowNs(), 5'000);
    clock.sleepUntilNs(2'000);
    EXPECT_EQ(clock.nowNs(), 5'000);
    clock.advanceNs(250);
    EXPECT_EQ(clock.nowNs(), 5'250);
}

TEST(RealClock, SleepUntilReturnsNoEarlierThanTheDeadline)
{
    RealClock clock;
    const std::int64_t start = clock.nowNs();
    const std::int64_t deadline = start + 2'000'000;
    clock.sleepUntilNs(deadline);
    EXPECT_GE(clock.nowNs(), deadline);
    const std::int64_t before = clock.nowNs();
    clock.sleepUntilNs(start);
    EXPECT_GE(clock.nowNs(), before);
}

} // namespace
