// The supervisor closing the loop around the rigid-body model of the robot
// (core/model/dynamic_model): a PD+G controller tracks the supervisor's reference on a plant
// integrated at 1 kHz, so that what the supervisor commands after a fault is seen to hold the
// platform, not only to have the right form.

#include "core/safety/safety_supervisor.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/dynamic_model.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"

#include <gtest/gtest.h>

namespace {

using namespace genu::safety;
using genu::model::ActuatorVector;
using genu::model::Pose;

struct ClosedLoop {
    genu::model::RobotDescription d = genu::model::defaultRobotDescription();
    genu::model::DynamicModel plant{d};
    genu::trajectory::Trajectory trajectory;
    SafetySupervisor supervisor{d, defaultSupervisorSettings(d)};
    genu::model::DynamicState state;
    genu::model::PlatformWrench push;
    double dt = 0.01;

    ClosedLoop()
    {
        const Pose home(0.0, 0.70, 0.0, 0.0);
        trajectory.appendMove(
            genu::trajectory::PathSegment::line(home, Pose(0.06, 0.72, 0.05, 0.0)), {}, 0, 0);
        supervisor.load(trajectory);
        state.pose = home;
    }

    MeasuredState measure() const
    {
        MeasuredState m;
        m.pose = state.pose;
        m.q = genu::model::actuatorLengths(d.geometry, state.pose);
        m.qDot = genu::model::actuatorJacobian(d.geometry, state.pose) * state.poseRate;
        return m;
    }

    const SupervisorOutput& tick(SafetyCommand command = SafetyCommand::None)
    {
        const MeasuredState m = measure();
        const genu::trajectory::Reference& r = supervisor.reference(command, m, dt);
        SupervisorInput in;
        in.measured = m;
        in.gravity = plant.gravity(m.pose);
        in.tau = in.gravity + d.paperGains.kp.cwiseProduct(r.q - m.q) +
            d.paperGains.kd.cwiseProduct(r.qDot - m.qDot);
        const SupervisorOutput& out = supervisor.tick(in);
        for (int k = 0; k < 10; ++k) {
            state = plant.rungeKuttaStep(
                state, out.tau, push, genu::model::FrictionLaw::Smooth, dt / 10);
        }
        return out;
    }
};

TEST(SafetySupervisorDynamics, SuddenPushTripsAndTheHoldKeepsThePlatformWhereItWas)
{
    ClosedLoop loop;
    loop.tick(SafetyCommand::Start);
    for (int k = 0; k < 250; ++k) {
        ASSERT_NE(loop.tick().state, SafetyState::Fault);
    }
    // Someone leans on the platform: 250 N down at P.
    loop.push.force = Eigen::Vector3d(0.0, 0.0, -250.0);
    SafetyFault fault = SafetyFault::None;
    ActuatorVector holdQ = ActuatorVector::Zero();
    for (int k = 0; k < 100 && fault == SafetyFault::None; ++k) {
        const SupervisorOutput& out = loop.tick();
        fault = out.fault;
        holdQ = out.reference.q;
    }
    // This push trips the tracking error (a harder one, 600 N, trips the speed limit first).
    ASSERT_EQ(fault, SafetyFault::TrackingError) << safetyFaultName(fault);
    for (int k = 0; k < 30; ++k) {
        loop.tick();
    }
    loop.push.force.setZero();
    SupervisorOutput last;
    for (int k = 0; k < 300; ++k) {
        last = loop.tick();
    }
    EXPECT_EQ(last.state, SafetyState::Fault);
    EXPECT_TRUE(last.drivesEnabled);
    const MeasuredState m = loop.measure();
    EXPECT_LT(m.qDot.cwiseAbs().maxCoeff(), 1e-3);         // at rest
    EXPECT_LT((m.q - holdQ).cwiseAbs().maxCoeff(), 0.005); // where the fault found it
    // Holding its weight: the forces differ from G by at most the static friction the hold leans
    // on.
    const ActuatorVector offset = (last.tau - loop.plant.gravity(m.pose)).cwiseAbs();
    for (Eigen::Index i = 0; i < 4; ++i) {
        EXPECT_LT(offset(i), loop.d.friction[static_cast<std::size_t>(i)].coulomb + 5.0) << i;
    }
    EXPECT_GT(m.pose(1), 0.6); // still well above the base: the platform did not sag or fall
    EXPECT_EQ(last.reference.q, holdQ);
    // Acknowledged, it holds there; resume re-plans from there and finishes the exercise without a
    // fault.
    ASSERT_EQ(loop.tick(SafetyCommand::Acknowledge).state, SafetyState::Held);
    const SupervisorOutput& recovering = loop.tick(SafetyCommand::Resume);
    EXPECT_EQ(recovering.state, SafetyState::Transferring);
    SafetyState state = SafetyState::Transferring;
    for (int k = 0; k < 3000 && state != SafetyState::Completed; ++k) {
        state = loop.tick().state;
        ASSERT_NE(state, SafetyState::Fault);
    }
    EXPECT_EQ(state, SafetyState::Completed);
    // PD+G against 25 N of Coulomb friction leaves Fc / Kp = 4.3 mm per external actuator.
    const ActuatorVector end =
        genu::model::actuatorLengths(loop.d.geometry, loop.trajectory.endPose());
    EXPECT_LT((loop.measure().q - end).cwiseAbs().maxCoeff(), 0.005);
}

TEST(SafetySupervisorDynamics, DriveFaultLeavesTheDrivesAtZeroForce)
{
    ClosedLoop loop;
    loop.tick(SafetyCommand::Start);
    for (int k = 0; k < 100; ++k) {
        loop.tick();
    }
    const MeasuredState m = loop.measure();
    const genu::trajectory::Reference& r =
        loop.supervisor.reference(SafetyCommand::None, m, loop.dt);
    SupervisorInput in;
    in.measured = m;
    in.gravity = loop.plant.gravity(m.pose);
    in.tau = in.gravity + loop.d.paperGains.kp.cwiseProduct(r.q - m.q);
    in.hardwareFault = HardwareFault::Drive;
    const SupervisorOutput& out = loop.supervisor.tick(in);
    EXPECT_FALSE(out.drivesEnabled);
    EXPECT_EQ(out.tau, ActuatorVector::Zero());
}

} // namespace
