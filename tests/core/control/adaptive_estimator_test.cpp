#include "core/control/adaptive_estimator.hpp"

#include <gtest/gtest.h>

namespace genu::control {
namespace {

// One tick whose error drives theta up (s1 = e_dot + lambda1 e < 0 with Y = 1).
EstimatorInput pushUp(double dt)
{
    EstimatorInput in;
    in.K_E = EstimatedRegressor::Constant(4, 1, 1.0);
    in.e = Eigen::Vector4d::Constant(-0.01);
    in.e_dot = Eigen::Vector4d::Zero();
    in.dt = dt;
    return in;
}

AdaptiveEstimatorOptions options()
{
    AdaptiveEstimatorOptions o;
    o.theta0 = Eigen::VectorXd::Constant(1, 5.0);
    o.gamma0 = Eigen::MatrixXd::Identity(1, 1) * 100.0;
    o.lambda1 = 1.0;
    return o;
}

// Projection: whatever the error says, theta stays in its box (a mass never beyond what the
// platform can carry, never negative).
TEST(AdaptiveEstimator, ProjectsTheEstimateOntoItsBounds)
{
    AdaptiveEstimatorOptions o = options();
    o.bounds.lower = Eigen::VectorXd::Constant(1, 0.0);
    o.bounds.upper = Eigen::VectorXd::Constant(1, 10.0);
    AdaptiveEstimator adaptive;
    adaptive.configure(o);
    for (int k = 0; k < 1000; ++k) {
        adaptive.step(pushUp(0.01));
        ASSERT_LE(adaptive.estimate()[0], 10.0) << k;
    }
    EXPECT_EQ(adaptive.estimate()[0], 10.0);
    AdaptiveEstimator unbounded;
    unbounded.configure(options());
    for (int k = 0; k < 1000; ++k) {
        unbounded.step(pushUp(0.01));
    }
    EXPECT_GT(unbounded.estimate()[0], 10.0); // the same data without the box runs past it
}

// After a stall one step integrates at most maxStepSeconds, not the whole interruption.
TEST(AdaptiveEstimator, OneStepIntegratesAtMostItsLargestStep)
{
    AdaptiveEstimator capped, regular;
    capped.configure(options());
    regular.configure(options());
    capped.step(pushUp(2.0)); // a 2 s stall
    regular.step(pushUp(options().maxStepSeconds));
    EXPECT_DOUBLE_EQ(capped.estimate()[0], regular.estimate()[0]);
    EXPECT_GT(capped.estimate()[0], 5.0);
}

} // namespace
} // namespace genu::control
