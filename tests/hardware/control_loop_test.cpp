#include "hardware/control_loop.hpp"

#include "core/control/fixed_estimator.hpp"
#include "core/control/recursive_least_squares.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/trajectory/protocols.hpp"
#include "hardware/clock.hpp"
#include "hardware/paper_experiment.hpp"
#include "hardware/sim_robot.hpp"
#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

namespace {

using namespace genu;

// The paper experiment's path on the calibrated twin under a fixed estimate, the loop in a worker
// on the virtual clock; guided (at 0 %) with a twin patient who leads when asked.
struct TwinLoop {
    explicit TwinLoop(bool guided)
    {
        estimator.configure({Eigen::VectorXd(reduced.initialEstimate())});
        hardware::SimRobotSettings twin;
        twin.truth = robot;
        twin.initialPose = scenario.trajectory.startPose();
        safety::SupervisorSettings supervision = safety::defaultSupervisorSettings(robot);
        if (guided) {
            twin.paced.path = &scenario.trajectory;
            twin.paced.start = 3.0;
            twin.paced.pathTime = 2.0;
            supervision.guidance.enabled = true;
            supervision.guidance.guidance = 0.0;
        }
        sim = std::make_unique<hardware::SimRobot>(twin);
        sim->configure(0.01);
        sim->activate();
        loop = std::make_unique<hardware::ControlLoop>(robot, reduced,
            control::controlSettingsFromDescription(robot, robot.paperGains),
            std::vector<control::Estimator*>{&estimator}, supervision, scenario.trajectory, 0.01);
        worker = std::make_unique<hardware::Worker>(*sim, clock, *loop);
        hardware::Command start;
        start.type = hardware::CommandType::Start;
        EXPECT_TRUE(worker->commands().push(start));
        worker->begin();
    }

    const model::RobotDescription robot = model::defaultRobotDescription();
    const trajectory::Scenario scenario = trajectory::paperExperiment();
    const control::ReducedModel reduced = control::ReducedModel::fromDescription(robot, 1);
    control::FixedEstimator estimator;
    std::unique_ptr<hardware::SimRobot> sim;
    std::unique_ptr<hardware::ControlLoop> loop;
    hardware::VirtualClock clock;
    std::unique_ptr<hardware::Worker> worker;
};

TEST(ControlLoop, RunsThePathOnTheTwinWithoutAllocating)
{
    TwinLoop t(false);
    t.worker->runTicks(300); // transfer and onto the path
    ASSERT_EQ(t.loop->supervisor().state(), safety::SafetyState::Running);
    {
        test::AllocationGuard guard;
        t.worker->runTicks(300);
        EXPECT_EQ(guard.allocations(), 0u);
    }
    EXPECT_EQ(t.loop->supervisor().state(), safety::SafetyState::Running);
    EXPECT_TRUE(t.loop->poseValid());
    EXPECT_LT(t.loop->lastControl().tau_PD.cwiseAbs().maxCoeff(), 200.0);
}

TEST(ControlLoop, AGuidedExerciseWithAPatientWhoLeadsRunsWithoutAllocating)
{
    TwinLoop t(true);
    t.worker->runTicks(400); // transfer, onto the path, the patient leading from 3 s
    ASSERT_EQ(t.loop->supervisor().state(), safety::SafetyState::Running);
    hardware::Command guidance;
    guidance.type = hardware::CommandType::SetGuidance;
    guidance.guidance = 0.5;
    {
        test::AllocationGuard guard;
        t.worker->runTicks(150);
        const bool queued = t.worker->commands().push(guidance);
        t.worker->runTicks(150);
        EXPECT_EQ(guard.allocations(), 0u);
        EXPECT_TRUE(queued);
    }
    EXPECT_EQ(t.loop->supervisor().state(), safety::SafetyState::Running);
    EXPECT_TRUE(t.sim->pacedPatient().active());
    EXPECT_EQ(t.loop->supervisor().guidance().target(), 0.5);
}

// The ControlLoop with a tick that stalls: after its handler returns, the clock has moved on by
// stallNs, as when the machine preempts the worker for tens of milliseconds. The worker then gives
// up the passed releases and runs the next tick at once and the one after it on the period grid,
// a fraction of a period later.
class StallingHandler final : public hardware::TickHandler {
public:
    StallingHandler(hardware::TickHandler& inner, hardware::VirtualClock& clock)
        : inner_(inner), clock_(clock)
    {
    }
    void onTick(const hardware::TickInput& input, hardware::TickOutput& output) noexcept override
    {
        inner_.onTick(input, output);
        if (input.tick == stallTick) {
            clock_.advanceNs(stallNs);
        }
    }
    std::uint64_t stallTick = UINT64_MAX;
    std::int64_t stallNs = 0;

private:
    hardware::TickHandler& inner_;
    hardware::VirtualClock& clock_;
};

// The worker's real-time runs with the twin (genu-bench WorkerWithTwinJitter): the experiment's
// controller (RLS) and supervisor on its path, the twin following the clock as in a live session,
// or advancing a period per read.
class StalledTwinRun {
public:
    StalledTwinRun(
        double period, bool twinFollowsClock, const std::vector<hardware::SimFault>& faults = {})
        : description_(hardware::calibratedTwin(model::defaultRobotDescription())),
          scenario_(makeScenario()),
          model_(control::ReducedModel::fromDescription(description_, 1)), period_(period)
    {
        control::RecursiveLeastSquaresOptions r;
        r.theta0 = Eigen::VectorXd(model_.initialEstimate());
        estimator_.configure(r);
        hardware::SimRobotSettings twin;
        twin.truth = description_;
        twin.integrator = hardware::SimIntegrator::Heun;
        twin.initialPose = scenario_.trajectory.startPose();
        twin.faults = faults;
        twin.clock = twinFollowsClock ? &clock_ : nullptr;
        robot_ = std::make_unique<hardware::SimRobot>(twin);
        robot_->configure(period);
        robot_->activate();
        loop_ = std::make_unique<hardware::ControlLoop>(description_, model_,
            control::controlSettingsFromDescription(description_, description_.paperGains),
            std::vector<control::Estimator*>{&estimator_},
            safety::defaultSupervisorSettings(description_), scenario_.trajectory, period);
        handler_ = std::make_unique<StallingHandler>(*loop_, clock_);
        hardware::WorkerSettings settings;
        settings.periodSeconds = period;
        worker_ = std::make_unique<hardware::Worker>(*robot_, clock_, *handler_, settings);
        hardware::Command start;
        start.type = hardware::CommandType::Start;
        EXPECT_TRUE(worker_->commands().push(start));
        worker_->begin();
    }

    // Ticks for `seconds` of clock time or until a fault, draining the rings; returns the largest
    // measured |q_dot| (m/s) of the samples.
    double run(double seconds)
    {
        const std::int64_t end = clock_.nowNs() + static_cast<std::int64_t>(seconds * 1e9);
        double fastest = 0.0;
        telemetry::Sample s;
        hardware::Event e;
        while (clock_.nowNs() < end && state() != safety::SafetyState::Fault) {
            worker_->runTicks(1);
            while (worker_->guiSamples().pop(s)) {
                for (double v : s.qDot) {
                    fastest = std::max(fastest, std::abs(v));
                }
            }
            while (worker_->recordedSamples().pop(s)) { }
            while (worker_->events().pop(e)) { }
        }
        return fastest;
    }

    // The next tick stalls the machine for `periods` control periods.
    void stallNextTick(double periods)
    {
        handler_->stallTick = worker_->ticks();
        handler_->stallNs = static_cast<std::int64_t>(periods * period_ * 1e9);
    }

    safety::SafetyState state() const { return loop_->supervisor().state(); }
    safety::SafetyFault fault() const { return loop_->supervisor().fault(); }
    const hardware::Worker& worker() const { return *worker_; }
    const hardware::SimRobot& robot() const { return *robot_; }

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
    double period_;
    hardware::VirtualClock clock_;
    std::unique_ptr<hardware::SimRobot> robot_;
    std::unique_ptr<hardware::ControlLoop> loop_;
    std::unique_ptr<StallingHandler> handler_;
    std::unique_ptr<hardware::Worker> worker_;
};

// A 50 ms stall (4.99 periods at 100 Hz, 49.9 at 1 kHz: the tick after it runs at once and the one
// after that a hundredth of a period later) no longer reads as a speed fault, whether the twin
// follows the clock or advances a period per read. Before the readings were stamped, the second
// tick divided a period's motion by a hundredth of a period and latched an actuator-speed fault.
TEST(ControlLoop, MachineStallIsNoSpeedFault)
{
    for (const double period : {0.01, 0.001}) {
        for (const bool followsClock : {true, false}) {
            SCOPED_TRACE(testing::Message()
                << "period " << period << (followsClock ? " clock" : " per read"));
            StalledTwinRun run(period, followsClock);
            run.run(6.0); // transfer and onto the path, moving
            ASSERT_EQ(run.state(), safety::SafetyState::Running);
            const double before = run.run(1.0);
            for (int k = 0; k < 3; ++k) {
                run.stallNextTick(0.0499 / period);
                const double after = run.run(1.0);
                ASSERT_EQ(run.state(), safety::SafetyState::Running)
                    << safety::safetyFaultName(run.fault());
                // The path's own speeds, not a stall's artefact (the limit is 0.25 m/s and more).
                EXPECT_LT(after, 2.0 * before + 0.005);
            }
            EXPECT_GE(run.worker().statistics().skippedReleases(), 3u);
            if (followsClock) {
                // The twin lived through the stalls: its time is the clock's, to a physics step.
                EXPECT_NEAR(run.robot().time(), 6.0 + 4.0 + 0.0, 2e-3 + period);
            }
        }
    }
}

// A real overspeed through the same stalls still trips: a knock on the platform during the stalled
// interval accelerates it past the speed limit, and the stamped difference measures it.
TEST(ControlLoop, OverspeedAcrossAStallStillTrips)
{
    hardware::SimFault knock;
    knock.kind = hardware::SimFaultKind::ExternalForce;
    knock.time = 6.0;
    knock.duration = 0.5;
    knock.wrench.force = Eigen::Vector3d(-80.0, 0.0, 0.0);
    knock.reported = false;
    for (const bool followsClock : {true, false}) {
        SCOPED_TRACE(followsClock ? "clock" : "per read");
        StalledTwinRun run(0.01, followsClock, {knock});
        run.run(5.99);
        ASSERT_EQ(run.state(), safety::SafetyState::Running);
        run.stallNextTick(4.99);
        run.run(0.5);
        EXPECT_EQ(run.state(), safety::SafetyState::Fault);
        EXPECT_EQ(run.fault(), safety::SafetyFault::ActuatorSpeed)
            << safety::safetyFaultName(run.fault());
    }
}

} // namespace
