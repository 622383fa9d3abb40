#include "core/safety/safety_supervisor.hpp"

#include "core/model/gravity_regressor.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"
#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace {

using namespace genu::safety;
using genu::model::ActuatorVector;
using genu::model::Pose;
using genu::trajectory::PathSegment;
using genu::trajectory::Trajectory;
namespace telemetry = genu::telemetry;

const Pose kHome(0.0, 0.70, 0.0, 0.0);
const Pose kFar(0.06, 0.70, 0.0, 0.0);

// The defaults without the hold's blend of the last PD push and without its slew limit, so that
// hold forces are exactly G + Kp (q_hold - q) - Kd q_dot (the blend and the slew have their own
// test).
SupervisorSettings unblended(const genu::model::RobotDescription& d)
{
    SupervisorSettings s = defaultSupervisorSettings(d);
    s.holdBlendSeconds = 0.0;
    s.holdSlewRate = 0.0;
    return s;
}

// The supervisor with a robot that follows its reference one tick late (what a well-tuned
// controller on a healthy robot does), a PD+G controller, and switches to inject faults.
struct Rig {
    genu::model::RobotDescription d = genu::model::defaultRobotDescription();
    genu::model::GravityParameters phi = genu::model::gravityParameters(d.bodies);
    Trajectory trajectory;
    SafetySupervisor supervisor{d, unblended(d)};
    MeasuredState measured;
    double dt = 0.01;
    bool follow = true; // the robot follows; false: the encoders freeze
    HardwareFault hardware = HardwareFault::None;
    double interruption = 0.0; // s the loop did not run before the next tick
    ActuatorVector tauOverride = ActuatorVector::Constant(NAN);
    ActuatorVector lastTau = ActuatorVector::Zero();
    ActuatorVector lastGravity = ActuatorVector::Zero();
    ActuatorVector lastMeasuredQ = ActuatorVector::Zero();
    ActuatorVector lastMeasuredQDot = ActuatorVector::Zero();

    Rig() : Rig(genu::model::defaultRobotDescription()) { }

    explicit Rig(genu::model::RobotDescription description)
        : Rig(description, unblended(description))
    {
    }

    Rig(genu::model::RobotDescription description, const SupervisorSettings& settings)
        : d(std::move(description)), supervisor(d, settings)
    {
        trajectory.appendMove(PathSegment::line(kHome, kFar), {}, 0, 0);
        trajectory.appendHold(1.0, 0, 0);
        trajectory.appendMove(PathSegment::line(kFar, kHome), {}, 1, 0);
        supervisor.load(trajectory);
        setMeasured(kHome);
    }

    void setMeasured(const Pose& pose)
    {
        measured.pose = pose;
        measured.q = genu::model::actuatorLengths(d.geometry, pose);
        measured.qDot.setZero();
    }

    const SupervisorOutput& step(SafetyCommand command = SafetyCommand::None)
    {
        // As the control loop calls it: the tick's interval includes the interruption before it.
        const genu::trajectory::Reference& r =
            supervisor.reference(command, measured, dt + interruption);
        SupervisorInput in;
        in.measured = measured;
        in.gravity = genu::model::gravityForces(d.geometry, phi, measured.pose);
        in.tau = in.gravity + d.paperGains.kp.cwiseProduct(r.q - measured.q) +
            d.paperGains.kd.cwiseProduct(r.qDot - measured.qDot);
        if (tauOverride.allFinite()) {
            in.tau = tauOverride;
        }
        in.hardwareFault = hardware;
        in.interruptionSeconds = interruption;
        lastGravity = in.gravity;
        lastMeasuredQ = measured.q;
        lastMeasuredQDot = measured.qDot;
        const SupervisorOutput& out = supervisor.tick(in);
        lastTau = out.tau;
        if (follow) {
            const ActuatorVector previous = measured.q;
            measured.q = out.reference.q;
            measured.qDot = (measured.q - previous) / dt;
            measured.pose = out.reference.pose;
        } else {
            measured.qDot.setZero();
        }
        return out;
    }

    // Runs until the state is reached (at most n ticks); true when reached.
    bool runUntil(SafetyState state, int n = 5000)
    {
        for (int k = 0; k < n; ++k) {
            if (step().state == state) {
                return true;
            }
        }
        return false;
    }

    void startAndRunFor(double seconds)
    {
        step(SafetyCommand::Start);
        for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
            step();
        }
    }
};

bool hasEvent(
    const SupervisorOutput& out, SafetyEventCode code, SafetyFault fault = SafetyFault::None)
{
    for (int i = 0; i < out.eventCount; ++i) {
        const SafetyEvent& e = out.events[static_cast<std::size_t>(i)];
        if (e.code == code && (fault == SafetyFault::None || e.fault == fault)) {
            return true;
        }
    }
    return false;
}

// After a software fault: the supervisor's hold tau = G + Kp (q_hold - q) - Kd q_dot (saturated),
// gravity compensation and damping, not zero.
void expectHoldForces(const Rig& rig, const ActuatorVector& holdQ)
{
    const genu::model::Gains& g = rig.d.paperGains;
    ActuatorVector expected = rig.lastGravity + g.kp.cwiseProduct(holdQ - rig.lastMeasuredQ) -
        g.kd.cwiseProduct(rig.lastMeasuredQDot);
    for (Eigen::Index i = 0; i < 4; ++i) {
        const auto& drive = rig.d.drives[static_cast<std::size_t>(i)];
        const double limit = drive.forcePerVolt * drive.saturationVolts;
        expected(i) = std::clamp(expected(i), -limit, limit);
    }
    EXPECT_GT(rig.lastTau.norm(), 10.0);
    EXPECT_LT((rig.lastTau - expected).cwiseAbs().maxCoeff(), 1e-9)
        << rig.lastTau.transpose() << " vs " << expected.transpose();
}

TEST(SafetySupervisor, RunsAProtocolToCompletionThroughTransferAndStages)
{
    Rig rig;
    const SupervisorOutput& first = rig.step(SafetyCommand::Start);
    EXPECT_EQ(first.state, SafetyState::Transferring);
    EXPECT_TRUE(rig.runUntil(SafetyState::Running));
    int stageChanges = 0;
    for (int k = 0; k < 5000 && rig.supervisor.state() != SafetyState::Completed; ++k) {
        const SupervisorOutput& out = rig.step();
        stageChanges += hasEvent(out, SafetyEventCode::StageChanged) ? 1 : 0;
        EXPECT_EQ(out.flags & telemetry::kFlagFault, 0u);
    }
    EXPECT_EQ(rig.supervisor.state(), SafetyState::Completed);
    EXPECT_EQ(stageChanges, 1); // stage 0 -> 1 (stage 0 was announced on the way into Running)
    EXPECT_LT((rig.measured.pose - kHome).norm(), 1e-9);
    EXPECT_NE(rig.step().flags & telemetry::kFlagHold, 0u);
}

TEST(SafetySupervisor, StopDeceleratesAlongThePathAndHoldsWithGravityCompensation)
{
    Rig rig;
    rig.startAndRunFor(3.0); // mid-way along the first move
    ASSERT_EQ(rig.supervisor.state(), SafetyState::Running);
    const double speedBefore = rig.step().reference.poseRate(0);
    ASSERT_GT(speedBefore, 0.005);
    EXPECT_EQ(rig.step(SafetyCommand::Stop).state, SafetyState::Stopping);
    double previousX = rig.measured.pose(0);
    int ticks = 0;
    while (rig.supervisor.state() == SafetyState::Stopping && ticks < 1000) {
        const SupervisorOutput& out = rig.step();
        ++ticks;
        // Along the path (the line z = 0.70, theta = psi = 0), never backwards, never faster than
        // planned.
        EXPECT_NEAR(out.reference.pose(1), 0.70, 1e-12);
        EXPECT_GE(out.reference.poseRate(0), 0.0);
        EXPECT_LE(out.reference.poseRate(0), 0.020);
        EXPECT_GE(out.reference.pose(0), previousX - 1e-12);
        EXPECT_LT(std::abs(out.reference.pose(0) - previousX), 0.0003); // no jump
        previousX = out.reference.pose(0);
    }
    EXPECT_EQ(rig.supervisor.state(), SafetyState::Stopped);
    EXPECT_LE(ticks, static_cast<int>(1.0 / rig.dt) + 1);
    const SupervisorOutput& held = rig.step();
    EXPECT_EQ(held.reference.poseRate.norm(), 0.0);
    EXPECT_NE(held.flags & telemetry::kFlagHold, 0u);
    EXPECT_LT(
        (rig.lastTau - rig.lastGravity).norm(), 1e-3); // the controller holds: gravity, not zero
    EXPECT_GT(rig.lastTau.norm(), 10.0);
    EXPECT_TRUE(held.drivesEnabled);
}

TEST(SafetySupervisor, PauseHoldsOnThePathAndResumeContinuesWhereItPaused)
{
    Rig rig;
    rig.startAndRunFor(3.0);
    rig.step(SafetyCommand::Pause);
    ASSERT_TRUE(rig.runUntil(SafetyState::Paused, 200));
    const double pausedAt = rig.supervisor.player().pathTime();
    for (int k = 0; k < 300; ++k) {
        EXPECT_EQ(rig.step().state, SafetyState::Paused);
    }
    EXPECT_EQ(rig.supervisor.player().pathTime(), pausedAt);
    EXPECT_EQ(rig.step(SafetyCommand::Resume).state, SafetyState::Running);
    rig.step();
    EXPECT_GT(rig.supervisor.player().pathTime(), pausedAt);
    EXPECT_TRUE(rig.runUntil(SafetyState::Completed));
    // Commands that make no sense here are refused, and say so.
    EXPECT_TRUE(hasEvent(rig.step(SafetyCommand::Pause), SafetyEventCode::CommandRejected));
}

TEST(SafetySupervisor, EmergencyStopActsOnTheSameTickStopsFastAndHolds)
{
    Rig rig;
    rig.startAndRunFor(3.0);
    const SupervisorOutput& out = rig.step(SafetyCommand::EmergencyStop);
    EXPECT_EQ(out.state, SafetyState::EmergencyStopping);
    int ticks = 0;
    while (rig.supervisor.state() == SafetyState::EmergencyStopping && ticks < 1000) {
        rig.step();
        ++ticks;
    }
    EXPECT_EQ(rig.supervisor.state(), SafetyState::EmergencyStopped);
    EXPECT_LE(ticks, static_cast<int>(0.2 / rig.dt) + 1);
    const SupervisorOutput& held = rig.step();
    EXPECT_EQ(held.reference.qDot.norm(), 0.0);
    EXPECT_TRUE(held.drivesEnabled);
    EXPECT_GT(rig.lastTau.norm(), 10.0); // holding the leg, not dropping it
    // Resume alone is refused after an emergency stop; acknowledging holds without moving, and
    // only then does resume re-plan and continue.
    EXPECT_TRUE(hasEvent(rig.step(SafetyCommand::Resume), SafetyEventCode::CommandRejected));
    const ActuatorVector before = rig.measured.q;
    const SupervisorOutput& acknowledged = rig.step(SafetyCommand::Acknowledge);
    EXPECT_EQ(acknowledged.state, SafetyState::Held);
    EXPECT_TRUE(hasEvent(acknowledged, SafetyEventCode::Acknowledged));
    for (int k = 0; k < 100; ++k) {
        const SupervisorOutput& holding = rig.step();
        ASSERT_EQ(holding.state, SafetyState::Held);
        ASSERT_EQ(holding.reference.qDot.norm(), 0.0);
        ASSERT_LT((holding.reference.q - before).cwiseAbs().maxCoeff(), 1e-12);
    }
    EXPECT_EQ(rig.step(SafetyCommand::Resume).state, SafetyState::Transferring);
    EXPECT_TRUE(rig.runUntil(SafetyState::Completed));
}

TEST(SafetySupervisor, EncoderFreezeTripsTheEncoderCheckAndDisablesTheDrives)
{
    Rig rig;
    rig.startAndRunFor(3.0);
    rig.follow = false; // the counters stop changing while the reference moves on
    SafetyState state = SafetyState::Running;
    const SupervisorOutput* out = nullptr;
    for (int k = 0; k < 500 && state != SafetyState::Fault; ++k) {
        out = &rig.step();
        state = out->state;
    }
    ASSERT_EQ(state, SafetyState::Fault);
    // The encoder plausibility check sees the push change while the counters stand still, before
    // the tracking error reaches its limit.
    EXPECT_EQ(out->fault, SafetyFault::EncoderFrozen);
    EXPECT_TRUE(hasEvent(*out, SafetyEventCode::Fault, SafetyFault::EncoderFrozen));
    EXPECT_TRUE(out->latched);
    EXPECT_NE(out->flags & telemetry::kFlagFault, 0u);
    // The cause began when the counter stopped: the estimate to trust is from before that.
    EXPECT_GE(out->causeAgeSeconds, defaultSupervisorSettings(rig.d).encoderFrozenSeconds - 1e-9);
    // A blind actuator cannot be held by position (its push would grow without anything moving):
    // the drives go off, the brakes on, as for a reported encoder fault.
    EXPECT_FALSE(out->drivesEnabled);
    EXPECT_TRUE(hasEvent(*out, SafetyEventCode::DrivesDisabled, SafetyFault::EncoderFrozen));
    EXPECT_EQ(out->tau, ActuatorVector::Zero());
    for (int k = 0; k < 50; ++k) {
        const SupervisorOutput& held = rig.step();
        EXPECT_FALSE(held.drivesEnabled);
        EXPECT_EQ(held.tau, ActuatorVector::Zero());
    }
    // The counter stays blind: acknowledging is refused and nothing moves.
    const SupervisorOutput& acknowledged = rig.step(SafetyCommand::Acknowledge);
    EXPECT_TRUE(hasEvent(acknowledged, SafetyEventCode::CommandRejected));
    EXPECT_EQ(acknowledged.state, SafetyState::Fault);
    EXPECT_FALSE(acknowledged.drivesEnabled);
}

// Held still, a blind actuator's push never changes (its PD sees no error) while the platform
// drifts on it: the other actuators move off the hold while its counter stands still. In a hold
// nothing else moves them, so that is a frozen counter on its own (a relaxed leg drifted 55 mm
// through a pause on the twin before, tripping nothing); every counter moving (a push on the
// platform) is not.
TEST(SafetySupervisor, ACounterStillWhileTheHeldPlatformDriftsIsFrozen)
{
    for (const bool frozen : {true, false}) {
        Rig rig;
        rig.startAndRunFor(3.0);
        rig.step(SafetyCommand::Pause);
        ASSERT_TRUE(rig.runUntil(SafetyState::Paused, 200));
        rig.follow = false;
        for (int k = 0; k < 100; ++k) {
            ASSERT_EQ(rig.step().state, SafetyState::Paused); // held still: nothing to see
        }
        const double rate = 1e-5; // m a tick on each moving actuator: 1 mm/s
        SafetyState state = SafetyState::Paused;
        const SupervisorOutput* out = nullptr;
        int ticks = 0;
        for (; ticks < 150 && state == SafetyState::Paused; ++ticks) {
            for (int i = frozen ? 1 : 0; i < 4; ++i) {
                rig.measured.q(i) += rate;
            }
            out = &rig.step();
            state = out->state;
        }
        if (frozen) {
            ASSERT_EQ(state, SafetyState::Fault);
            EXPECT_EQ(out->fault, SafetyFault::EncoderFrozen);
            EXPECT_FALSE(out->drivesEnabled);
            // Once the others have moved encoderSuspectMotion (1 mm) off the hold, not later.
            EXPECT_LE(ticks, 1e-3 / rate + 2);
        } else {
            EXPECT_EQ(state, SafetyState::Paused) << "every counter moves: no frozen one";
        }
    }
}

TEST(SafetySupervisor, ResumingOffThePathReplansWithoutTrippingTheEncoderCheck)
{
    // The digital twin's calibrated friction (docs/experiment.md): a small Coulomb band, so the
    // check is at its most sensitive.
    genu::model::RobotDescription d = genu::model::defaultRobotDescription();
    for (std::size_t i = 0; i < 4; ++i) {
        d.friction[i].coulomb = i == 3 ? 30.0 : 5.0;
    }
    Rig rig(d);
    rig.startAndRunFor(0.5);
    rig.step(SafetyCommand::Pause);
    ASSERT_TRUE(rig.runUntil(SafetyState::Paused));
    // The robot came to rest 6 mm off the held reference (friction and the gravity model's error
    // against a soft PD) and stays there: a steady push with still counters.
    rig.follow = false;
    Pose sagged = rig.measured.pose;
    sagged(0) += 0.006;
    rig.setMeasured(sagged);
    for (int k = 0; k < 20; ++k) {
        ASSERT_EQ(rig.step().state, SafetyState::Paused);
    }
    // Resuming re-plans from the measured pose: the PD push drops in one tick while nothing moves
    // yet. That is the transfer's own doing, not a frozen counter.
    const ActuatorVector heldPush = rig.lastTau - rig.lastGravity;
    ASSERT_EQ(rig.step(SafetyCommand::Resume).state, SafetyState::Transferring);
    const ActuatorVector transferPush = rig.lastTau - rig.lastGravity;
    // ... by more than the check allows on some actuator (so without the re-plan rule it would
    // trip).
    const SupervisorSettings settings = defaultSupervisorSettings(rig.d);
    bool beyond = false;
    for (std::size_t i = 0; i < 4; ++i) {
        const double allowed =
            settings.encoderFrozenForce + 2.0 * std::abs(rig.d.friction[i].coulomb);
        beyond = beyond ||
            std::abs(heldPush(static_cast<Eigen::Index>(i)) -
                transferPush(static_cast<Eigen::Index>(i))) > allowed;
    }
    ASSERT_TRUE(beyond) << heldPush.transpose() << " -> " << transferPush.transpose();
    for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(rig.step().state, SafetyState::Transferring)
            << safetyFaultName(rig.supervisor.fault());
    }
    rig.follow = true;
    EXPECT_TRUE(rig.runUntil(SafetyState::Completed));
    EXPECT_EQ(rig.supervisor.fault(), SafetyFault::None);
}

TEST(SafetySupervisor, EncoderJumpTripsTheSpeedLimit)
{
    Rig rig;
    rig.startAndRunFor(1.0);
    rig.measured.q(1) += 0.005; // one count burst of 5 mm in a tick: 0.5 m/s
    rig.measured.qDot(1) += 0.005 / rig.dt;
    const SupervisorOutput& out = rig.step();
    EXPECT_EQ(out.state, SafetyState::Fault);
    EXPECT_EQ(out.fault, SafetyFault::ActuatorSpeed);
    ASSERT_TRUE(hasEvent(out, SafetyEventCode::Fault, SafetyFault::ActuatorSpeed));
    EXPECT_EQ(out.events[0].index, 1);
    EXPECT_NEAR(out.events[0].value, 0.5, 0.05);
    EXPECT_EQ(out.events[0].limit, 0.1);
    EXPECT_EQ(out.reference.q, rig.lastMeasuredQ);
    EXPECT_TRUE(out.drivesEnabled);
    EXPECT_GT(rig.lastTau.norm(), 10.0);
}

TEST(SafetySupervisor, DriveFaultDisablesTheDrivesAndSaysSo)
{
    Rig rig;
    rig.startAndRunFor(1.0);
    rig.hardware = HardwareFault::Drive;
    const SupervisorOutput& out = rig.step();
    EXPECT_EQ(out.state, SafetyState::Fault);
    EXPECT_EQ(out.fault, SafetyFault::DriveFault);
    EXPECT_EQ(out.causeAgeSeconds, 0.0); // reported in this tick's reading
    EXPECT_TRUE(hasEvent(out, SafetyEventCode::DrivesDisabled, SafetyFault::DriveFault));
    EXPECT_FALSE(out.drivesEnabled);
    EXPECT_EQ(out.tau.norm(), 0.0);
    // While the backend is faulted, the acknowledgement is refused and resume too; once it is
    // healthy, acknowledging enables the drives into a hold and resume re-plans.
    EXPECT_TRUE(hasEvent(rig.step(SafetyCommand::Acknowledge), SafetyEventCode::CommandRejected));
    EXPECT_TRUE(hasEvent(rig.step(SafetyCommand::Resume), SafetyEventCode::CommandRejected));
    EXPECT_EQ(rig.supervisor.state(), SafetyState::Fault);
    rig.hardware = HardwareFault::None;
    rig.step();
    const SupervisorOutput& acknowledged = rig.step(SafetyCommand::Acknowledge);
    EXPECT_EQ(acknowledged.state, SafetyState::Held);
    EXPECT_TRUE(acknowledged.drivesEnabled);
    EXPECT_EQ(acknowledged.fault, SafetyFault::None);
    EXPECT_EQ(acknowledged.reference.qDot.norm(), 0.0);
    const SupervisorOutput& recovered = rig.step(SafetyCommand::Resume);
    EXPECT_EQ(recovered.state, SafetyState::Transferring);
    EXPECT_TRUE(rig.runUntil(SafetyState::Completed));
}

TEST(SafetySupervisor, CommandTimeoutIsAHardwareFaultWithDrivesDisabled)
{
    Rig rig;
    rig.startAndRunFor(0.5);
    rig.hardware = HardwareFault::CommandTimeout;
    const SupervisorOutput& out = rig.step();
    EXPECT_EQ(out.fault, SafetyFault::CommandTimeout);
    // The link was lost a watchdog's time before the backend noticed.
    EXPECT_EQ(out.causeAgeSeconds, defaultSupervisorSettings(rig.d).watchdogSeconds);
    EXPECT_TRUE(hasEvent(out, SafetyEventCode::DrivesDisabled));
    EXPECT_FALSE(out.drivesEnabled);
    EXPECT_EQ(out.tau.norm(), 0.0);
    EXPECT_EQ(rig.step().tau.norm(), 0.0);
}

TEST(SafetySupervisor, SuddenExternalForceTripsTheTrackingErrorAndHolds)
{
    Rig rig;
    rig.startAndRunFor(1.0);
    // A push moves q13 0.6 mm per tick off its reference: 0.06 m/s, below the speed limit.
    rig.follow = false;
    SafetyFault fault = SafetyFault::None;
    for (int k = 0; k < 100 && fault == SafetyFault::None; ++k) {
        rig.measured.q(0) -= 0.0006;
        rig.measured.qDot(0) = -0.06;
        fault = rig.step().fault;
    }
    EXPECT_EQ(fault, SafetyFault::TrackingError);
    EXPECT_EQ(rig.supervisor.state(), SafetyState::Fault);
    expectHoldForces(rig, rig.lastMeasuredQ);
}

TEST(SafetySupervisor, TheTolerableInterruptionFollowsThePathsSpeedAndTheWatchdog)
{
    Rig rig;
    // The rig's path moves at the clinical 20 mm/s: 2 mm of unguided drift take 0.1 s, under half
    // of the 0.25 s watchdog.
    const double peak = 0.020;
    EXPECT_NEAR(rig.supervisor.tolerableInterruption(), 0.002 / peak, 0.03);
    EXPECT_LE(rig.supervisor.tolerableInterruption(), 0.5 * rig.d.watchdogTimeoutSeconds);
    genu::model::RobotDescription quickWatchdog = genu::model::defaultRobotDescription();
    quickWatchdog.watchdogTimeoutSeconds = 0.06;
    Rig strict(quickWatchdog);
    EXPECT_DOUBLE_EQ(strict.supervisor.tolerableInterruption(), 0.03);
}

TEST(SafetySupervisor, AShortStallIsAnEventAndTheExerciseGoesOn)
{
    Rig rig;
    rig.startAndRunFor(1.0);
    ASSERT_EQ(rig.supervisor.state(), SafetyState::Running);
    for (const double stall : {0.02, 0.06}) {
        rig.interruption = stall;
        const SupervisorOutput& out = rig.step();
        EXPECT_NE(out.flags & telemetry::kFlagDeadlineMissed, 0u);
        EXPECT_EQ(out.state, SafetyState::Running) << stall;
        EXPECT_TRUE(hasEvent(out, SafetyEventCode::StallTolerated)) << stall;
        EXPECT_DOUBLE_EQ(out.events[0].value, stall);
        rig.interruption = 0.0;
        rig.step(); // on time again: the unguided time starts from zero
    }
}

TEST(SafetySupervisor, ALongStallOrShortOnesThatAddUpAreAControlledHold)
{
    Rig rig;
    rig.startAndRunFor(1.0);
    rig.interruption = 0.2;
    const SupervisorOutput& out = rig.step();
    EXPECT_EQ(out.state, SafetyState::Fault);
    EXPECT_EQ(out.fault, SafetyFault::Stall);
    EXPECT_TRUE(out.drivesEnabled); // a hold, not the watchdog's cut
    EXPECT_EQ(out.reference.q, rig.lastMeasuredQ);
    expectHoldForces(rig, rig.lastMeasuredQ);

    Rig repeated;
    repeated.startAndRunFor(1.0);
    repeated.interruption = 0.04;
    EXPECT_EQ(repeated.step().state, SafetyState::Running);
    EXPECT_EQ(repeated.step().state, SafetyState::Running);
    EXPECT_EQ(repeated.step().fault, SafetyFault::Stall); // 120 ms unguided in a row
}

TEST(SafetySupervisor, AStallWhileHoldingStillIsOnlyAnEvent)
{
    Rig rig;
    rig.startAndRunFor(1.0);
    rig.step(SafetyCommand::Pause);
    ASSERT_TRUE(rig.runUntil(SafetyState::Paused));
    rig.interruption = 0.2;
    const SupervisorOutput& out = rig.step();
    EXPECT_EQ(out.state, SafetyState::Paused);
    EXPECT_TRUE(hasEvent(out, SafetyEventCode::StallTolerated));
}

TEST(SafetySupervisor, TheFaultHoldFadesTheLastPushOutInsteadOfSteppingTheForce)
{
    const genu::model::RobotDescription d = genu::model::defaultRobotDescription();
    Rig rig(d, defaultSupervisorSettings(d)); // with the 0.2 s blend
    rig.startAndRunFor(1.0);
    // A push holds q13 8 mm off its reference, against the PD: 46 N of push in the command.
    rig.follow = false;
    for (int k = 0; k < 8; ++k) {
        rig.measured.q(0) -= 0.001;
        rig.step();
    }
    ASSERT_EQ(rig.supervisor.state(), SafetyState::Running);
    const ActuatorVector before = rig.lastTau;
    rig.measured.q(0) -= 0.003; // 11 mm: the tracking error trips
    ASSERT_EQ(rig.step().fault, SafetyFault::TrackingError);
    double largestStep = (rig.lastTau - before).cwiseAbs().maxCoeff();
    ActuatorVector previous = rig.lastTau;
    for (int k = 0; k < 40; ++k) {
        rig.step();
        largestStep = std::max(largestStep, (rig.lastTau - previous).cwiseAbs().maxCoeff());
        previous = rig.lastTau;
    }
    // Without the blend the hold at the measured pose would drop the PD's 60 N in one tick; the
    // hold's slew limit (1000 N/s) caps every tick's change at 10 N whatever the blend leaves.
    EXPECT_LE(largestStep, defaultSupervisorSettings(d).holdSlewRate * rig.dt + 1e-9);
    expectHoldForces(rig, rig.lastMeasuredQ); // faded out: the plain hold
}

TEST(SafetySupervisor, AStallsCatchUpTickStepsTheHoldsForceNoMoreThanAnyOtherTick)
{
    const genu::model::RobotDescription d = genu::model::defaultRobotDescription();
    const SupervisorSettings settings = defaultSupervisorSettings(d);
    Rig rig(d, settings);
    rig.startAndRunFor(1.0);
    rig.follow = false;
    for (int k = 0; k < 8; ++k) { // 8 mm off the reference: 46 N of PD push to fade out
        rig.measured.q(0) -= 0.001;
        rig.step();
    }
    ASSERT_EQ(rig.supervisor.state(), SafetyState::Running);
    ActuatorVector previous = rig.lastTau;
    rig.interruption = 0.2; // a 200 ms stall: a controlled hold
    ASSERT_EQ(rig.step().fault, SafetyFault::Stall);
    rig.interruption = 0.0;
    double largestStep = (rig.lastTau - previous).cwiseAbs().maxCoeff();
    previous = rig.lastTau;
    for (int k = 0; k < 40; ++k) {
        rig.step();
        largestStep = std::max(largestStep, (rig.lastTau - previous).cwiseAbs().maxCoeff());
        previous = rig.lastTau;
    }
    // The slew and the take-over count the loop's periods: the catch-up tick, whose interval is
    // 0.2 s, neither steps 200 N nor uses up the 0.2 s take-over at once.
    EXPECT_LE(largestStep, settings.holdSlewRate * rig.dt + 1e-9);
    expectHoldForces(rig, rig.lastMeasuredQ);
}

TEST(SafetySupervisor, StrokeViolationIsAFault)
{
    Rig rig;
    rig.startAndRunFor(0.5);
    rig.follow = false;
    rig.measured.q(3) = rig.d.limits.strokes[3].max + 1e-4; // the reference is far from it too
    rig.measured.qDot.setZero();
    const SupervisorOutput& out = rig.step();
    EXPECT_EQ(out.fault, SafetyFault::Stroke);
    EXPECT_EQ(out.events[0].index, 3);
    expectHoldForces(rig, rig.lastMeasuredQ);
}

TEST(SafetySupervisor, NearSingularPoseIsAFault)
{
    Rig rig;
    rig.startAndRunFor(0.5);
    rig.follow = false;
    rig.setMeasured(Pose(0.016600, 0.707600, 0.150447, 0.316777));
    // Pretend the reference is there too, so that only the singularity trips.
    SupervisorSettings settings = defaultSupervisorSettings(rig.d);
    settings.trackingErrorMax = 1.0;
    SafetySupervisor supervisor(rig.d, settings);
    supervisor.load(rig.trajectory);
    supervisor.reference(SafetyCommand::None, rig.measured, rig.dt);
    SupervisorInput in;
    in.measured = rig.measured;
    in.gravity = genu::model::gravityForces(rig.d.geometry, rig.phi, rig.measured.pose);
    in.tau = in.gravity;
    const SupervisorOutput& out = supervisor.tick(in);
    EXPECT_EQ(out.fault, SafetyFault::Singularity);
    EXPECT_LT(out.events[0].value, 0.015);
}

TEST(SafetySupervisor, SaturatedCommandsAreClampedAndSustainedSaturationIsAFault)
{
    Rig rig;
    // Moving: a 500 N push on a robot standing still is the encoder plausibility check's case.
    rig.startAndRunFor(1.5);
    rig.tauOverride = ActuatorVector(500.0, 0.0, 0.0, 0.0);
    const SupervisorOutput& first = rig.step();
    EXPECT_NE(first.flags & telemetry::kFlagSaturated, 0u);
    EXPECT_NEAR(first.tau(0), 5.0 * 28.4628, 1e-9);
    EXPECT_EQ(first.state, SafetyState::Running);
    SafetyFault fault = SafetyFault::None;
    int ticks = 1;
    while (fault == SafetyFault::None && ticks < 200) {
        fault = rig.step().fault;
        ++ticks;
    }
    EXPECT_EQ(fault, SafetyFault::ForceSaturation);
    EXPECT_EQ(ticks, 50);
    expectHoldForces(rig, rig.lastMeasuredQ);
}

TEST(SafetySupervisor, RecoveryReplansFromTheMeasuredPoseWithoutAJump)
{
    Rig rig;
    rig.startAndRunFor(1.5);
    rig.follow = false;
    rig.setMeasured(
        rig.measured.pose + Pose(0.0, -0.012, 0.0, 0.0)); // pushed away: a tracking-error fault
    rig.step();
    ASSERT_EQ(rig.supervisor.state(), SafetyState::Fault);
    // The leg settles somewhere else while held; the stale path point is 12 mm away.
    rig.follow = true;
    for (int k = 0; k < 20; ++k) {
        rig.step();
    }
    const ActuatorVector before = rig.measured.q;
    const double faultPathTime = rig.supervisor.player().pathTime();
    EXPECT_TRUE(hasEvent(
        rig.step(SafetyCommand::Resume), SafetyEventCode::CommandRejected)); // acknowledge first
    ASSERT_EQ(rig.step(SafetyCommand::Acknowledge).state, SafetyState::Held);
    const SupervisorOutput& first = rig.step(SafetyCommand::Resume);
    EXPECT_EQ(first.state, SafetyState::Transferring);
    EXPECT_LT(
        (first.reference.q - before).cwiseAbs().maxCoeff(), 1e-5); // starts from where the robot is
    ActuatorVector previous = first.reference.q;
    double largestStep = 0.0;
    while (rig.supervisor.state() != SafetyState::Completed) {
        const SupervisorOutput& out = rig.step();
        largestStep = std::max(largestStep, (out.reference.q - previous).cwiseAbs().maxCoeff());
        previous = out.reference.q;
        ASSERT_NE(out.state, SafetyState::Fault);
    }
    // 20 mm/s at most of P: well under a millimetre per tick everywhere.
    EXPECT_LT(largestStep, 0.0005);
    EXPECT_GT(rig.supervisor.player().pathTime(), faultPathTime);
}

TEST(SafetySupervisor, EventsReadAsOneLine)
{
    SafetyEvent fault;
    fault.code = SafetyEventCode::Fault;
    fault.fault = SafetyFault::TrackingError;
    fault.index = 1;
    fault.value = 0.0104;
    fault.limit = 0.010;
    EXPECT_EQ(describeSafetyEvent(fault), "fault tracking-error on q23: 10.4 mm, limit 10 mm");
    SafetyEvent disabled;
    disabled.code = SafetyEventCode::DrivesDisabled;
    disabled.fault = SafetyFault::DriveFault;
    EXPECT_EQ(describeSafetyEvent(disabled),
        "drives disabled after drive-fault: the leg rests on the brakes");
    SafetyEvent rejected;
    rejected.code = SafetyEventCode::CommandRejected;
    rejected.command = SafetyCommand::Resume;
    rejected.state = SafetyState::EmergencyStopped;
    EXPECT_EQ(describeSafetyEvent(rejected), "command resume refused in state emergency-stopped");
}

TEST(SafetySupervisor, TicksDoNotAllocate)
{
    Rig rig;
    rig.step(SafetyCommand::Start);
    rig.step();
    genu::test::AllocationGuard guard;
    for (int k = 0; k < 150; ++k) {
        rig.step();
    }
    rig.step(SafetyCommand::Pause);
    for (int k = 0; k < 150; ++k) {
        rig.step();
    }
    rig.step(SafetyCommand::Resume);
    rig.step(SafetyCommand::EmergencyStop);
    for (int k = 0; k < 50; ++k) {
        rig.step();
    }
    rig.step(SafetyCommand::Acknowledge);
    rig.step(SafetyCommand::Resume);
    rig.hardware = HardwareFault::Encoder;
    rig.step();
    rig.hardware = HardwareFault::None;
    rig.step();
    rig.step(SafetyCommand::Acknowledge);
    rig.interruption = 0.03;
    rig.step(SafetyCommand::Resume);
    rig.interruption = 0.3;
    rig.step();
    rig.interruption = 0.0;
    for (int k = 0; k < 100; ++k) {
        rig.step();
    }
    EXPECT_EQ(guard.allocations(), 0u);
}

} // namespace

namespace brakes {

const SafetyEvent* brakeEvent(const SupervisorOutput& out)
{
    for (int i = 0; i < out.eventCount; ++i) {
        if (out.events[static_cast<std::size_t>(i)].code == SafetyEventCode::Brakes) {
            return &out.events[static_cast<std::size_t>(i)];
        }
    }
    return nullptr;
}

// A pause's hold brakes plannedSeconds after its reference came to rest, whatever the counters say
// (a counter frozen as the path stopped reads still while its actuator runs away), keeps the
// drives' hold force under the brakes, and releases them in the very tick resume arrives.
TEST(SafetySupervisor, APausedHoldBrakesOnceItsReferenceRestsAndResumeReleasesThem)
{
    Rig rig;
    rig.startAndRunFor(0.5);
    for (int k = 0; k < 50; ++k) {
        ASSERT_FALSE(rig.step().brakesApplied) << "running never brakes";
    }
    rig.step(SafetyCommand::Pause);
    ASSERT_TRUE(rig.runUntil(SafetyState::Paused, 200));
    const double still = rig.supervisor.settings().brakes.plannedSeconds;
    int ticks = 1;
    const SupervisorOutput* out = &rig.step();
    for (; !out->brakesApplied && ticks < 100; ++ticks) {
        out = &rig.step();
    }
    ASSERT_TRUE(out->brakesApplied);
    EXPECT_NEAR(ticks * rig.dt, still, 2 * rig.dt);
    ASSERT_NE(brakeEvent(*out), nullptr);
    EXPECT_EQ(brakeEvent(*out)->value, 1.0);
    EXPECT_TRUE(out->drivesEnabled);
    EXPECT_EQ(out->state, SafetyState::Paused);
    expectHoldForces(rig, rig.lastMeasuredQ); // the drives still hold under the brakes
    for (int k = 0; k < 100; ++k) {
        ASSERT_TRUE(rig.step().brakesApplied);
    }
    const SupervisorOutput& resumed = rig.step(SafetyCommand::Resume);
    EXPECT_NE(resumed.state, SafetyState::Paused);
    EXPECT_FALSE(resumed.brakesApplied);
    ASSERT_NE(brakeEvent(resumed), nullptr);
    EXPECT_EQ(brakeEvent(resumed)->value, 0.0);
}

// A fault's hold pulls the platform back to where it tripped: the brakes wait until every counter
// has settled, then stay on through the acknowledge (which moves nothing), until resume.
TEST(SafetySupervisor, AFaultHoldBrakesOnceTheCountersSettleAndKeepsThemThroughTheAcknowledge)
{
    Rig rig;
    rig.startAndRunFor(1.0);
    rig.follow = false;
    rig.measured.q(0) -= 0.011; // the tracking error trips: the supervisor's own hold
    ASSERT_EQ(rig.step().fault, SafetyFault::TrackingError);
    // Settling: a counter still moving by more than the band keeps the brakes off.
    for (int k = 0; k < 60; ++k) {
        rig.measured.q(0) += 0.0002;
        ASSERT_FALSE(rig.step().brakesApplied) << k;
    }
    int ticks = 0;
    const SupervisorOutput* out = &rig.step();
    for (; !out->brakesApplied && ticks < 100; ++ticks) {
        out = &rig.step();
    }
    ASSERT_TRUE(out->brakesApplied);
    EXPECT_NEAR((ticks + 1) * rig.dt, rig.supervisor.settings().brakes.stillSeconds, 2 * rig.dt);
    EXPECT_TRUE(out->drivesEnabled);
    const SupervisorOutput& acknowledged = rig.step(SafetyCommand::Acknowledge);
    ASSERT_EQ(acknowledged.state, SafetyState::Held);
    EXPECT_TRUE(acknowledged.brakesApplied);
    EXPECT_EQ(brakeEvent(acknowledged), nullptr) << "acknowledge releases nothing";
    EXPECT_FALSE(rig.step(SafetyCommand::Resume).brakesApplied);
}

// Drives off (a frozen counter found): the brakes are the backend's, and said so.
TEST(SafetySupervisor, DrivesOffMeansBrakesOn)
{
    Rig rig;
    rig.startAndRunFor(1.0);
    rig.hardware = HardwareFault::Encoder;
    const SupervisorOutput& out = rig.step();
    EXPECT_FALSE(out.drivesEnabled);
    EXPECT_TRUE(out.brakesApplied);
}

} // namespace brakes
