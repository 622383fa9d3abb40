#include "hardware/latency_histogram.hpp"
#include "hardware/loop_statistics.hpp"

#include <gtest/gtest.h>

namespace {

using genu::hardware::LatencyHistogram;
using genu::hardware::LoopStatistics;

TEST(LatencyHistogram, PercentilesAreBinUpperEdgesOfTheRankedValue)
{
    LatencyHistogram histogram(1000);
    // 1..100 us, one each: p50 is the 50th value (50 us, in bin [50, 51) us), p99 the 99th.
    for (int us = 1; us <= 100; ++us) {
        histogram.record(us * 1000 + 500);
    }
    EXPECT_EQ(histogram.count(), 100u);
    EXPECT_EQ(histogram.percentileNs(0.50), 51'000);
    EXPECT_EQ(histogram.percentileNs(0.99), 100'000);
    EXPECT_EQ(histogram.percentileNs(1.0), 100'500);
    EXPECT_EQ(histogram.maxNs(), 100'500);
    EXPECT_DOUBLE_EQ(histogram.meanNs(), 51'000.0);
}

TEST(LatencyHistogram, ValuesBeyondTheLastBinKeepAnExactMaximum)
{
    LatencyHistogram histogram(10);
    histogram.record(5);
    histogram.record(1'000'000'000);
    EXPECT_EQ(histogram.binCount(LatencyHistogram::kBinCount - 1), 1u);
    EXPECT_EQ(histogram.percentileNs(0.5), 10);
    EXPECT_EQ(histogram.percentileNs(0.99), 1'000'000'000);
    EXPECT_EQ(histogram.maxNs(), 1'000'000'000);
}

TEST(LatencyHistogram, NegativeDurationsCountAsZeroAndEmptyGivesZero)
{
    LatencyHistogram histogram(100);
    EXPECT_EQ(histogram.percentileNs(0.99), 0);
    histogram.record(-50);
    EXPECT_EQ(histogram.binCount(0), 1u);
    EXPECT_EQ(histogram.maxNs(), 0);
    histogram.clear();
    EXPECT_EQ(histogram.count(), 0u);
    EXPECT_THROW(LatencyHistogram(0), std::invalid_argument);
}

TEST(LoopStatistics, PeriodJitterIsTheDistanceOfEachPeriodFromTheNominal)
{
    constexpr std::int64_t kPeriod = 1'000'000;
    LoopStatistics statistics(kPeriod);
    // Starts at 0, 1.002 ms, 1.999 ms, 3.000 ms: periods 1.002, 0.997, 1.001 ms.
    const std::int64_t starts[] = {0, 1'002'000, 1'999'000, 3'000'000};
    for (int k = 0; k < 4; ++k) {
        statistics.record(k * kPeriod, starts[k], starts[k] + 100'000);
    }
    EXPECT_EQ(statistics.ticks(), 4u);
    EXPECT_EQ(statistics.periodJitter().count(), 3u);
    EXPECT_EQ(statistics.periodJitter().maxNs(), 3'000);
    // Jitters 2, 3, 1 us: the median 2 us lies in the bin [2, 3) us, reported by its upper edge.
    EXPECT_EQ(statistics.periodJitter().percentileNs(0.5), 3'000);
    EXPECT_EQ(statistics.minPeriodNs(), 997'000);
    EXPECT_EQ(statistics.maxPeriodNs(), 1'002'000);
    EXPECT_EQ(statistics.wakeLatency().maxNs(), 2'000);
    EXPECT_EQ(statistics.tickDuration().maxNs(), 100'000);
    EXPECT_EQ(statistics.missedDeadlines(), 0u);
}

TEST(LoopStatistics, CountsMissesInARowAndOverrunsSeparately)
{
    constexpr std::int64_t kPeriod = 1'000;
    LoopStatistics statistics(kPeriod);
    EXPECT_FALSE(statistics.record(0, 0, 900));
    // Woke late and finished after the deadline: a miss, not an overrun (its own work was short).
    EXPECT_TRUE(statistics.record(1'000, 1'950, 2'050));
    // Long work: a miss and an overrun.
    EXPECT_TRUE(statistics.record(2'000, 2'000, 3'500));
    EXPECT_EQ(statistics.consecutiveMisses(), 2u);
    EXPECT_FALSE(statistics.record(3'000, 3'500, 3'600));
    EXPECT_EQ(statistics.consecutiveMisses(), 0u);
    EXPECT_EQ(statistics.maxConsecutiveMisses(), 2u);
    EXPECT_EQ(statistics.missedDeadlines(), 2u);
    EXPECT_EQ(statistics.overruns(), 1u);
    statistics.recordSkippedReleases(3);
    EXPECT_EQ(statistics.skippedReleases(), 3u);
    statistics.clear();
    EXPECT_EQ(statistics.ticks(), 0u);
    EXPECT_EQ(statistics.missedDeadlines(), 0u);
    EXPECT_EQ(statistics.maxConsecutiveMisses(), 0u);
}

} // namespace
