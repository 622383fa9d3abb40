#include "core/trajectory/trajectory_player.hpp"

#include "core/model/inverse_kinematics.hpp"
#include "tests/support/cf1_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace genu::trajectory;
using genu::model::Pose;
using genu::test::cf1;

Trajectory longLine()
{
    Trajectory t;
    t.appendMove(PathSegment::line(Pose(-0.1, 0.7, 0, 0), Pose(0.1, 0.7, 0, 0)), {}, 0, 0);
    return t;
}

TEST(TrajectoryPlayer, RampDownAdvancesHalfTheRampAndEndsAtRestOnThePath)
{
    const Trajectory t = longLine();
    TrajectoryPlayer player(cf1());
    player.load(t);
    player.rampRate(1.0, 0.0);
    const double dt = 0.01;
    for (int k = 0; k < 500; ++k) {
        player.step(dt);
    }
    EXPECT_NEAR(player.pathTime(), 5.0, 1e-9);
    player.rampRate(0.0, 1.0);
    double previousRate = player.reference().poseRate(0);
    for (int k = 0; k < 100; ++k) {
        const Reference& r = player.step(dt);
        EXPECT_EQ(r.pose(1), 0.7);                                     // on the path
        EXPECT_LE(std::abs(r.poseRate(0) - previousRate), 0.02 * 0.1); // no step in speed
        previousRate = r.poseRate(0);
    }
    EXPECT_TRUE(player.atRest());
    EXPECT_NEAR(player.pathTime(), 5.5, 1e-6); // integral of the falling rate: half the ramp
    EXPECT_EQ(player.reference().poseRate.norm(), 0.0);
    EXPECT_TRUE(player.reference().holding);
    const double held = player.pathTime();
    player.step(dt);
    EXPECT_EQ(player.pathTime(), held);
}

TEST(TrajectoryPlayer, TransferStartsAtTheGivenPoseRespectsSpeedsAndRejoinsThePath)
{
    const Trajectory t = longLine();
    TrajectoryPlayer player(cf1());
    player.load(t);
    const Pose from(0.0, 0.68, 0.1, -0.05);
    const SpeedLimits limits{0.02, 2.0 * kDegree};
    player.transferFrom(from, limits, 0.5, 1.0, true);
    EXPECT_EQ(player.mode(), PlayerMode::Transfer);
    EXPECT_LT((player.reference().pose - from).norm(), 1e-15);
    const double dt = 0.01;
    double linear = 0.0, angular = 0.0;
    Pose previous = from;
    int ticks = 0;
    while (player.mode() == PlayerMode::Transfer && ticks < 10000) {
        const Reference& r = player.step(dt);
        linear = std::max(linear, std::hypot(r.poseRate(0), r.poseRate(1)));
        angular = std::max({angular, std::abs(r.poseRate(2)), std::abs(r.poseRate(3))});
        EXPECT_LT((r.pose - previous).cwiseAbs().maxCoeff(), 0.0005);
        EXPECT_LT((r.q - genu::model::actuatorLengths(cf1(), r.pose)).norm(), 1e-15);
        previous = r.pose;
        ++ticks;
    }
    EXPECT_LE(linear, limits.linear * (1.0 + 1e-9));
    EXPECT_LE(angular, limits.angular * (1.0 + 1e-9));
    EXPECT_GT(
        linear, 0.95 * limits.linear); // the 0.102 m of P decide the duration, not theta's 0.1 rad
    EXPECT_LT(angular, 0.95 * limits.angular);
    EXPECT_LT((player.reference().pose - t.startPose()).norm(), 1e-12);
    // Then the path ramps up from rest.
    EXPECT_EQ(player.mode(), PlayerMode::Path);
    for (int k = 0; k < 200; ++k) {
        player.step(dt);
    }
    EXPECT_NEAR(player.rate(), 1.0, 1e-12);
    EXPECT_GT(player.pathTime(), 1.0);
}

TEST(TrajectoryPlayer, HoldKeepsTheGivenPoseAndLengths)
{
    const Trajectory t = longLine();
    TrajectoryPlayer player(cf1());
    player.load(t);
    player.rampRate(1.0, 0.0);
    player.step(0.5);
    const genu::model::ActuatorVector q(0.7, 0.75, 0.76, 0.71);
    player.hold(Pose(0.01, 0.7, 0.0, 0.0), q);
    const double pathTime = player.pathTime();
    for (int k = 0; k < 10; ++k) {
        const Reference& r = player.step(0.01);
        EXPECT_EQ(r.q, q);
        EXPECT_EQ(r.qDot.norm(), 0.0);
        EXPECT_TRUE(r.holding);
    }
    EXPECT_EQ(player.pathTime(), pathTime);
}

} // namespace
