#include "core/clinical/motion_metrics.hpp"

#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using genu::clinical::MotionMetrics;
using genu::clinical::motionMetricsOf;
using genu::telemetry::Sample;

Sample at(double x, double z, double theta, double psi, std::int32_t stage = 0)
{
    Sample s;
    s.pose = {x, z, theta, psi};
    s.stage = stage;
    return s;
}

TEST(MotionMetrics, NothingIsMeasuredWithoutSamples)
{
    const MotionMetrics m = motionMetricsOf({});
    EXPECT_EQ(m.sampleCount(), 0u);
    EXPECT_FALSE(m.rangeOfMotion().has_value());
    EXPECT_FALSE(m.lachmanDisplacement().has_value());
}

TEST(MotionMetrics, RangeOfMotionIsThePeakToPeakOfEachPoseCoordinate)
{
    // Each coordinate's extremes fall on different samples, and the first sample is neither.
    const std::vector<Sample> samples = {
        at(0.01, 0.70, 0.00, -0.05), at(-0.09, 0.74, 0.10, 0.02), at(0.11, 0.71, -0.02, 0.00)};
    const MotionMetrics m = motionMetricsOf(samples);
    EXPECT_EQ(m.sampleCount(), 3u);
    ASSERT_TRUE(m.rangeOfMotion().has_value());
    const std::array<double, 4> range = *m.rangeOfMotion();
    EXPECT_NEAR(range[0], 0.20, 1e-15);
    EXPECT_NEAR(range[1], 0.04, 1e-15);
    EXPECT_NEAR(range[2], 0.12, 1e-15);
    EXPECT_NEAR(range[3], 0.07, 1e-15);
    EXPECT_FALSE(m.lachmanDisplacement().has_value()); // no sample in the test stage
}

TEST(MotionMetrics, OneSampleHasAZeroRange)
{
    const std::vector<Sample> samples = {at(0.3, 0.6, 0.1, -0.2)};
    const std::array<double, 4> range = motionMetricsOf(samples).rangeOfMotion().value();
    for (const double r : range) {
        EXPECT_EQ(r, 0.0);
    }
}

TEST(MotionMetrics, LachmanDisplacementIsTheLargestXZDistanceFromWhereTheTestStageBegan)
{
    // The set-up moves 30 mm before the test begins and the return moves 33 mm after it: neither
    // counts. In the test stage the pose goes 5 mm (3-4-5 in x-z) away from its first sample and
    // comes back part way; theta and psi do not enter the displacement.
    const std::vector<Sample> samples = {at(0.00, 0.70, 0.0, 0.0, 0), at(0.03, 0.70, 0.0, 0.0, 1),
        at(0.033, 0.704, 0.3, -0.2, 1), at(0.0318, 0.7024, 0.0, 0.0, 1),
        at(0.00, 0.70, 0.0, 0.0, 2)};
    const MotionMetrics m = motionMetricsOf(samples);
    ASSERT_TRUE(m.lachmanDisplacement().has_value());
    EXPECT_NEAR(*m.lachmanDisplacement(), 0.005, 1e-15);
    EXPECT_NEAR(m.rangeOfMotion().value()[0], 0.033, 1e-15);
}

TEST(MotionMetrics, ATestStageThatNeverMovesHasAZeroDisplacement)
{
    const std::vector<Sample> samples = {at(0.02, 0.7, 0.0, 0.0, 1), at(0.02, 0.7, 0.1, 0.0, 1)};
    EXPECT_EQ(motionMetricsOf(samples).lachmanDisplacement().value_or(-1.0), 0.0);
}

TEST(MotionMetrics, AddingTickByTickAllocatesNothingAndMatchesABruteForceMeasure)
{
    std::vector<Sample> samples;
    for (int k = 0; k < 500; ++k) {
        const double t = 0.01 * k;
        samples.push_back(at(0.03 * std::sin(0.7 * t), 0.7 + 0.02 * std::sin(0.5 * t + 1.0),
            0.2 * std::sin(0.9 * t), 0.1 * std::sin(0.3 * t + 0.5),
            k < 100 ? 0 : (k < 400 ? 1 : 2)));
    }
    MotionMetrics online;
    {
        genu::test::AllocationGuard guard;
        for (const Sample& s : samples) {
            online.add(s);
        }
        EXPECT_EQ(guard.allocations(), 0u);
    }
    // Independently: every coordinate's extremes, and every test sample's distance from sample 100.
    const std::array<double, 4> range = online.rangeOfMotion().value();
    for (std::size_t i = 0; i < 4; ++i) {
        const auto [low, high] = std::minmax_element(samples.begin(), samples.end(),
            [i](const Sample& a, const Sample& b) { return a.pose[i] < b.pose[i]; });
        EXPECT_EQ(range[i], high->pose[i] - low->pose[i]) << i;
    }
    double largest = 0.0;
    for (std::size_t k = 100; k < 400; ++k) {
        const double dx = samples[k].pose[0] - samples[100].pose[0];
        const double dz = samples[k].pose[1] - samples[100].pose[1];
        largest = std::max(largest, std::sqrt(dx * dx + dz * dz));
    }
    EXPECT_GT(largest, 0.01);
    EXPECT_NEAR(online.lachmanDisplacement().value_or(0.0), largest, 1e-15);
}

} // namespace
