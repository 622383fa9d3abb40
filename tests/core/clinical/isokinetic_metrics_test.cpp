#include "core/clinical/isokinetic_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using genu::clinical::IsokineticMetrics;

constexpr double kDt = 0.01;
constexpr double kSet = 0.02;

TEST(IsokineticMetrics, CountsOnlyTheLoadRangeAfterTheReferenceSettledAtTheSetSpeed)
{
    IsokineticMetrics m(kSet);
    // 1 s accelerating at 90 % of the set speed, pressing 50 N: not the load range.
    for (int k = 0; k < 100; ++k) {
        m.add(0.9 * kSet, 0.9 * kSet, true, 50.0, kDt, 0, k * kDt);
    }
    EXPECT_EQ(m.ticks(), 0u);
    // At the set speed: the first kSettleSeconds are left out, then every defined tick counts.
    for (int k = 0; k < 100; ++k) {
        m.add(kSet, 0.021, k % 10 != 0, 30.0 + k * 0.1, kDt, 1, 10.0 + k * kDt);
    }
    const int settle = static_cast<int>(IsokineticMetrics::kSettleSeconds / kDt + 0.5);
    int expected = 0;
    for (int k = settle - 1; k < 100; ++k) {
        expected += k % 10 != 0 ? 1 : 0;
    }
    EXPECT_NEAR(static_cast<double>(m.ticks()), expected, 1.0);
    EXPECT_NEAR(m.meanSpeed(), 0.021, 1e-12);
    EXPECT_NEAR(m.seconds(), static_cast<double>(m.ticks()) * kDt, 1e-12);
    EXPECT_FALSE(m.repetitions()[0].seen);
    ASSERT_TRUE(m.repetitions()[1].seen);
    // The peak is of the smoothed force (which started from the 50 N of the acceleration and came
    // down towards the ramp): no higher than the largest force, where it happened.
    EXPECT_LE(m.peakN(), 50.0);
    EXPECT_GT(m.peakN(), 30.0);
    EXPECT_GE(m.repetitions()[1].peakPathTimeS, 10.0 + (settle - 1) * kDt);
    EXPECT_GT(m.repetitions()[1].workJ, 0.0);
}

TEST(IsokineticMetrics, LeavingTheSetSpeedStartsTheSettlingAgain)
{
    IsokineticMetrics m(kSet);
    for (int k = 0; k < 60; ++k) {
        m.add(kSet, kSet, true, 20.0, kDt, 0, k * kDt);
    }
    const auto before = m.ticks();
    EXPECT_GT(before, 0u);
    m.add(0.5 * kSet, 0.5 * kSet, true, 20.0, kDt, 0, 0.6); // a turn
    for (int k = 0; k < 40; ++k) {
        m.add(kSet, kSet, true, 20.0, kDt, 0, 0.61 + k * kDt); // shorter than the settling
    }
    EXPECT_EQ(m.ticks(), before);
}

TEST(IsokineticMetrics, NothingWithoutASetSpeedOrWithBadInput)
{
    IsokineticMetrics none;
    for (int k = 0; k < 100; ++k) {
        none.add(kSet, kSet, true, 20.0, kDt, 0, k * kDt);
    }
    EXPECT_EQ(none.ticks(), 0u);
    IsokineticMetrics m(kSet);
    for (int k = 0; k < 100; ++k) {
        m.add(kSet, std::nan(""), true, 20.0, kDt, 0, k * kDt);
    }
    EXPECT_EQ(m.ticks(), 0u);
}

} // namespace
