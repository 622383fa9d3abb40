// Offline replay of WLS and RLS over recorded ticks and over a recorded session's samples.
#include "core/control/estimator_replay.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/robot_description_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace genu::control {
namespace {

// A session on CF1 whose true Phi_1 is the model's plus EXTRA: the poses move around home, the
// recorded force is exactly the gravity of the true parameters (a perfectly tracked, slow motion).
std::vector<telemetry::Sample> recordedSession(const model::RobotDescription& robot, double extra, std::size_t count)
{
    const ReducedModel reduced = ReducedModel::fromDescription(robot, 1);
    std::vector<telemetry::Sample> samples(count);
    for (std::size_t k = 0; k < count; ++k) {
        const double t = 0.01 * static_cast<double>(k);
        model::Pose pose = robot.homePose;
        pose[0] += 0.03 * std::sin(0.7 * t);
        pose[1] += 0.02 * std::sin(0.5 * t + 1.0);
        pose[2] += 0.2 * std::sin(0.9 * t);
        pose[3] += 0.1 * std::sin(0.3 * t + 0.5);
        EstimatedRegressor K_E(4, 1);
        Eigen::Vector4d gNe;
        reduced.split(model::gravityRegressor(robot.geometry, pose), K_E, gNe);
        const Eigen::Vector4d tau = K_E * (reduced.initialEstimate()[0] + extra) + gNe;
        telemetry::Sample& s = samples[k];
        s.tick = k;
        s.t = t;
        for (std::size_t i = 0; i < 4; ++i) {
            s.pose[i] = pose[static_cast<Eigen::Index>(i)];
            s.tau[i] = tau[static_cast<Eigen::Index>(i)];
            s.e[i] = 0.002;
            s.qDot[i] = 0.01;
        }
        s.estimatedCount = 1;
        s.thetaHat[0] = reduced.initialEstimate()[0];
    }
    return samples;
}

TEST(EstimatorReplay, StepsEveryTickWithDtFromConsecutiveTimes)
{
    ReplayEstimatorSettings settings;
    const std::unique_ptr<Estimator> rls = makeReplayEstimator(settings, Eigen::VectorXd::Zero(2));
    const std::vector<double> times{0.0, 0.01, 0.03, 0.06};
    std::vector<double> seen;
    replayEstimator(
        *rls, times.size(),
        [&](std::size_t k, EstimatorInput& in) {
            EXPECT_EQ(in.K_E.cols(), 2);
            in.K_E.setOnes();
            in.tau_E.setConstant(3.0);
            return times[k];
        },
        [&](std::size_t k, double t, const Estimator& e) {
            EXPECT_EQ(t, times[k]);
            seen.push_back(t);
            EXPECT_EQ(e.counters().steps, k + 1);
        });
    EXPECT_EQ(seen, times);
}

TEST(EstimatorReplay, RejectsTheFixedEstimatorKind)
{
    ReplayEstimatorSettings settings;
    settings.kind = EstimatorKind::Fixed;
    EXPECT_THROW(makeReplayEstimator(settings, Eigen::VectorXd::Zero(1)), std::invalid_argument);
}

TEST(EstimatorReplay, SessionReplayWithRlsFindsTheTrueFirstMoment)
{
    const model::RobotDescription robot = model::parseRobotDescription(model::builtinRobotDescriptionJson());
    const double extra = 1.5;
    const std::vector<telemetry::Sample> samples = recordedSession(robot, extra, 3000);
    const double truth = samples.front().thetaHat[0] + extra;
    ReplayEstimatorSettings settings;
    settings.recursiveLeastSquares.initialCovariance = Eigen::MatrixXd::Identity(1, 1);
    const EstimateSeries series = replaySession(robot, samples, settings);
    ASSERT_EQ(series.t.size(), samples.size());
    ASSERT_EQ(series.theta.size(), samples.size());
    EXPECT_EQ(series.parameterCount, 1);
    EXPECT_EQ(series.t.back(), samples.back().t);
    EXPECT_NEAR(series.theta.back()[0], truth, 1e-3 * std::abs(truth) + 1e-6);
    EXPECT_GT(series.sigma.back()[0], 0.0);
}

TEST(EstimatorReplay, SessionReplayWithWlsStartsFromTheRecordedEstimateAndSolves)
{
    const model::RobotDescription robot = model::parseRobotDescription(model::builtinRobotDescriptionJson());
    const std::vector<telemetry::Sample> samples = recordedSession(robot, 2.0, 2000);
    ReplayEstimatorSettings settings;
    settings.kind = EstimatorKind::WindowLeastSquares;
    settings.windowLeastSquares.windowSize = 200;
    settings.windowLeastSquares.conditionThreshold = 1e12;
    const EstimateSeries series = replaySession(robot, samples, settings);
    ASSERT_EQ(series.theta.size(), samples.size());
    EXPECT_EQ(series.theta.front()[0], samples.front().thetaHat[0]);
    EXPECT_GT(series.counters.solves, 0u);
    EXPECT_NEAR(series.theta.back()[0], samples.front().thetaHat[0] + 2.0, 1e-6);
}

TEST(EstimatorReplay, SessionReplayRefusesAnEmptySession)
{
    const model::RobotDescription robot = model::parseRobotDescription(model::builtinRobotDescriptionJson());
    EXPECT_THROW(replaySession(robot, {}, ReplayEstimatorSettings{}), std::invalid_argument);
}

} // namespace
} // namespace genu::control
