#include "core/control/controller.hpp"
#include "core/control/fixed_estimator.hpp"
#include "core/control/recursive_least_squares.hpp"
#include "core/control/window_least_squares.hpp"

#include <gtest/gtest.h>

namespace genu::control {
namespace {

std::vector<model::RelevantParameter> relevantSet(int count)
{
    std::vector<model::RelevantParameter> set;
    for (int j = 0; j < count; ++j) {
        model::RelevantParameter p;
        p.name = "p" + std::to_string(j);
        p.leading = 4 * j + 3;
        p.terms = {{p.leading, 1.0}};
        p.hasIdentifiedValue = true;
        p.identifiedValue = j == 0 ? 14.14 : 0.2 * j;
        set.push_back(p);
    }
    return set;
}

ControlSettings settings()
{
    ControlSettings s;
    s.kp = Eigen::Vector4d(5800, 5800, 5800, 65000);
    s.kd = Eigen::Vector4d(400, 400, 400, 875);
    s.forceLimit = Eigen::Vector4d::Constant(2000.0);
    s.gainTransitionSeconds = 0.5;
    return s;
}

ControlInput inputAt(int k)
{
    ControlInput in;
    const double t = 0.01 * k;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 36; ++c) {
            in.K_G(r, c) = (c % 4 == 3 ? 8.0 : 0.5) + std::sin(0.5 * t + r + 0.3 * c);
        }
        in.e[r] = 0.003 * std::sin(2.0 * t + r);
        in.e_dot[r] = 0.006 * std::cos(2.0 * t + r);
        in.q_dot[r] = 0.05 * std::sin(t + r);
    }
    in.dt = 0.01;
    return in;
}

Eigen::Vector4d relevantGravity(const Controller& c, const ControlInput& in)
{
    RelevantRegressor kRel;
    c.model().relevantRegressor(in.K_G, kRel);
    return kRel * c.relevantEstimate();
}

TEST(Controller, CommandsThePdLawPlusTheModelGravity)
{
    const ReducedModel model(relevantSet(8), FullGravityParameters::Zero(), 1);
    FixedEstimator fixed;
    fixed.configure({Eigen::VectorXd(model.initialEstimate())});
    ControlSettings s = settings();
    s.friction[1] = {30.0, 100.0, 0.0};
    Controller c(model, s, fixed);
    const ControlInput in = inputAt(7);
    const Eigen::Vector4d gravity = relevantGravity(c, in);
    const ControlOutput out = c.tick(in);
    const Eigen::Vector4d pd = -(s.kp.cwiseProduct(in.e) + s.kd.cwiseProduct(in.e_dot));
    EXPECT_LT((out.tau_PD - pd).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((out.tau_c - (pd + gravity)).cwiseAbs().maxCoeff(), 1e-9);
    // tau_E = tau_PD + K_E theta - F_f (eq. 27): actuator 2 carries the believed friction.
    const double friction = 30.0 * (in.q_dot[1] > 0 ? 1.0 : -1.0) + 100.0 * in.q_dot[1];
    const double kETheta = in.K_G(1, 3) * 14.14;
    EXPECT_NEAR(out.tau_E[1], pd[1] + kETheta - friction, 1e-9);
    EXPECT_NEAR(out.tau_E[0], pd[0] + in.K_G(0, 3) * 14.14, 1e-9);
    EXPECT_FALSE(out.saturated);
}

TEST(Controller, FrictionFeedForwardIsASeparateSetting)
{
    const ReducedModel model(relevantSet(2), FullGravityParameters::Zero(), 1);
    FixedEstimator fixed;
    fixed.configure({Eigen::VectorXd(model.initialEstimate())});
    ControlSettings s = settings();
    for (auto& f : s.friction) {
        f = {20.0, 50.0, 0.01};
    }
    s.frictionLaw = model::FrictionLaw::Smooth;
    Controller without(model, s, fixed);
    s.frictionFeedForward = FrictionFeedForward::On;
    Controller with(model, s, fixed);
    const ControlInput in = inputAt(3);
    const Eigen::Vector4d ff = with.friction(in.q_dot);
    const ControlOutput a = without.tick(in);
    const ControlOutput b = with.tick(in);
    EXPECT_LT((b.tau_c - a.tau_c - ff).cwiseAbs().maxCoeff(), 1e-9);
    // With feed-forward the friction is paid by the command, so tau_E no longer subtracts it.
    EXPECT_LT((b.tau_E - a.tau_E - ff).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_NEAR(ff[0], 20.0 * std::tanh(in.q_dot[0] / 0.01) + 50.0 * in.q_dot[0], 1e-12);
}

TEST(Controller, SaturatesAtTheDriveLimits)
{
    model::RobotDescription robot;
    for (auto& d : robot.drives) {
        d.forcePerVolt = 100.0;
        d.saturationVolts = 10.0;
    }
    robot.paperGains.kp = Eigen::Vector4d::Constant(1e6);
    robot.paperGains.kd = Eigen::Vector4d::Zero();
    const ControlSettings s = controlSettingsFromDescription(robot, robot.paperGains);
    EXPECT_EQ(s.forceLimit, Eigen::Vector4d::Constant(1000.0));
    const ReducedModel model(relevantSet(1), FullGravityParameters::Zero(), 1);
    FixedEstimator fixed;
    fixed.configure({Eigen::VectorXd::Zero(1)});
    Controller c(model, s, fixed);
    ControlInput in;
    in.e = Eigen::Vector4d(0.01, -0.01, 1e-5, 0.0);
    const ControlOutput out = c.tick(in);
    EXPECT_EQ(out.tau_c, Eigen::Vector4d(-1000.0, 1000.0, -10.0, 0.0));
    EXPECT_TRUE(out.saturated);
    EXPECT_EQ(c.saturatedTicks(), 1u);
    EXPECT_EQ(out.tau_E[0], -1e4); // the estimator sees the law's force, before saturation
}

TEST(Controller, CommandsWithTheCurrentEstimateThenUpdatesIt)
{
    const ReducedModel model(relevantSet(8), FullGravityParameters::Zero(), 1);
    RecursiveLeastSquares rls;
    RecursiveLeastSquaresOptions o;
    o.theta0 = Eigen::VectorXd::Zero(1);
    rls.configure(o);
    Controller c(model, settings(), rls);
    for (int k = 0; k < 50; ++k) {
        const ControlInput in = inputAt(k);
        const Eigen::Vector4d expected = relevantGravity(c, in);
        const ParameterVector before = c.relevantEstimate();
        const ControlOutput& out = c.tick(in);
        ASSERT_LT((out.gravity - expected).cwiseAbs().maxCoeff(), 1e-9) << "tick " << k;
        ASSERT_EQ(c.relevantEstimate()[0], rls.estimate()[0]);
        ASSERT_EQ(c.relevantEstimate().tail(7), before.tail(7));
    }
    EXPECT_EQ(rls.counters().steps, 50u);
    EXPECT_NE(rls.estimate()[0], 0.0);
}

TEST(Controller, SwitchingEstimatorsDoesNotBumpTheCommand)
{
    const ReducedModel model(relevantSet(8), FullGravityParameters::Zero(), 1);
    RecursiveLeastSquares rls;
    RecursiveLeastSquaresOptions ro;
    ro.theta0 = Eigen::VectorXd::Zero(1);
    rls.configure(ro);
    WindowLeastSquares wls;
    WindowLeastSquaresOptions wo;
    wo.theta0 = Eigen::VectorXd::Zero(4);
    wls.configure(wo);
    FixedEstimator fixed;
    fixed.configure({Eigen::VectorXd::Zero(2)});
    Controller c(model, settings(), rls);
    for (int k = 0; k < 300; ++k) {
        c.tick(inputAt(k));
    }
    const ParameterVector phi = c.relevantEstimate();
    ASSERT_GT(std::abs(phi[0] - 14.14), 1e-3); // RLS moved the estimate away from Phi_rel
    for (Estimator* next : std::initializer_list<Estimator*>{&wls, &fixed, &rls}) {
        const ControlInput in = inputAt(300);
        const Eigen::Vector4d before = relevantGravity(c, in);
        ASSERT_TRUE(c.switchEstimator(*next));
        EXPECT_EQ(c.relevantEstimate(), phi);
        EXPECT_EQ(next->estimate(), phi.head(next->parameterCount()));
        EXPECT_EQ(relevantGravity(c, in), before);
    }
    FixedEstimator tooMany;
    tooMany.configure({Eigen::VectorXd::Zero(8)});
    const ReducedModel small(relevantSet(2), FullGravityParameters::Zero(), 1);
    Controller c2(small, settings(), rls);
    EXPECT_FALSE(c2.switchEstimator(tooMany));
    EXPECT_EQ(&c2.estimator(), &rls);
}

TEST(Controller, NewGainsRampWithoutAJump)
{
    const ReducedModel model(relevantSet(1), FullGravityParameters::Zero(), 1);
    FixedEstimator fixed;
    fixed.configure({Eigen::VectorXd(model.initialEstimate())});
    const ControlSettings s = settings();
    Controller c(model, s, fixed);
    const Eigen::Vector4d kp2 = 2.0 * s.kp, kd2 = 0.5 * s.kd;
    ASSERT_FALSE(c.setGains(-kp2, kd2));
    ASSERT_TRUE(c.setGains(kp2, kd2));
    // The first tick after the change still uses the old gains; then they move linearly over 0.5 s.
    ControlInput in = inputAt(11);
    ControlOutput out = c.tick(in);
    EXPECT_LT((out.tau_PD + s.kp.cwiseProduct(in.e) + s.kd.cwiseProduct(in.e_dot)).cwiseAbs().maxCoeff(), 1e-12);
    for (int k = 1; k < 49; ++k) {
        const Eigen::Vector4d kp = c.currentKp();
        EXPECT_LT((kp - (s.kp + (k / 50.0) * (kp2 - s.kp))).cwiseAbs().maxCoeff(), 1e-6);
        c.tick(inputAt(11 + k));
    }
    for (int k = 0; k < 5; ++k) {
        c.tick(inputAt(60 + k));
    }
    EXPECT_EQ(c.currentKp(), kp2);
    EXPECT_EQ(c.currentKd(), kd2);
    in = inputAt(70);
    out = c.tick(in);
    EXPECT_LT((out.tau_PD + kp2.cwiseProduct(in.e) + kd2.cwiseProduct(in.e_dot)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Controller, ResetReturnsToTheModelValues)
{
    const ReducedModel model(relevantSet(8), FullGravityParameters::Zero(), 2);
    RecursiveLeastSquares rls;
    RecursiveLeastSquaresOptions o;
    o.theta0 = Eigen::VectorXd::Zero(2);
    rls.configure(o);
    Controller c(model, settings(), rls);
    EXPECT_EQ(c.relevantEstimate()[0], 0.0);
    for (int k = 0; k < 20; ++k) {
        c.tick(inputAt(k));
    }
    c.reset();
    EXPECT_EQ(c.relevantEstimate(), model.relevantValues());
    EXPECT_EQ(rls.estimate(), model.initialEstimate());
    EXPECT_EQ(rls.counters().steps, 0u);
}

} // namespace
} // namespace genu::control
