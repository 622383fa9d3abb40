// The effort metrics of an active exercise (core/clinical/effort_metrics.hpp): peaks both ways and
// the patient's work, per repetition and over the session.

#include "core/clinical/effort_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using genu::clinical::EffortMetrics;

TEST(EffortMetrics, PeaksBothWaysAndTheWorkPerRepetition)
{
    EffortMetrics m;
    // Repetition 0: 1 s helping with 20 N at 0.02 m/s (0.4 J); repetition 1: 1 s resisting 30 N.
    for (int k = 0; k < 100; ++k) {
        m.add(20.0, 1.0, 0.02, 0.01, 0);
    }
    for (int k = 0; k < 100; ++k) {
        m.add(-30.0, 2.0, 0.02, 0.01, 1);
    }
    EXPECT_EQ(m.ticks(), 200u);
    EXPECT_NEAR(m.meanN(), -5.0, 1e-12);
    EXPECT_NEAR(m.meanBandN(), 1.96 * 1.5, 1e-12);
    // Peaks of the force smoothed over 0.1 s: the steady 20 N and 30 N, within 10 mN.
    EXPECT_NEAR(m.peakAssistingN(), 20.0, 1e-3);
    EXPECT_NEAR(m.peakResistingN(), 30.0, 1e-2);
    EXPECT_NEAR(m.workJ(), 0.4 - 0.6, 1e-12);
    const auto& r = m.repetitions();
    ASSERT_TRUE(r[0].seen && r[1].seen);
    EXPECT_FALSE(r[2].seen);
    EXPECT_NEAR(r[0].workJ, 0.4, 1e-12);
    EXPECT_EQ(r[0].peakResistingN, 0.0);
    EXPECT_NEAR(r[1].peakResistingN, 30.0, 1e-2);
    EXPECT_NEAR(r[1].workJ, -0.6, 1e-12);
}

TEST(EffortMetrics, OneTicksSpikeIsNoPeak)
{
    EffortMetrics m;
    for (int k = 0; k < 100; ++k) {
        m.add(k == 50 ? 60.0 : 10.0, 1.0, 0.02, 0.01, 0);
    }
    EXPECT_LT(m.peakAssistingN(), 16.0); // 10 N and a tenth of the 50 N spike
    EXPECT_GT(m.peakAssistingN(), 10.0);
}

TEST(EffortMetrics, IgnoresWhatIsNotANumberAndKeepsLateRepetitionsInTheLast)
{
    EffortMetrics m;
    m.add(std::numeric_limits<double>::quiet_NaN(), 1.0, 0.02, 0.01, 0);
    m.add(10.0, 1.0, 0.02, -0.01, 0);
    EXPECT_EQ(m.ticks(), 0u);
    m.add(10.0, 1.0, 0.02, 0.01, 500);
    EXPECT_TRUE(m.repetitions().back().seen);
    EXPECT_EQ(m.ticks(), 1u);
}

} // namespace
