#include "hardware/control_loop.hpp"

#include "core/control/fixed_estimator.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/trajectory/protocols.hpp"
#include "hardware/clock.hpp"
#include "hardware/sim_robot.hpp"
#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

namespace {

using namespace genu;

TEST(ControlLoop, RunsThePathOnTheTwinWithoutAllocating)
{
    const model::RobotDescription robot = model::defaultRobotDescription();
    const trajectory::Scenario scenario = trajectory::paperExperiment();
    const control::ReducedModel reduced = control::ReducedModel::fromDescription(robot, 1);
    control::FixedEstimator estimator;
    estimator.configure({Eigen::VectorXd(reduced.initialEstimate())});
    hardware::SimRobotSettings twin;
    twin.truth = robot;
    twin.initialPose = scenario.trajectory.startPose();
    hardware::SimRobot sim(twin);
    sim.configure(0.01);
    sim.activate();
    hardware::ControlLoop loop(robot, reduced, control::controlSettingsFromDescription(robot, robot.paperGains),
                               {&estimator}, safety::defaultSupervisorSettings(robot), scenario.trajectory, 0.01);
    hardware::VirtualClock clock;
    hardware::Worker worker(sim, clock, loop);
    hardware::Command start;
    start.type = hardware::CommandType::Start;
    worker.commands().push(start);
    worker.begin();
    worker.runTicks(300); // transfer and onto the path
    ASSERT_EQ(loop.supervisor().state(), safety::SafetyState::Running);
    {
        test::AllocationGuard guard;
        worker.runTicks(300);
        EXPECT_EQ(guard.allocations(), 0u);
    }
    EXPECT_EQ(loop.supervisor().state(), safety::SafetyState::Running);
    EXPECT_TRUE(loop.poseValid());
    EXPECT_LT(loop.lastControl().tau_PD.cwiseAbs().maxCoeff(), 200.0);
}

} // namespace
