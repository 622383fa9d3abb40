#include "core/metrics/tracking_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using genu::metrics::SignalStatistics;
using genu::metrics::VariationStatistics;

TEST(SignalStatistics, MeanAbsoluteMeanAndPopulationDeviationOfKnownSignal)
{
    SignalStatistics s;
    for (double x : {1.0, -3.0, 2.0, -4.0}) {
        s.add(x);
    }
    EXPECT_EQ(s.count(), 4u);
    EXPECT_DOUBLE_EQ(s.meanAbsolute(), 2.5);
    EXPECT_DOUBLE_EQ(s.mean(), -1.0);
    // deviations 2, -2, 3, -3: variance (4 + 4 + 9 + 9) / 4 = 6.5
    EXPECT_NEAR(s.standardDeviation(), std::sqrt(6.5), 1e-15);
}

TEST(SignalStatistics, EmptySignalGivesZeros)
{
    const SignalStatistics s;
    EXPECT_EQ(s.meanAbsolute(), 0.0);
    EXPECT_EQ(s.standardDeviation(), 0.0);
}

TEST(VariationStatistics, RelativeVariationSumsChangesOverAllSamples)
{
    VariationStatistics v;
    for (double x : {1.0, 3.0, 2.0, 2.0}) {
        v.add(x);
    }
    // (|3-1| + |2-3| + |2-2|) / 4
    EXPECT_DOUBLE_EQ(v.relativeVariation(), 0.75);
}

TEST(VariationStatistics, SingleSampleHasNoVariation)
{
    VariationStatistics v;
    v.add(5.0);
    EXPECT_EQ(v.relativeVariation(), 0.0);
}

} // namespace
