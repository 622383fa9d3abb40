#include "core/safety/standstill_brake.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using genu::safety::ActuatorVector;
using genu::safety::Standstill;
using genu::safety::StandstillBrake;
using genu::safety::StandstillBrakeSettings;

constexpr double kDt = 0.01;

int ticksToBrake(StandstillBrake& brake, Standstill kind, const ActuatorVector& rate, int limit)
{
    ActuatorVector q = ActuatorVector::Constant(0.3);
    for (int k = 1; k <= limit; ++k) {
        q += rate * kDt;
        if (brake.update(kind, q, kDt)) {
            return k;
        }
    }
    return -1;
}

TEST(StandstillBrake, APlannedHoldBrakesAfterItsTimeWhateverTheCountersDo)
{
    StandstillBrake brake{StandstillBrakeSettings{}};
    // Counters running at 10 mm/s: a planned hold still brakes, on time.
    EXPECT_EQ(ticksToBrake(brake, Standstill::Planned, ActuatorVector::Constant(0.01), 100), 10);
}

TEST(StandstillBrake, AFaultHoldBrakesOnlyOnceEveryCounterStaysWithinTheBand)
{
    StandstillBrake moving{StandstillBrakeSettings{}};
    ActuatorVector rate = ActuatorVector::Zero();
    rate(2) = 0.02; // 0.2 mm a tick on one counter: never still
    EXPECT_EQ(ticksToBrake(moving, Standstill::Settling, rate, 200), -1);
    StandstillBrake dithering{StandstillBrakeSettings{}};
    ActuatorVector q = ActuatorVector::Constant(0.3);
    int k = 1;
    for (; k <= 100; ++k) {
        ActuatorVector dither = q;
        dither(0) += (k % 2 == 0 ? 2e-5 : 0.0); // a count of dither is still
        if (dithering.update(Standstill::Settling, dither, kDt)) {
            break;
        }
    }
    EXPECT_EQ(k, 21); // the first tick starts the window
}

TEST(StandstillBrake, StaysOnAcrossKindsOfHoldAndReleasesWhenTheHoldEnds)
{
    StandstillBrake brake{StandstillBrakeSettings{}};
    ASSERT_GT(ticksToBrake(brake, Standstill::Settling, ActuatorVector::Zero(), 100), 0);
    const ActuatorVector q = ActuatorVector::Constant(0.3);
    EXPECT_TRUE(brake.update(Standstill::Planned, q, kDt)) << "a fault acknowledged: still held";
    EXPECT_TRUE(brake.update(Standstill::Planned, q + ActuatorVector::Constant(0.01), kDt))
        << "a slip under a push does not release them";
    EXPECT_FALSE(brake.update(Standstill::None, q, kDt));
    EXPECT_FALSE(brake.update(Standstill::Planned, q, kDt)) << "a new hold waits its time again";
}

TEST(StandstillBrake, AReadingThatIsNotANumberBrakesAFaultHoldOnTime)
{
    StandstillBrake brake{StandstillBrakeSettings{}};
    EXPECT_EQ(ticksToBrake(brake, Standstill::Settling, ActuatorVector::Constant(NAN), 100), 20);
}

} // namespace
