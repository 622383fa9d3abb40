// The safety supervisor in a guided exercise (path_guidance.hpp): the corridor across the path,
// the tracking-error limit along it, the speed limit in the stall policy, the therapist's commands.

#include "core/safety/safety_supervisor.hpp"

#include "core/model/gravity_regressor.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"

#include <gtest/gtest.h>

namespace {

using namespace genu::safety;
using genu::model::ActuatorVector;
using genu::model::Pose;
using genu::trajectory::PathSegment;
using genu::trajectory::Trajectory;

const Pose kHome(0.0, 0.70, 0.0, 0.0);
const Pose kFar(0.06, 0.70, 0.0, 0.0);

SupervisorSettings guidedAt(const genu::model::RobotDescription& d, double guidance)
{
    SupervisorSettings s = defaultSupervisorSettings(d);
    s.guidance.enabled = true;
    s.guidance.guidance = guidance;
    s.guidance.rampPerSecond = 1e6; // engaged at once: the ramp has its own test
    return s;
}

// A leg that is where the test puts it: on the reference unless moved.
struct Rig {
    genu::model::RobotDescription d = genu::model::defaultRobotDescription();
    genu::model::GravityParameters phi = genu::model::gravityParameters(d.bodies);
    Trajectory trajectory;
    SafetySupervisor supervisor;
    MeasuredState measured;
    double dt = 0.01;

    explicit Rig(const SupervisorSettings& settings) : supervisor(d, settings)
    {
        trajectory.appendMove(PathSegment::line(kHome, kFar), {}, 0, 0);
        trajectory.appendHold(1.0, 0, 0);
        trajectory.appendMove(PathSegment::line(kFar, kHome), {}, 1, 0);
        supervisor.load(trajectory);
        measured.pose = kHome;
        measured.q = genu::model::actuatorLengths(d.geometry, kHome);
        measured.qDot.setZero();
    }

    // One tick with the leg at q (moving at qDot).
    const SupervisorOutput& step(const ActuatorVector& q, const ActuatorVector& qDot,
        SafetyCommand command = SafetyCommand::None)
    {
        measured.q = q;
        measured.qDot = qDot;
        supervisor.reference(command, measured, dt);
        SupervisorInput in;
        in.measured = measured;
        in.gravity = genu::model::gravityForces(d.geometry, phi, measured.pose);
        in.tau = in.gravity;
        return supervisor.tick(in);
    }
    // One tick with the leg on the reference.
    const SupervisorOutput& follow(SafetyCommand command = SafetyCommand::None)
    {
        const genu::trajectory::Reference& r = supervisor.player().reference();
        return step(r.q, r.qDot, command);
    }
    void startAndRunFor(double seconds)
    {
        follow(SafetyCommand::Start);
        for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
            follow();
        }
    }
};

// A unit vector across the path at the reference now.
ActuatorVector acrossThePath(const genu::trajectory::Reference& r)
{
    ActuatorVector v(1.0, -1.0, 0.5, 2.0);
    v -= v.dot(r.qDirection) * r.qDirection;
    return v.normalized();
}

TEST(GuidedSupervisor, ALegThatLeavesTheCorridorIsHeldWhereItIs)
{
    Rig rig(guidedAt(genu::model::defaultRobotDescription(), 0.0));
    rig.startAndRunFor(3.0);
    ASSERT_EQ(rig.supervisor.state(), SafetyState::Running);
    ActuatorVector offset = ActuatorVector::Zero();
    SafetyFault fault = SafetyFault::None;
    double across = 0.0;
    for (int k = 0; k < 200 && fault == SafetyFault::None; ++k) {
        const genu::trajectory::Reference r = rig.supervisor.player().reference();
        offset += 0.0002 * acrossThePath(r); // 20 mm/s across the path
        across = rig.supervisor.guidance().across(offset);
        fault = rig.step(r.q + offset, r.qDot + 0.02 * acrossThePath(r)).fault;
    }
    EXPECT_EQ(fault, SafetyFault::Corridor);
    EXPECT_GT(across, rig.supervisor.settings().guidance.corridorHalfWidth);
    EXPECT_LT(across, rig.supervisor.settings().guidance.corridorHalfWidth + 0.0005);
    EXPECT_EQ(rig.supervisor.state(), SafetyState::Fault);
    EXPECT_EQ(rig.supervisor.player().mode(), genu::trajectory::PlayerMode::Hold);
}

TEST(GuidedSupervisor, APatientWhoLeadsWithinTheSpeedLimitIsFollowedAndOneFasterIsHeld)
{
    Rig rig(guidedAt(genu::model::defaultRobotDescription(), 0.0));
    rig.startAndRunFor(1.5);
    // 2 mm ahead of the reference along the path, the reference keeping up: no limit trips.
    for (int k = 0; k < 100; ++k) {
        const genu::trajectory::Reference r = rig.supervisor.player().reference();
        ASSERT_EQ(rig.step(r.q + 0.002 * r.qDirection, r.qDot).fault, SafetyFault::None) << k;
    }
    EXPECT_GT(rig.supervisor.player().rate(), 1.0); // following the patient
    // Racing away at 10 cm/s along the path, beyond the speed limit: the lead grows until the
    // tracking-error limit along the path holds the leg.
    ActuatorVector lead = 0.002 * rig.supervisor.player().reference().qDirection;
    SafetyFault fault = SafetyFault::None;
    for (int k = 0; k < 300 && fault == SafetyFault::None; ++k) {
        const genu::trajectory::Reference r = rig.supervisor.player().reference();
        lead += 0.001 * r.qDirection;
        fault = rig.step(r.q + lead, r.qDot + 0.1 * r.qDirection).fault;
        EXPECT_LE(rig.supervisor.player().reference().qDot.cwiseAbs().maxCoeff(),
            rig.supervisor.guidance().speedLimit() * (1.0 + 1e-9));
    }
    EXPECT_TRUE(fault == SafetyFault::TrackingError || fault == SafetyFault::ActuatorSpeed)
        << safetyFaultName(fault);
    EXPECT_EQ(rig.supervisor.state(), SafetyState::Fault);
}

TEST(GuidedSupervisor, UnguidedTheSameDriftAcrossThePathIsATrackingError)
{
    Rig rig(defaultSupervisorSettings(genu::model::defaultRobotDescription()));
    rig.startAndRunFor(3.0);
    ActuatorVector offset = ActuatorVector::Zero();
    SafetyFault fault = SafetyFault::None;
    for (int k = 0; k < 200 && fault == SafetyFault::None; ++k) {
        const genu::trajectory::Reference r = rig.supervisor.player().reference();
        offset += 0.0002 * acrossThePath(r);
        fault = rig.step(r.q + offset, r.qDot).fault;
    }
    EXPECT_EQ(fault, SafetyFault::TrackingError);
}

TEST(GuidedSupervisor, TheStallPolicyCountsThePatientsFastestAndPauseStillStopsThePath)
{
    const auto d = genu::model::defaultRobotDescription();
    Rig guided(guidedAt(d, 0.0));
    {
        // A patient may take a path at up to the speed limit: less unguided time is tolerable.
        Trajectory fast;
        fast.appendMove(PathSegment::line(kHome, kFar), {0.08, 0.1}, 0, 0);
        SafetySupervisor guidedFast(d, guidedAt(d, 0.0));
        SafetySupervisor trackedFast(d, defaultSupervisorSettings(d));
        guidedFast.load(fast);
        trackedFast.load(fast);
        EXPECT_NEAR(guidedFast.tolerableInterruption(),
            guidedFast.settings().unguidedDriftMax / guidedFast.guidance().speedLimit(), 1e-12);
        EXPECT_LT(guidedFast.tolerableInterruption(), 0.8 * trackedFast.tolerableInterruption());
    }

    guided.startAndRunFor(1.5);
    for (int k = 0; k < 50; ++k) { // leading a little
        const genu::trajectory::Reference r = guided.supervisor.player().reference();
        guided.step(r.q + 0.001 * r.qDirection, r.qDot);
    }
    const genu::trajectory::Reference r = guided.supervisor.player().reference();
    guided.step(r.q + 0.001 * r.qDirection, r.qDot, SafetyCommand::Pause);
    EXPECT_EQ(guided.supervisor.state(), SafetyState::Pausing);
    for (int k = 0; k < 200 && guided.supervisor.state() == SafetyState::Pausing; ++k) {
        // The patient keeps pushing ahead: the pause is the therapist's, and it wins.
        const genu::trajectory::Reference now = guided.supervisor.player().reference();
        guided.step(now.q + 0.001 * now.qDirection, now.qDot);
    }
    EXPECT_EQ(guided.supervisor.state(), SafetyState::Paused);
    EXPECT_EQ(guided.supervisor.player().rate(), 0.0);
    EXPECT_EQ(guided.supervisor.guidance().guidance(), 1.0); // full guidance while paused
}

TEST(GuidedSupervisor, GuidanceIsSetOnlyInAGuidedExercise)
{
    const auto d = genu::model::defaultRobotDescription();
    Rig guided(guidedAt(d, 0.0));
    EXPECT_TRUE(guided.supervisor.setGuidance(0.6));
    EXPECT_EQ(guided.supervisor.guidance().target(), 0.6);
    Rig tracked(defaultSupervisorSettings(d));
    EXPECT_FALSE(tracked.supervisor.setGuidance(0.6));
    SupervisorSettings bad = guidedAt(d, 0.0);
    bad.guidance.corridorHalfWidth = -1.0;
    EXPECT_THROW(SafetySupervisor(d, bad), std::invalid_argument);
}

} // namespace
