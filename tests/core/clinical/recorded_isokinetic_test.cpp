// The load range an isokinetic session's summary recorded (core/clinical/recorded_isokinetic.hpp).

#include "core/clinical/recorded_isokinetic.hpp"

#include <gtest/gtest.h>

namespace {

using genu::clinical::recordedIsokinetic;

TEST(RecordedIsokinetic, ReadsTheSetSpeedTheLoadRangeAndEachRepetition)
{
    const auto k = recordedIsokinetic(R"({"mode":"active","isokinetic":{"set_speed_mm_s":20,
        "load_range_ticks":3875,"load_range_s":38.75,"mean_speed_mm_s":20.37,"peak_n":42.6,
        "repetitions":[{"index":0,"load_range_ticks":848,"mean_speed_mm_s":20.36,"peak_n":42.6,
        "peak_path_time_s":62.7,"work_j":6.93},{"index":1,"load_range_ticks":844,
        "mean_speed_mm_s":20.39,"peak_n":42.5,"peak_path_time_s":106.1,"work_j":6.9}]}})");
    ASSERT_TRUE(k.recorded);
    ASSERT_TRUE(k.values);
    EXPECT_EQ(k.values->setSpeedMmS, 20.0);
    EXPECT_EQ(k.values->loadRangeTicks, 3875.0);
    EXPECT_EQ(k.values->loadRangeS, 38.75);
    EXPECT_EQ(k.values->meanSpeedMmS, 20.37);
    EXPECT_EQ(k.values->peakN, 42.6);
    ASSERT_EQ(k.values->repetitions.size(), 2u);
    EXPECT_EQ(k.values->repetitions[1].index, 1);
    EXPECT_EQ(k.values->repetitions[1].peakPathTimeS, 106.1);
    EXPECT_EQ(k.values->repetitions[1].workJ, 6.9);
}

TEST(RecordedIsokinetic, NullIsNotMeasuredAndAbsentIsNotRecorded)
{
    const auto null = recordedIsokinetic(R"({"mode":"active","isokinetic":null})");
    EXPECT_TRUE(null.recorded);
    EXPECT_FALSE(null.values);
    EXPECT_FALSE(recordedIsokinetic(R"({"mode":"active","effort":null})").recorded);
    EXPECT_FALSE(recordedIsokinetic("not json").recorded);
}

} // namespace
