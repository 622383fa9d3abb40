#include "core/trajectory/motion_profile.hpp"

#include "core/model/builtin_robot_description.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"
#include "tests/support/allocation_guard.hpp"
#include "tests/support/finite_difference.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace genu::trajectory;
using genu::model::Pose;

constexpr double kStep = 1e-6;

TEST(MinimumJerk, StartsAndEndsAtRestWithPeakRateAtMiddle)
{
    const TimeLaw start = minimumJerk(0.0), end = minimumJerk(1.0), middle = minimumJerk(0.5);
    EXPECT_EQ(start.s, 0.0);
    EXPECT_EQ(start.rate, 0.0);
    EXPECT_EQ(start.acceleration, 0.0);
    EXPECT_NEAR(end.s, 1.0, 1e-15);
    EXPECT_NEAR(end.rate, 0.0, 1e-14);
    EXPECT_NEAR(end.acceleration, 0.0, 1e-13);
    EXPECT_NEAR(middle.s, 0.5, 1e-15);
    EXPECT_NEAR(middle.rate, kMinimumJerkPeakRate, 1e-14);
    for (double u = 0.0; u <= 1.0; u += 0.01) {
        EXPECT_LE(minimumJerk(u).rate, kMinimumJerkPeakRate + 1e-14);
    }
}

TEST(MinimumJerk, DerivativesMatchFiniteDifferences)
{
    for (double u = 0.05; u < 1.0; u += 0.1) {
        const TimeLaw law = minimumJerk(u);
        EXPECT_NEAR(law.rate,
            genu::test::centralDifference([](double v) { return minimumJerk(v).s; }, u, 1.0, kStep),
            1e-8);
        EXPECT_NEAR(law.acceleration,
            genu::test::centralDifference(
                [](double v) { return minimumJerk(v).rate; }, u, 1.0, kStep),
            1e-7);
    }
}

void expectTangentMatchesFiniteDifference(const PathSegment& path)
{
    for (double s = 0.03; s < 1.0; s += 0.07) {
        const PathPoint p = path.at(s);
        const Pose difference =
            genu::test::centralDifference([&](double v) { return path.at(v).pose; }, s, 1.0, kStep);
        for (Eigen::Index i = 0; i < 4; ++i) {
            EXPECT_NEAR(p.tangent(i), difference(i), 1e-7 * (1.0 + std::abs(difference(i))))
                << "s " << s << " i " << i;
        }
    }
}

TEST(PathSegment, TangentsMatchFiniteDifferencesForEveryShape)
{
    expectTangentMatchesFiniteDifference(
        PathSegment::line(Pose(0, 0.7, 0, 0), Pose(0.1, 0.72, 0.1, -0.2)));
    EllipseArc e;
    e.centreX = 0.01;
    e.centreZ = 0.76;
    e.semiAxisX = 0.1;
    e.semiAxisZ = 0.05;
    e.angleStart = M_PI;
    e.angleEnd = 2 * M_PI;
    e.thetaCentre = 0.02;
    e.thetaAmplitude = 0.15;
    e.psiAmplitude = -0.1;
    expectTangentMatchesFiniteDifference(PathSegment::ellipse(e));
    KneeArc k;
    k.kneeX = -0.1;
    k.kneeZ = 1.25;
    k.theta0 = -0.3;
    k.phiStart = 0.1;
    k.phiEnd = 0.6;
    k.psiStart = 0.0;
    k.psiEnd = -0.17;
    k.anteriorStart = 0.0;
    k.anteriorEnd = 0.005;
    expectTangentMatchesFiniteDifference(PathSegment::kneeArc(k));
    Sinusoid m;
    m.centre = Pose(0, 0.72, 0, 0);
    m.amplitude = Pose(0.05, 0.03, 0.08, 0.05);
    m.angularFrequency = Pose(0.3, 0.6, 0.3, 0.6);
    m.phase = Pose(0, 0.2, 0, 0);
    m.envelopeRamp = 10.0;
    expectTangentMatchesFiniteDifference(PathSegment::sinusoid(m, 100.0));
}

TEST(PathSegment, KneeArcFollowsItsDefinition)
{
    KneeArc k;
    k.kneeX = -0.12;
    k.kneeZ = 1.25;
    k.shankLength = 0.55;
    k.theta0 = -0.2;
    k.phiStart = 0.0;
    k.phiEnd = 0.5;
    k.anteriorStart = k.anteriorEnd = 0.0;
    const PathPoint p = PathSegment::kneeArc(k).at(0.5);
    EXPECT_NEAR(p.pose(0), -0.12 + 0.55 * std::sin(0.25), 1e-15);
    EXPECT_NEAR(p.pose(1), 1.25 - 0.55 * std::cos(0.25), 1e-15);
    EXPECT_NEAR(p.pose(2), -0.2 + 0.25, 1e-15);
    // The offset moves P along the x-z part of a = R x_M.
    k.phiEnd = 0.0;
    k.psiStart = k.psiEnd = -0.17;
    k.anteriorEnd = 0.006;
    const PathSegment offset = PathSegment::kneeArc(k);
    const Pose move = offset.endPose() - offset.startPose();
    const std::array<double, 9> r = genu::model::platformRotation(-0.2, -0.17);
    EXPECT_NEAR(move(0), 0.006 * r[0], 1e-15);
    EXPECT_NEAR(move(1), 0.006 * r[6], 1e-15);
}

TEST(PathSegment, SinusoidStartsAndEndsAtRestAtItsCentre)
{
    Sinusoid m;
    m.centre = Pose(0, 0.72, 0, 0);
    m.amplitude = Pose(0.05, 0.03, 0.08, 0.05);
    m.angularFrequency = Pose(0.3, 0.6, 0.3, 0.6);
    m.envelopeRamp = 10.0;
    const PathSegment path = PathSegment::sinusoid(m, 100.0);
    EXPECT_LT((path.at(0.0).pose - m.centre).norm(), 1e-15);
    EXPECT_LT(path.at(0.0).tangent.norm(), 1e-15);
    EXPECT_LT((path.at(1.0).pose - m.centre).norm(), 1e-12);
    EXPECT_LT(path.at(1.0).tangent.norm(), 1e-12);
    EXPECT_THROW(PathSegment::sinusoid(m, 15.0), std::invalid_argument);
    EXPECT_THROW(PathSegment::sinusoid(m, 0.0), std::invalid_argument);
}

Trajectory threeSegments(const SpeedLimits& limits)
{
    Trajectory t;
    t.appendMove(PathSegment::line(Pose(0, 0.7, 0, 0), Pose(0.1, 0.72, 0.0, 0.0)), limits, 0, 0);
    t.appendHold(2.0, 0, 0);
    t.appendMove(
        PathSegment::line(Pose(0.1, 0.72, 0.0, 0.0), Pose(0.1, 0.72, 0.2, -0.1)), limits, 1, 3);
    return t;
}

TEST(Trajectory, PeakSpeedsReachButNeverExceedTheLimits)
{
    const SpeedLimits limits{0.02, 0.035};
    const Trajectory t = threeSegments(limits);
    double linear = 0.0, angular = 0.0;
    for (double time = 0.0; time <= t.duration(); time += 0.001) {
        const TrajectorySample s = t.sample(time);
        linear = std::max(linear, std::hypot(s.poseRate(0), s.poseRate(1)));
        angular = std::max({angular, std::abs(s.poseRate(2)), std::abs(s.poseRate(3))});
    }
    EXPECT_LE(linear, limits.linear);
    EXPECT_GT(linear, 0.99 * limits.linear);
    EXPECT_LE(angular, limits.angular);
    EXPECT_GT(angular, 0.99 * limits.angular);
    // First move: 0.10198 m at 20 mm/s peak -> T = 1.875 * 0.10198 / 0.02.
    EXPECT_NEAR(t.segments()[0].duration, 1.875 * std::hypot(0.1, 0.02) / 0.02, 1e-2);
}

TEST(Trajectory, RateIsTheDerivativeOfThePoseAndPoseIsContinuous)
{
    const Trajectory t = threeSegments({});
    const double h = 1e-5;
    Pose previous = t.sample(0.0).pose;
    for (double time = 0.013; time < t.duration(); time += 0.05) {
        const TrajectorySample s = t.sample(time);
        const Pose difference =
            genu::test::centralDifference([&](double v) { return t.sample(v).pose; }, time, 1.0, h);
        EXPECT_TRUE(genu::test::matrixNear(s.poseRate, difference, 1e-8)) << time;
        EXPECT_LT((s.pose - previous).cwiseAbs().maxCoeff(), 0.05 * 0.035 + 1e-12);
        previous = s.pose;
    }
    // Across the joints of the segments, no jump.
    for (const Segment& segment : t.segments()) {
        const Pose before = t.sample(segment.startTime - 1e-9).pose;
        const Pose after = t.sample(segment.startTime + 1e-9).pose;
        EXPECT_LT((after - before).cwiseAbs().maxCoeff(), 1e-9);
    }
}

TEST(Trajectory, SampleReportsStageRepetitionHoldAndEnd)
{
    const Trajectory t = threeSegments({});
    const double holdStart = t.segments()[1].startTime;
    const TrajectorySample hold = t.sample(holdStart + 1.0);
    EXPECT_TRUE(hold.holding);
    EXPECT_EQ(hold.segment, 1);
    EXPECT_EQ(hold.poseRate.norm(), 0.0);
    EXPECT_TRUE(hold.pose.isApprox(Pose(0.1, 0.72, 0.0, 0.0)));
    const TrajectorySample last = t.sample(t.duration() - 0.5);
    EXPECT_EQ(last.stage, 1);
    EXPECT_EQ(last.repetition, 3);
    EXPECT_FALSE(last.holding);
    const TrajectorySample after = t.sample(t.duration() + 5.0);
    EXPECT_TRUE(after.finished);
    EXPECT_TRUE(after.pose.isApprox(t.endPose()));
    EXPECT_EQ(after.poseRate.norm(), 0.0);
    const TrajectorySample before = t.sample(-1.0);
    EXPECT_TRUE(before.pose.isApprox(t.startPose()));
    EXPECT_EQ(before.poseRate.norm(), 0.0);
}

TEST(Trajectory, RejectsADiscontinuousSegmentAndAHoldWithoutPose)
{
    Trajectory t;
    EXPECT_THROW(t.appendHold(1.0, 0, 0), std::invalid_argument);
    t.appendMove(PathSegment::line(Pose(0, 0.7, 0, 0), Pose(0.1, 0.7, 0, 0)), {}, 0, 0);
    EXPECT_THROW(
        t.appendMove(PathSegment::line(Pose(0.1, 0.71, 0, 0), Pose(0, 0.7, 0, 0)), {}, 0, 0),
        std::invalid_argument);
    EXPECT_THROW(t.appendHold(-1.0, 0, 0), std::invalid_argument);
    EXPECT_THROW(
        t.appendMove(PathSegment::line(Pose(0.1, 0.7, 0, 0), Pose(0, 0.7, 0, 0)), {0.0, 0.1}, 0, 0),
        std::invalid_argument);
}

TEST(Trajectory, SampleAndActuatorReferenceDoNotAllocate)
{
    const Trajectory t = threeSegments({});
    const genu::model::Geometry g = genu::model::defaultRobotDescription().geometry;
    double sum = 0.0;
    {
        genu::test::AllocationGuard guard;
        for (double time = 0.0; time < t.duration(); time += 0.01) {
            const TrajectorySample s = t.sample(time);
            sum += actuatorReference(g, s.pose, s.poseRate).q.sum();
        }
        EXPECT_EQ(guard.allocations(), 0u);
    }
    EXPECT_GT(sum, 0.0);
}

TEST(ActuatorReference, VelocityIsTheDerivativeOfTheLengths)
{
    const Trajectory t = threeSegments({});
    const genu::model::Geometry g = genu::model::defaultRobotDescription().geometry;
    const double h = 1e-5;
    for (double time = 0.3; time < t.duration(); time += 0.4) {
        const TrajectorySample s = t.sample(time);
        const ActuatorReference r = actuatorReference(g, s.pose, s.poseRate);
        const Eigen::Vector4d difference = genu::test::centralDifference(
            [&](double v) { return genu::model::actuatorLengths(g, t.sample(v).pose); }, time, 1.0,
            h);
        EXPECT_TRUE(genu::test::matrixNear(r.qDot, difference, 1e-8)) << time;
        EXPECT_LT((r.q - genu::model::actuatorLengths(g, s.pose)).norm(), 1e-15);
    }
}

} // namespace
