#include "hardware/sim_robot.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/robot_description_loader.hpp"
#include "hardware/clock.hpp"
#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace {

using genu::hardware::RobotFault;
using genu::hardware::RobotStatus;
using genu::hardware::SimFault;
using genu::hardware::SimFaultKind;
using genu::hardware::SimRobot;
using genu::hardware::SimRobotSettings;
using genu::model::ActuatorVector;
using genu::model::Pose;

constexpr double kPeriod = 0.01;

SimRobotSettings restingTwin()
{
    SimRobotSettings s;
    s.truth = genu::model::defaultRobotDescription();
    s.initialPose = Pose(0.02, 0.72, 0.0, 0.0);
    return s;
}

// Commands the twin's own G at its true pose every tick for n ticks.
void holdWithGravity(SimRobot& robot, int n)
{
    for (int k = 0; k < n; ++k) {
        robot.read();
        robot.write(robot.model().gravity(robot.state().pose));
    }
}

TEST(SimRobot, AtRestWithGravityCompensationHoldsStill)
{
    SimRobot robot(restingTwin());
    robot.configure(kPeriod);
    robot.activate();
    const ActuatorVector q0 = robot.trueQ();
    holdWithGravity(robot, 300);
    EXPECT_NEAR(robot.time(), 2.99, 1e-9); // the first read starts the clock
    EXPECT_LT((robot.trueQ() - q0).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_LT(robot.state().poseRate.cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_EQ(robot.substeps(), 10);
}

TEST(SimRobot, WithoutForceItFallsAndWithBrakesItDoesNot)
{
    SimRobot robot(restingTwin());
    robot.configure(kPeriod);
    const ActuatorVector q0 = robot.trueQ();
    for (int k = 0; k < 50; ++k) {
        EXPECT_EQ(robot.read().status, RobotStatus::Inactive);
    }
    EXPECT_TRUE(robot.brakesApplied());
    EXPECT_EQ((robot.trueQ() - q0).cwiseAbs().maxCoeff(), 0.0);
    robot.activate();
    for (int k = 0; k < 5; ++k) {
        robot.read();
        robot.write(ActuatorVector::Zero());
    }
    EXPECT_GT((robot.trueQ() - q0).cwiseAbs().maxCoeff(), 1e-4);
}

// The supervisor's standstill: commanded brakes hold the active twin whatever the force (here
// none at all: the platform would fall) once their engage time has passed, and released they let
// go after their release time; activate() releases them.
TEST(SimRobot, CommandedBrakesHoldTheActivePlatformAfterTheirEngageTimeAndLetGoAfterTheirRelease)
{
    SimRobot robot(restingTwin());
    robot.configure(kPeriod);
    robot.activate();
    const int engageTicks =
        static_cast<int>(std::lround(robot.settings().brakeEngageSeconds / kPeriod));
    ASSERT_GE(engageTicks, 1);
    holdWithGravity(robot, 10);
    robot.setBrakes(true);
    for (int k = 0; k < engageTicks; ++k) {
        EXPECT_FALSE(robot.brakesApplied()) << k;
        robot.read();
        robot.write(robot.model().gravity(robot.state().pose));
    }
    robot.read();
    EXPECT_TRUE(robot.brakesApplied());
    const ActuatorVector q0 = robot.trueQ();
    for (int k = 0; k < 50; ++k) {
        EXPECT_EQ(robot.read().status, RobotStatus::Ok);
        robot.write(ActuatorVector::Zero());
    }
    EXPECT_EQ((robot.trueQ() - q0).cwiseAbs().maxCoeff(), 0.0);
    robot.setBrakes(false);
    robot.read();
    EXPECT_TRUE(robot.brakesApplied()) << "a brake takes its time to let go";
    for (int k = 0; k < engageTicks + 5; ++k) {
        robot.write(ActuatorVector::Zero());
        robot.read();
    }
    EXPECT_FALSE(robot.brakesApplied());
    EXPECT_GT((robot.trueQ() - q0).cwiseAbs().maxCoeff(), 1e-4);
    robot.setBrakes(true);
    robot.deactivate();
    robot.activate();
    EXPECT_FALSE(robot.brakesApplied());
}

TEST(SimRobot, CommandIsSaturatedAndQuantizedByTheDac)
{
    SimRobot robot(restingTwin());
    robot.configure(kPeriod);
    robot.activate();
    robot.read();
    const auto& d = robot.settings().truth.drives;
    const double lsb = 2.0 * d[0].saturationVolts / 4096.0;
    robot.write(ActuatorVector(1000.0, -1000.0, 0.001, 100.0));
    const ActuatorVector v = robot.commandedVolts();
    EXPECT_DOUBLE_EQ(v[0], d[0].saturationVolts - lsb);
    EXPECT_DOUBLE_EQ(v[1], -d[1].saturationVolts);
    EXPECT_EQ(v[2], 0.0); // 0.001 N is far below half a DAC step
    const double code = v[3] / lsb;
    EXPECT_DOUBLE_EQ(code, std::round(code));
    EXPECT_LE(std::abs(v[3] - 100.0 / d[3].forcePerVolt), 0.5 * lsb);
}

TEST(SimRobot, EncodersReportWholeCountsBelowTheTrueLength)
{
    SimRobot robot(restingTwin());
    robot.configure(kPeriod);
    const auto reading = robot.read();
    const ActuatorVector q = robot.trueQ();
    for (int i = 0; i < 4; ++i) {
        const double mpc =
            robot.settings().truth.drives[static_cast<std::size_t>(i)].metresPerCount;
        const double counts = reading.q[i] / mpc;
        EXPECT_NEAR(counts, std::round(counts), 1e-6);
        EXPECT_LE(reading.q[i], q[i] + 1e-12);
        EXPECT_GT(reading.q[i], q[i] - mpc);
    }
}

TEST(SimRobot, CurrentLoopLagsTheCommandByItsTimeConstant)
{
    SimRobot robot(restingTwin());
    robot.configure(kPeriod);
    robot.activate();
    robot.read();
    robot.write(ActuatorVector(50.0, 0.0, 0.0, 0.0));
    robot.read();
    // After 10 steps of 1 ms with T = 0.5 ms the applied force is the command to 1 - exp(-20).
    EXPECT_NEAR(robot.appliedForce()[0],
        robot.commandedVolts()[0] * robot.settings().truth.drives[0].forcePerVolt, 1e-6);
}

TEST(SimRobot, PayloadStepChangesTheHoldingForceByItsWeightThroughTheJacobian)
{
    SimRobotSettings s = restingTwin();
    const double mass = 10.0;
    genu::model::InertialBody payload;
    payload.mass = mass;
    s.payloads.push_back({0.5, payload});
    SimRobot robot(s);
    robot.configure(kPeriod);
    robot.activate();
    const Pose x = robot.state().pose;
    const ActuatorVector gWithout = robot.model().gravity(x);
    holdWithGravity(robot, 100);
    ASSERT_EQ(robot.payloadMass(), mass);
    const ActuatorVector gWith = robot.model().gravity(x);
    // A point mass at P: dU/dX = m g (0, 1, 0, 0), so Delta G = J^-T (0, m g, 0, 0).
    const Eigen::Matrix4d J = genu::model::actuatorJacobian(robot.model().geometry(), x);
    const ActuatorVector expected =
        J.transpose().lu().solve(Pose(0.0, mass * genu::model::kGravity, 0.0, 0.0));
    EXPECT_LT((gWith - gWithout - expected).cwiseAbs().maxCoeff(), 1e-9);
    const ActuatorVector q1 = robot.trueQ();
    holdWithGravity(robot, 200);
    EXPECT_LT((robot.trueQ() - q1).cwiseAbs().maxCoeff(), 1e-4);
}

SimRobot faultedTwin(const SimFault& fault)
{
    SimRobotSettings s = restingTwin();
    s.faults.push_back(fault);
    SimRobot robot(s);
    robot.configure(kPeriod);
    robot.activate();
    return robot;
}

TEST(SimRobot, EncoderFreezeHoldsTheCountAndIsReported)
{
    SimFault f;
    f.kind = SimFaultKind::EncoderFreeze;
    f.time = 0.1;
    f.actuator = 1;
    f.reported = false;
    SimRobot robot = faultedTwin(f);
    ActuatorVector frozen = ActuatorVector::Zero();
    for (int k = 0; k < 30; ++k) {
        const auto r = robot.read();
        // G plus a push on q23: the true length keeps changing.
        robot.write(
            robot.model().gravity(robot.state().pose) + ActuatorVector(0.0, 40.0, 0.0, 0.0));
        if (k == 12) {
            frozen = r.q;
        }
        if (k > 12) {
            EXPECT_EQ(r.q[1], frozen[1]);
            EXPECT_EQ(r.status, RobotStatus::Ok); // unreported: only the readings show it
        }
    }
    EXPECT_GT(std::abs(robot.trueQ()[1] - frozen[1]), 1e-4);

    f.reported = true;
    SimRobot reported = faultedTwin(f);
    for (int k = 0; k < 20; ++k) {
        reported.read();
        reported.write(ActuatorVector::Zero());
    }
    const auto r = reported.read();
    EXPECT_EQ(r.status, RobotStatus::Faulted);
    EXPECT_EQ(r.fault, RobotFault::EncoderFault);
    EXPECT_TRUE(reported.brakesApplied());
}

TEST(SimRobot, EncoderJumpOffsetsTheReadingByItsCounts)
{
    SimFault f;
    f.kind = SimFaultKind::EncoderJump;
    f.time = 0.05;
    f.actuator = 3;
    f.counts = 500;
    f.reported = false;
    SimRobot robot = faultedTwin(f);
    holdWithGravity(robot, 10);
    const auto r = robot.read();
    const double mpc = robot.settings().truth.drives[3].metresPerCount;
    EXPECT_NEAR(r.q[3] - robot.trueQ()[3], 500 * mpc, mpc);
}

TEST(SimRobot, DriveFaultRemovesItsForceAndLatches)
{
    SimFault f;
    f.kind = SimFaultKind::DriveFault;
    f.time = 0.05;
    f.actuator = 2;
    SimRobot robot = faultedTwin(f);
    holdWithGravity(robot, 10);
    const auto r = robot.read();
    EXPECT_EQ(r.fault, RobotFault::DriveFault);
    EXPECT_EQ(robot.fault(), RobotFault::DriveFault);
    EXPECT_LT(std::abs(robot.appliedForce()[2]), 1e-9);
}

TEST(SimRobot, LostCommandsTripTheTimeout)
{
    SimFault f;
    f.kind = SimFaultKind::CommandTimeout;
    f.time = 0.1;
    SimRobot robot = faultedTwin(f);
    // The drives' watchdog is the description's: commands lost from 0.1 s trip it a watchdog later.
    const int watchdogTicks = static_cast<int>(
        std::ceil(genu::model::defaultRobotDescription().watchdogTimeoutSeconds / kPeriod));
    holdWithGravity(robot, 10 + watchdogTicks - 2);
    EXPECT_EQ(robot.fault(), RobotFault::None);
    holdWithGravity(robot, 4);
    EXPECT_EQ(robot.read().fault, RobotFault::CommandTimeout);
    EXPECT_LT(robot.appliedForce().cwiseAbs().maxCoeff(), 1e-9);
}

TEST(SimRobot, SuddenExternalForceMovesTheHeldPlatform)
{
    SimFault f;
    f.kind = SimFaultKind::ExternalForce;
    f.time = 0.5;
    f.duration = 0.2;
    f.wrench.force = Eigen::Vector3d(0.0, 0.0, -300.0);
    SimRobot robot = faultedTwin(f);
    holdWithGravity(robot, 50);
    const ActuatorVector before = robot.trueQ();
    holdWithGravity(robot, 20);
    EXPECT_GT((robot.trueQ() - before).cwiseAbs().maxCoeff(), 1e-3);
    EXPECT_EQ(robot.fault(), RobotFault::None);
}

TEST(SimRobot, ReadAndWriteDoNotAllocate)
{
    SimRobotSettings s = restingTwin();
    s.legPresent = true;
    s.leg.mass = 4.0;
    s.leg.centreOfMass = Eigen::Vector3d(0.1, 0.0, 0.05);
    genu::hardware::ScriptedWrench w;
    w.start = 0.1;
    w.duration = 0.3;
    w.rampSeconds = 0.1;
    w.wrench.force = Eigen::Vector3d(5.0, 0.0, 0.0);
    s.voluntary.push_back(w);
    genu::model::InertialBody payload;
    payload.mass = 5.0;
    s.payloads.push_back({0.2, payload});
    SimFault f;
    f.kind = SimFaultKind::ExternalForce;
    f.time = 0.3;
    f.duration = 0.1;
    s.faults.push_back(f);
    SimRobot robot(s);
    robot.configure(kPeriod);
    robot.activate();
    genu::test::AllocationGuard guard;
    for (int k = 0; k < 60; ++k) {
        const auto r = robot.read();
        robot.write(robot.model().gravity(robot.state().pose) + 0.0 * r.q);
        robot.setHeartbeat((k % 2) == 0);
    }
    EXPECT_EQ(guard.allocations(), 0u);
    EXPECT_EQ(robot.payloadMass(), 5.0);
}

// Without any force the platform falls until the end stops catch it: every actuator stays within a
// few millimetres of its stroke (the platform still moves along what the stopped actuators allow).
TEST(SimRobot, EndStopsCatchAFallAtTheStrokes)
{
    SimRobotSettings s = restingTwin();
    s.integrator = genu::hardware::SimIntegrator::Heun;
    SimRobot robot(s);
    robot.configure(kPeriod);
    robot.activate();
    const auto& strokes = s.truth.limits.strokes;
    bool reachedAStop = false;
    for (int k = 0; k < 500; ++k) {
        robot.read();
        robot.write(ActuatorVector::Zero());
        const ActuatorVector q = robot.trueQ();
        ASSERT_TRUE(q.allFinite());
        for (int i = 0; i < 4; ++i) {
            const auto& stroke = strokes[static_cast<std::size_t>(i)];
            EXPECT_GT(q[i], stroke.min - 5e-3) << i << " at tick " << k;
            EXPECT_LT(q[i], stroke.max + 5e-3) << i << " at tick " << k;
            reachedAStop = reachedAStop || q[i] < stroke.min || q[i] > stroke.max;
        }
    }
    EXPECT_TRUE(reachedAStop);
}

// A knock far beyond what the drives resist (400 N backwards for 2 s against the gravity hold; 6 mm
// deep) pushes the platform onto the end stops, not out of the workspace; released, it stays in it.
TEST(SimRobot, EndStopsKeepAKnockedPlatformInTheWorkspace)
{
    SimFault f;
    f.kind = SimFaultKind::ExternalForce;
    f.time = 0.1;
    f.duration = 2.0;
    f.wrench.force = Eigen::Vector3d(-400.0, 0.0, 0.0);
    SimRobotSettings s = restingTwin();
    s.integrator = genu::hardware::SimIntegrator::Heun;
    s.faults.push_back(f);
    SimRobot robot(s);
    robot.configure(kPeriod);
    robot.activate();
    const auto& strokes = s.truth.limits.strokes;
    double deepest = 0.0;
    for (int k = 0; k < 300; ++k) {
        holdWithGravity(robot, 1);
        const ActuatorVector q = robot.trueQ();
        ASSERT_TRUE(q.allFinite());
        for (int i = 0; i < 4; ++i) {
            const auto& stroke = strokes[static_cast<std::size_t>(i)];
            deepest = std::max(deepest, std::max(stroke.min - q[i], q[i] - stroke.max));
        }
    }
    EXPECT_GT(deepest, 0.0); // it did reach a stop
    EXPECT_LT(deepest, 1e-2);
}

// Following a clock, the twin integrates in whole physics steps to each read's clock time and
// stamps the reading with it; without one it advances a control period per read.
TEST(SimRobot, FollowsItsClockAndStampsEachReading)
{
    genu::hardware::VirtualClock clock(1'000'000'000);
    SimRobotSettings s = restingTwin();
    s.clock = &clock;
    SimRobot robot(s);
    robot.configure(kPeriod);
    robot.activate();
    EXPECT_DOUBLE_EQ(robot.read().sampleTime, 0.0);
    clock.advanceNs(10'000'000);
    EXPECT_NEAR(robot.read().sampleTime, 0.010, 1e-12);
    clock.advanceNs(47'500'000); // a stall: 47 whole steps of 1 ms
    EXPECT_NEAR(robot.read().sampleTime, 0.057, 1e-12);
    EXPECT_NEAR(robot.time(), 0.057, 1e-12);
    clock.advanceNs(100'000); // back to back: no step due yet
    EXPECT_NEAR(robot.read().sampleTime, 0.057, 1e-12);
    clock.advanceNs(2'000'000'000); // far behind: at most kMaxCatchUpSeconds per read
    EXPECT_NEAR(robot.read().sampleTime, 0.057 + SimRobot::kMaxCatchUpSeconds, 1e-9);

    SimRobot paced(restingTwin());
    paced.configure(kPeriod);
    paced.activate();
    EXPECT_DOUBLE_EQ(paced.read().sampleTime, 0.0);
    EXPECT_NEAR(paced.read().sampleTime, 0.01, 1e-12);
    EXPECT_NEAR(paced.read().sampleTime, 0.02, 1e-12);
}

} // namespace
