// Every fault the twin can inject, end to end: the twin (hardware/sim_robot), the worker on the
// virtual clock and the ControlLoop (controller with RLS, safety supervisor) running the payload
// experiment's path. For each fault: the supervisor's state and fault, the worker event raised, the
// forces commanded afterwards (the supervisor's hold, or zero with the drives disabled), and for
// the faults the robot recovers from, a recovery that re-plans from the measured pose without a
// jump to the stale reference. (The supervisor's own rules on synthetic inputs: tests/core/safety.)

#include "hardware/control_loop.hpp"

#include "core/control/recursive_least_squares.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/trajectory/protocols.hpp"
#include "hardware/clock.hpp"
#include "hardware/paper_experiment.hpp"
#include "hardware/sim_robot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace {

using namespace genu;
using hardware::EventCode;
using hardware::RobotFault;
using hardware::SimFault;
using hardware::SimFaultKind;
using safety::SafetyFault;
using safety::SafetyState;

constexpr double kPeriod = 0.01;     // s, the control period
constexpr double kFaultTime = 6.0;   // s of twin time: on the path, moving
constexpr int kMaxTicksToTrip = 300; // 3 s

class TwinLoop {
public:
    explicit TwinLoop(const SimFault& fault)
        : description_(hardware::calibratedTwin(model::defaultRobotDescription())),
          scenario_(makeScenario()), model_(control::ReducedModel::fromDescription(description_, 1))
    {
        control::RecursiveLeastSquaresOptions r;
        r.theta0 = Eigen::VectorXd(model_.initialEstimate());
        estimator_.configure(r);
        hardware::SimRobotSettings twin;
        twin.truth = description_;
        twin.integrator = hardware::SimIntegrator::Heun;
        twin.initialPose = scenario_.trajectory.startPose();
        twin.faults.push_back(fault);
        robot_ = std::make_unique<hardware::SimRobot>(twin);
        robot_->configure(kPeriod);
        robot_->activate();
        loop_ = std::make_unique<hardware::ControlLoop>(description_, model_,
            control::controlSettingsFromDescription(description_, description_.paperGains),
            std::vector<control::Estimator*>{&estimator_},
            safety::defaultSupervisorSettings(description_), scenario_.trajectory, kPeriod);
        hardware::WorkerSettings settings;
        settings.periodSeconds = kPeriod;
        worker_ = std::make_unique<hardware::Worker>(*robot_, clock_, *loop_, settings);
        send(hardware::CommandType::Start);
        worker_->begin();
    }

    void send(hardware::CommandType type)
    {
        hardware::Command c;
        c.type = type;
        ASSERT_TRUE(worker_->commands().push(c));
    }

    // One tick; the rings are drained as the GUI and the recorder would.
    void tick()
    {
        worker_->runTicks(1);
        telemetry::Sample s;
        while (worker_->guiSamples().pop(s)) {
            last_ = s;
        }
        while (worker_->recordedSamples().pop(s)) { }
        hardware::Event e;
        while (worker_->events().pop(e)) {
            events_.push_back(e);
        }
    }

    void runUntilTwinTime(double t)
    {
        while (robot_->time() < t - 1e-9) {
            tick();
        }
    }

    // Ticks until the supervisor latches a fault (at most kMaxTicksToTrip).
    bool runUntilFault()
    {
        for (int k = 0; k < kMaxTicksToTrip; ++k) {
            tick();
            if (state() == SafetyState::Fault) {
                return true;
            }
        }
        return false;
    }

    bool raised(EventCode code, std::int64_t value) const
    {
        return std::any_of(events_.begin(), events_.end(),
            [&](const hardware::Event& e) { return e.code == code && e.value == value; });
    }
    bool raised(EventCode code) const
    {
        return std::any_of(events_.begin(), events_.end(),
            [&](const hardware::Event& e) { return e.code == code; });
    }

    SafetyState state() const { return loop_->supervisor().state(); }
    SafetyFault fault() const { return loop_->supervisor().fault(); }
    const safety::SupervisorOutput& supervision() const { return loop_->lastSupervision(); }
    const hardware::ControlLoop& loop() const { return *loop_; }
    hardware::SimRobot& robot() { return *robot_; }
    const model::RobotDescription& description() const { return description_; }
    const telemetry::Sample& lastSample() const { return last_; }
    model::ActuatorVector measuredQ() const { return model::ActuatorVector(last_.q.data()); }
    model::ActuatorVector measuredQDot() const { return model::ActuatorVector(last_.qDot.data()); }

private:
    static trajectory::Scenario makeScenario()
    {
        trajectory::PaperExperimentParameters p;
        p.centre = hardware::paperExperimentCentre();
        return trajectory::paperExperiment(p);
    }

    model::RobotDescription description_;
    trajectory::Scenario scenario_;
    control::ReducedModel model_;
    control::RecursiveLeastSquares estimator_;
    std::unique_ptr<hardware::SimRobot> robot_;
    std::unique_ptr<hardware::ControlLoop> loop_;
    hardware::VirtualClock clock_;
    std::unique_ptr<hardware::Worker> worker_;
    std::vector<hardware::Event> events_;
    telemetry::Sample last_;
};

SimFault faultAt(SimFaultKind kind, int actuator, bool reported)
{
    SimFault f;
    f.kind = kind;
    f.time = kFaultTime;
    f.actuator = actuator;
    f.reported = reported;
    return f;
}

// On the path and moving when the fault comes.
void runToTheFault(TwinLoop& rig)
{
    rig.runUntilTwinTime(kFaultTime - 0.5);
    ASSERT_EQ(rig.state(), SafetyState::Running);
    ASSERT_FALSE(rig.raised(EventCode::SafetyLimit));
}

// Drives off after a fault: zero force for the next ticks, the twin on its brakes, and
// acknowledging and resuming refused while the cause is still there.
void expectDrivesOffAndRecoveryRefused(TwinLoop& rig, int ticks)
{
    EXPECT_FALSE(rig.supervision().drivesEnabled);
    for (int k = 0; k < ticks; ++k) {
        rig.tick();
        ASSERT_EQ(rig.state(), SafetyState::Fault);
        EXPECT_FALSE(rig.supervision().drivesEnabled);
        EXPECT_EQ(rig.supervision().tau, model::ActuatorVector::Zero());
    }
    EXPECT_TRUE(rig.robot().brakesApplied());
    EXPECT_EQ(rig.robot().appliedForce(), model::ActuatorVector::Zero());
    rig.send(hardware::CommandType::Acknowledge);
    rig.send(hardware::CommandType::Resume);
    for (int k = 0; k < 10; ++k) {
        rig.tick();
    }
    EXPECT_EQ(rig.state(), SafetyState::Fault);
    EXPECT_TRUE(rig.raised(EventCode::CommandRefused));
    EXPECT_EQ(rig.supervision().tau, model::ActuatorVector::Zero());
}

// A hardware fault the backend reports: the drives are disabled, the record says so, and
// acknowledging is refused while the backend is still faulted.
void expectDrivesDisabledAndRecoveryRefused(
    TwinLoop& rig, SafetyFault expected, RobotFault robotFault)
{
    ASSERT_TRUE(rig.runUntilFault());
    EXPECT_EQ(rig.fault(), expected);
    EXPECT_TRUE(rig.raised(EventCode::SafetyLimit, static_cast<std::int64_t>(expected)));
    EXPECT_TRUE(rig.raised(EventCode::RobotFault, static_cast<std::int64_t>(robotFault)));
    expectDrivesOffAndRecoveryRefused(rig, 100);
}

// A limit trip: the supervisor's own hold at the pose measured when it tripped, and once the last
// PD push has faded out, tau = G + Kp (q_hold - q) - Kd q_dot (saturated) with the controller's
// gravity, drives enabled.
void expectHoldAtTheTripPose(TwinLoop& rig, int ticks)
{
    const auto blendTicks = static_cast<int>(
        safety::defaultSupervisorSettings(rig.description()).holdBlendSeconds / kPeriod);
    for (int k = 0; k <= blendTicks; ++k) {
        rig.tick();
        ASSERT_EQ(rig.state(), SafetyState::Fault);
        EXPECT_TRUE(rig.supervision().drivesEnabled);
    }
    const model::ActuatorVector holdQ = rig.supervision().reference.q;
    const model::Gains& gains = rig.description().paperGains;
    model::ActuatorVector forceMax;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Drive& d = rig.description().drives[static_cast<std::size_t>(i)];
        forceMax[i] = d.forcePerVolt * d.saturationVolts;
    }
    for (int k = 0; k < ticks; ++k) {
        rig.tick();
        ASSERT_EQ(rig.state(), SafetyState::Fault);
        const safety::SupervisorOutput& out = rig.supervision();
        EXPECT_TRUE(out.drivesEnabled);
        EXPECT_EQ(out.reference.q, holdQ);
        EXPECT_EQ(out.reference.qDot, model::ActuatorVector::Zero());
        const model::ActuatorVector expected =
            (rig.loop().lastControl().gravity + gains.kp.cwiseProduct(holdQ - rig.measuredQ()) -
                gains.kd.cwiseProduct(rig.measuredQDot()))
                .cwiseMax(-forceMax)
                .cwiseMin(forceMax);
        EXPECT_LT((out.tau - expected).cwiseAbs().maxCoeff(), 1e-9) << k;
    }
}

// Recovery re-plans from the measured pose: the first reference is where the robot is, the
// reference never jumps (20 mm/s of transfer is 0.2 mm per tick), the path resumes where the fault
// stopped it, not at a stale point.
void expectRecoveryWithoutAJump(TwinLoop& rig)
{
    const double faultPathTime = rig.loop().supervisor().player().pathTime();
    rig.send(hardware::CommandType::Acknowledge);
    rig.tick();
    ASSERT_EQ(rig.state(), SafetyState::Held);
    rig.send(hardware::CommandType::Resume);
    rig.tick();
    ASSERT_EQ(rig.state(), SafetyState::Transferring);
    EXPECT_LT((rig.supervision().reference.q - rig.measuredQ()).cwiseAbs().maxCoeff(), 2e-4);
    model::ActuatorVector previous = rig.supervision().reference.q;
    double largestStep = 0.0;
    for (int k = 0; k < 1000 && rig.state() != SafetyState::Running; ++k) {
        rig.tick();
        ASSERT_NE(rig.state(), SafetyState::Fault) << safety::safetyFaultName(rig.fault());
        largestStep =
            std::max(largestStep, (rig.supervision().reference.q - previous).cwiseAbs().maxCoeff());
        previous = rig.supervision().reference.q;
    }
    ASSERT_EQ(rig.state(), SafetyState::Running);
    for (int k = 0; k < 300; ++k) {
        rig.tick();
        ASSERT_EQ(rig.state(), SafetyState::Running) << safety::safetyFaultName(rig.fault());
        largestStep =
            std::max(largestStep, (rig.supervision().reference.q - previous).cwiseAbs().maxCoeff());
        previous = rig.supervision().reference.q;
    }
    EXPECT_LT(largestStep, 5e-4);
    EXPECT_GE(rig.loop().supervisor().player().pathTime(), faultPathTime);
}

TEST(ControlLoopFault, ReportedEncoderFreezeDisablesTheDrives)
{
    TwinLoop rig(faultAt(SimFaultKind::EncoderFreeze, 1, true));
    runToTheFault(rig);
    expectDrivesDisabledAndRecoveryRefused(
        rig, SafetyFault::EncoderFault, RobotFault::EncoderFault);
}

TEST(ControlLoopFault, UnreportedEncoderFreezeTripsTheEncoderPlausibilityCheckEarly)
{
    TwinLoop rig(faultAt(SimFaultKind::EncoderFreeze, 1, false));
    runToTheFault(rig);
    rig.runUntilTwinTime(kFaultTime);
    const model::ActuatorVector atFreeze = rig.robot().trueQ();
    ASSERT_TRUE(rig.runUntilFault());
    // q23's drive, blind, pushes harder as its reference moves on while its reading stands still:
    // the supervisor's plausibility check sees it before the platform has gone far (without it, a
    // seeing actuator's speed limit tripped after about 1 s, q23 25 cm away: docs/experiment.md).
    EXPECT_EQ(rig.fault(), SafetyFault::EncoderFrozen) << safety::safetyFaultName(rig.fault());
    const auto& events = rig.supervision().events;
    const auto latched = std::find_if(events.begin(), events.begin() + rig.supervision().eventCount,
        [](const safety::SafetyEvent& e) { return e.code == safety::SafetyEventCode::Fault; });
    ASSERT_NE(latched, events.begin() + rig.supervision().eventCount);
    EXPECT_EQ(latched->index, 1); // q23
    EXPECT_LT(rig.robot().time(), kFaultTime + 0.5);
    EXPECT_LT((rig.robot().trueQ() - atFreeze).cwiseAbs().maxCoeff(), 1e-2); // 6 mm on the twin
    EXPECT_TRUE(
        rig.raised(EventCode::SafetyLimit, static_cast<std::int64_t>(SafetyFault::EncoderFrozen)));
    EXPECT_FALSE(rig.raised(EventCode::RobotFault)); // the backend never noticed
    // A blind actuator cannot be held by position: the supervisor turns the drives off (brakes on)
    // and says it was its decision.
    EXPECT_TRUE(rig.raised(
        EventCode::DrivesDisabled, static_cast<std::int64_t>(SafetyFault::EncoderFrozen)));
    // The counter stays blind: acknowledging and resuming are refused, nothing moves.
    const model::ActuatorVector atTrip = rig.robot().trueQ();
    expectDrivesOffAndRecoveryRefused(rig, 200);
    EXPECT_LT((rig.robot().trueQ() - atTrip).cwiseAbs().maxCoeff(), 1e-3); // on the brakes
}

TEST(ControlLoopFault, EncoderJumpTripsTheSpeedLimitHoldsAndRecoversWithoutAJump)
{
    SimFault jump = faultAt(SimFaultKind::EncoderJump, 2, false);
    jump.counts = 250; // 5 mm in one tick: 0.5 m/s
    TwinLoop rig(jump);
    runToTheFault(rig);
    ASSERT_TRUE(rig.runUntilFault());
    EXPECT_EQ(rig.fault(), SafetyFault::ActuatorSpeed);
    EXPECT_TRUE(
        rig.raised(EventCode::SafetyLimit, static_cast<std::int64_t>(SafetyFault::ActuatorSpeed)));
    const model::ActuatorVector platform = rig.robot().trueQ();
    expectHoldAtTheTripPose(rig, 200);
    EXPECT_LT((rig.robot().trueQ() - platform).cwiseAbs().maxCoeff(), 1e-3);
    expectRecoveryWithoutAJump(rig);
}

TEST(ControlLoopFault, DriveFaultLeavesAllDrivesAtZeroForceOnTheBrakes)
{
    TwinLoop rig(faultAt(SimFaultKind::DriveFault, 3, true));
    runToTheFault(rig);
    expectDrivesDisabledAndRecoveryRefused(rig, SafetyFault::DriveFault, RobotFault::DriveFault);
}

TEST(ControlLoopFault, LostCommandLinkTripsTheCommandTimeoutWithDrivesDisabled)
{
    TwinLoop rig(faultAt(SimFaultKind::CommandTimeout, 0, true));
    runToTheFault(rig);
    expectDrivesDisabledAndRecoveryRefused(
        rig, SafetyFault::CommandTimeout, RobotFault::CommandTimeout);
}

TEST(ControlLoopFault, SuddenExternalForceTripsHoldsAndRecoversWithoutAJumpToTheStaleReference)
{
    SimFault push = faultAt(SimFaultKind::ExternalForce, 0, false);
    push.duration = 0.5;
    push.wrench.force = Eigen::Vector3d(-80.0, 0.0, 0.0); // a knock on the platform, backwards
    TwinLoop rig(push);
    runToTheFault(rig);
    ASSERT_TRUE(rig.runUntilFault());
    // The knock accelerates the platform along its softest direction: the speed limit trips within
    // a few ticks. (40-60 N trip the tracking error later; beyond about 150 N the drives cannot
    // resist the knock at this pose and the hold saturates: docs/experiment.md.)
    EXPECT_EQ(rig.fault(), SafetyFault::ActuatorSpeed);
    EXPECT_LT(rig.robot().time(), kFaultTime + 0.1);
    EXPECT_TRUE(
        rig.raised(EventCode::SafetyLimit, static_cast<std::int64_t>(SafetyFault::ActuatorSpeed)));
    EXPECT_FALSE(rig.raised(EventCode::RobotFault));
    expectHoldAtTheTripPose(rig, 150); // the knock ends while held
    // The hold brings the platform back to where it tripped once the knock has gone.
    EXPECT_LT((rig.robot().trueQ() - rig.supervision().reference.q).cwiseAbs().maxCoeff(), 3e-3);
    expectRecoveryWithoutAJump(rig);
}

} // namespace
