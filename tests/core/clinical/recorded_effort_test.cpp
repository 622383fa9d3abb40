// The effort an active session's summary recorded (core/clinical/recorded_effort.hpp).

#include "core/clinical/recorded_effort.hpp"

#include <gtest/gtest.h>

namespace {

using genu::clinical::recordedEffort;

TEST(RecordedEffort, ReadsThePeaksTheWorkAndEachRepetition)
{
    const auto e = recordedEffort(R"({"mode":"active","effort":{"ticks":10,"band_n":5.0,
        "peak_assisting_n":6.4,"peak_resisting_n":39.8,"work_j":-8.57,
        "repetitions":[{"index":0,"peak_assisting_n":4.2,"peak_resisting_n":31.6,"work_j":-1.52},
        {"index":1,"peak_assisting_n":2.4,"peak_resisting_n":31.8,"work_j":-1.59}]}})");
    ASSERT_TRUE(e.recorded);
    ASSERT_TRUE(e.values);
    EXPECT_EQ(e.values->peakAssistingN, 6.4);
    EXPECT_EQ(e.values->peakResistingN, 39.8);
    EXPECT_EQ(e.values->workJ, -8.57);
    EXPECT_EQ(e.values->bandN, 5.0);
    ASSERT_EQ(e.values->repetitions.size(), 2u);
    EXPECT_EQ(e.values->repetitions[1].index, 1);
    EXPECT_EQ(e.values->repetitions[1].peakResistingN, 31.8);
}

TEST(RecordedEffort, NullIsNotMeasuredAndAbsentIsNotRecorded)
{
    const auto null = recordedEffort(R"({"mode":"active","effort":null})");
    EXPECT_TRUE(null.recorded);
    EXPECT_FALSE(null.values);
    EXPECT_FALSE(recordedEffort(R"({"mode":"passive"})").recorded);
    EXPECT_FALSE(recordedEffort("not json").recorded);
}

} // namespace
