// Offline replay of WLS and RLS over recorded ticks and over a recorded session's samples.
#include "core/control/estimator_replay.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/robot_description_loader.hpp"
#include "tests/support/recorded_samples.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace genu::control {
namespace {

std::vector<telemetry::Sample> recordedSession(const model::RobotDescription& robot,
    const ReducedModel& reduced, double extra, std::size_t count)
{
    test::RecordedSamplesOptions o;
    o.extra = extra;
    o.count = count;
    o.trackingErrorM = 0.002;
    return test::recordedSamples(robot, reduced, o);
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

TEST(EstimatorReplay, SessionReplayWithRlsFindsTheTrueLeg)
{
    const model::RobotDescription robot =
        model::parseRobotDescription(model::builtinRobotDescriptionJson());
    const double extra = 1.5;
    const ReducedModel reduced =
        ReducedModel::forLeg(robot, LegParameterSet::massOnly(), LegLoad{});
    const std::vector<telemetry::Sample> samples = recordedSession(robot, reduced, extra, 3000);
    const double truth = samples.front().thetaHat[0] + extra;
    ReplayEstimatorSettings settings;
    settings.recursiveLeastSquares.initialCovariance = Eigen::MatrixXd::Identity(1, 1);
    const EstimateSeries series =
        replaySession(robot, reduced, model::InertialBody{}, samples, settings);
    ASSERT_EQ(series.t.size(), samples.size());
    ASSERT_EQ(series.theta.size(), samples.size());
    EXPECT_EQ(series.parameterCount, 1);
    EXPECT_EQ(series.t.back(), samples.back().t);
    EXPECT_NEAR(series.theta.back()[0], truth, 2e-3 * std::abs(truth) + 1e-6);
    EXPECT_GT(series.sigma.back()[0], 0.0);
}

TEST(EstimatorReplay, SessionReplayWithWlsStartsFromTheRecordedEstimateAndSolves)
{
    const model::RobotDescription robot =
        model::parseRobotDescription(model::builtinRobotDescriptionJson());
    const ReducedModel reduced = ReducedModel::fromDescription(robot, 1);
    const std::vector<telemetry::Sample> samples = recordedSession(robot, reduced, 2.0, 2000);
    ReplayEstimatorSettings settings;
    settings.kind = EstimatorKind::WindowLeastSquares;
    settings.windowLeastSquares.windowSize = 200;
    settings.windowLeastSquares.conditionThreshold = 1e12;
    const EstimateSeries series =
        replaySession(robot, reduced, model::InertialBody{}, samples, settings);
    ASSERT_EQ(series.theta.size(), samples.size());
    EXPECT_EQ(series.theta.front()[0], samples.front().thetaHat[0]);
    EXPECT_GT(series.counters.solves, 0u);
    EXPECT_NEAR(series.theta.back()[0], samples.front().thetaHat[0] + 2.0, 1e-3);
}

TEST(EstimatorReplay, SessionReplayRefusesAnEmptySession)
{
    const model::RobotDescription robot =
        model::parseRobotDescription(model::builtinRobotDescriptionJson());
    const ReducedModel reduced = ReducedModel::fromDescription(robot, 1);
    EXPECT_THROW(
        replaySession(robot, reduced, model::InertialBody{}, {}, ReplayEstimatorSettings{}),
        std::invalid_argument);
}

} // namespace
} // namespace genu::control
