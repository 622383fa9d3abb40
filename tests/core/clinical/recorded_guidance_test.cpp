// The guidance a guided session recorded (core/clinical/recorded_guidance.hpp), as the review and
// the report read it back from the summary JSON.

#include "core/clinical/recorded_guidance.hpp"

#include <gtest/gtest.h>

namespace {

using genu::clinical::recordedGuidance;

TEST(RecordedGuidance, ReadsTheStartTheEndAndTheCorridor)
{
    const auto g = recordedGuidance(R"json({"mode": "active", "guidance": {"initial_percent": 50,
        "final_percent": 20, "corridor_half_width_mm": 10}})json");
    ASSERT_TRUE(g.has_value());
    EXPECT_DOUBLE_EQ(g->initialPercent, 50.0);
    EXPECT_DOUBLE_EQ(g->finalPercent, 20.0);
    EXPECT_DOUBLE_EQ(g->corridorHalfWidthMm, 10.0);
}

TEST(RecordedGuidance, AnUnguidedOldOrBrokenSummaryHasNone)
{
    EXPECT_FALSE(recordedGuidance(R"json({"mode": "active"})json").has_value());
    EXPECT_FALSE(recordedGuidance(R"json({"guidance": null})json").has_value());
    EXPECT_FALSE(recordedGuidance(R"json({"guidance": {"initial_percent": 50}})json").has_value());
    EXPECT_FALSE(recordedGuidance(R"json({"guidance": {"initial_percent": "50",
        "final_percent": 20, "corridor_half_width_mm": 10}})json")
                     .has_value());
    EXPECT_FALSE(recordedGuidance("not json").has_value());
    EXPECT_FALSE(recordedGuidance("").has_value());
}

} // namespace
