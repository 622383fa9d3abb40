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

// Every actuator well out of its friction zone: speeds of 20-50 mm/s, the reference moving the same
// way.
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
        in.q_dot[r] = (0.035 + 0.015 * std::sin(t + r)) * (r % 2 == 0 ? 1.0 : -1.0);
    }
    in.dt = 0.01;
    return in;
}

// One tick as the control loop runs it in normal running: the command reaches the drives as it is.
const ControlOutput& tick(Controller& c, const ControlInput& in)
{
    const ControlOutput& out = c.command(in);
    c.learn(out.tau_c, Learning::Learn);
    return c.lastOutput();
}

Eigen::Vector4d modelGravity(const Controller& c, const ControlInput& in)
{
    EstimatedRegressor kE;
    Eigen::Vector4d gNe;
    c.model().split(in.K_G, kE, gNe);
    return kE * c.estimate() + gNe;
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
    const Eigen::Vector4d gravity = modelGravity(c, in);
    const ControlOutput out = tick(c, in);
    const Eigen::Vector4d pd = -(s.kp.cwiseProduct(in.e) + s.kd.cwiseProduct(in.e_dot));
    EXPECT_LT((out.tau_PD - pd).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((out.tau_c - (pd + gravity)).cwiseAbs().maxCoeff(), 1e-9);
    // tau_E = tau_applied - G_NE - F_f (eq. 27): actuator 2 carries the believed friction.
    const double friction = 30.0 * (in.q_dot[1] > 0 ? 1.0 : -1.0) + 100.0 * in.q_dot[1];
    const double kETheta = in.K_G(1, 3) * 14.14;
    EXPECT_NEAR(out.tau_E[1], pd[1] + kETheta - friction, 1e-9);
    EXPECT_NEAR(out.tau_E[0], pd[0] + in.K_G(0, 3) * 14.14, 1e-9);
    EXPECT_FALSE(out.saturated);
}

TEST(Controller, TheEstimatorLearnsFromTheAppliedForceWithoutTheInertialForce)
{
    const ReducedModel model(relevantSet(2), FullGravityParameters::Zero(), 1);
    FixedEstimator fixed;
    fixed.configure({Eigen::VectorXd(model.initialEstimate())});
    Controller c(model, settings(), fixed);
    ControlInput in = inputAt(1);
    in.inertialForce = Eigen::Vector4d(0.5, -1.5, 2.0, 21.0); // what accelerates the robot
    c.command(in);
    // What the supervisor wrote differs from what the controller asked: the estimator sees the
    // former.
    const Eigen::Vector4d applied = c.lastOutput().tau_c + Eigen::Vector4d(3.0, -2.0, 1.0, 5.0);
    c.learn(applied, Learning::Learn);
    Eigen::Vector4d gNe;
    EstimatedRegressor kE;
    model.split(in.K_G, kE, gNe);
    EXPECT_LT(
        (c.lastOutput().tau_E - (applied - gNe - in.inertialForce)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Controller, RowsInTheFrictionZoneTeachNothing)
{
    const ReducedModel model(relevantSet(2), FullGravityParameters::Zero(), 1);
    FixedEstimator fixed;
    fixed.configure({Eigen::VectorXd(model.initialEstimate())});
    Controller c(model, settings(), fixed);
    ControlInput in = inputAt(3);
    in.q_dot[0] = 0.001; // slower than the 3 mm/s zone
    in.q_dot[2] = 0.02;  // moving, but against its reference:
    in.e_dot[2] = 0.05;  //   q_ref_dot = q_dot - e_dot = -30 mm/s
    tick(c, in);
    EXPECT_EQ(c.lastOutput().tau_E[0], 0.0);
    EXPECT_EQ(c.lastOutput().tau_E[2], 0.0);
    EXPECT_NE(c.lastOutput().tau_E[1], 0.0);
    EXPECT_NE(c.lastOutput().tau_E[3], 0.0);
}

TEST(Controller, SaturatesAtTheDriveLimitsAndNeverLearnsFromIt)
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
    RecursiveLeastSquares rls;
    RecursiveLeastSquaresOptions o;
    o.theta0 = Eigen::VectorXd::Zero(1);
    rls.configure(o);
    Controller c(model, s, rls);
    ControlInput in = inputAt(0);
    in.e = Eigen::Vector4d(0.01, -0.01, 1e-5, 0.0);
    in.e_dot.setZero();
    const ControlOutput out = tick(c, in);
    EXPECT_EQ(out.tau_c.head<2>(), Eigen::Vector2d(-1000.0, 1000.0));
    EXPECT_TRUE(out.saturated);
    EXPECT_EQ(c.saturatedTicks(), 1u);
    EXPECT_EQ(rls.counters().steps, 0u);
    EXPECT_EQ(c.learningTicks(), 0u);
}

TEST(Controller, AFrozenTickOrAStaleRegressorTeachesNothing)
{
    const ReducedModel model(relevantSet(8), FullGravityParameters::Zero(), 1);
    RecursiveLeastSquares rls;
    RecursiveLeastSquaresOptions o;
    o.theta0 = Eigen::VectorXd::Zero(1);
    rls.configure(o);
    Controller c(model, settings(), rls);
    ControlInput in = inputAt(5);
    c.learn(c.command(in).tau_c, Learning::Freeze);
    in.regressorCurrent = false;
    c.learn(c.command(in).tau_c, Learning::Learn);
    in = inputAt(6);
    in.K_G(2, 7) = std::nan("");
    c.learn(c.command(in).tau_c, Learning::Learn);
    EXPECT_EQ(rls.counters().steps, 0u);
    EXPECT_EQ(c.estimate()[0], 0.0);
    tick(c, inputAt(7));
    EXPECT_EQ(rls.counters().steps, 1u);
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
        const Eigen::Vector4d expected = modelGravity(c, in);
        const ControlOutput& out = tick(c, in);
        ASSERT_LT((out.gravity - expected).cwiseAbs().maxCoeff(), 1e-9) << "tick " << k;
        ASSERT_EQ(c.estimate()[0], rls.estimate()[0]);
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
    wo.theta0 = Eigen::VectorXd::Zero(1);
    wls.configure(wo);
    FixedEstimator fixed;
    fixed.configure({Eigen::VectorXd::Zero(1)});
    Controller c(model, settings(), rls);
    for (int k = 0; k < 300; ++k) {
        tick(c, inputAt(k));
    }
    const ParameterVector theta = c.estimate();
    ASSERT_GT(std::abs(theta[0]), 1e-3); // RLS moved the estimate
    for (Estimator* next : std::initializer_list<Estimator*>{&wls, &fixed, &rls}) {
        const ControlInput in = inputAt(300);
        const Eigen::Vector4d before = modelGravity(c, in);
        ASSERT_TRUE(c.switchEstimator(*next));
        EXPECT_EQ(c.estimate(), theta);
        EXPECT_EQ(next->estimate(), theta);
        EXPECT_EQ(modelGravity(c, in), before);
    }
    FixedEstimator otherSize;
    otherSize.configure({Eigen::VectorXd::Zero(2)});
    EXPECT_FALSE(c.switchEstimator(otherSize));
    EXPECT_EQ(&c.estimator(), &rls);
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
    ControlOutput out = tick(c, in);
    EXPECT_LT(
        (out.tau_PD + s.kp.cwiseProduct(in.e) + s.kd.cwiseProduct(in.e_dot)).cwiseAbs().maxCoeff(),
        1e-12);
    for (int k = 1; k < 49; ++k) {
        const Eigen::Vector4d kp = c.currentKp();
        EXPECT_LT((kp - (s.kp + (k / 50.0) * (kp2 - s.kp))).cwiseAbs().maxCoeff(), 1e-6);
        tick(c, inputAt(11 + k));
    }
    for (int k = 0; k < 5; ++k) {
        tick(c, inputAt(60 + k));
    }
    EXPECT_EQ(c.currentKp(), kp2);
    EXPECT_EQ(c.currentKd(), kd2);
    in = inputAt(70);
    out = tick(c, in);
    EXPECT_LT(
        (out.tau_PD + kp2.cwiseProduct(in.e) + kd2.cwiseProduct(in.e_dot)).cwiseAbs().maxCoeff(),
        1e-12);
}

// An estimator whose estimate the test sets: what it "learned" is whatever the test says.
class ScriptedEstimator final : public Estimator {
public:
    explicit ScriptedEstimator(double theta0) { theta_.setConstant(1, theta0); }
    EstimatorKind kind() const noexcept override { return EstimatorKind::Fixed; }
    int parameterCount() const noexcept override { return 1; }
    void reset(const ParameterVector& theta0) noexcept override
    {
        theta_ = theta0;
        ++resets;
    }
    void restart(const ParameterVector& theta) noexcept override
    {
        theta_ = theta;
        ++restarts;
    }
    void step(const EstimatorInput&) noexcept override { theta_[0] = next; }
    const ParameterVector& estimate() const noexcept override { return theta_; }
    EstimatorCounters counters() const noexcept override { return {}; }
    double next = 0.0;
    int resets = 0;
    int restarts = 0;

private:
    ParameterVector theta_;
};

TEST(Controller, AFaultFallsBackSmoothlyToTheEstimateTrustedBeforeIt)
{
    const ReducedModel model(relevantSet(8), FullGravityParameters::Zero(), 1);
    ScriptedEstimator scripted(5.0);
    const ControlSettings s = settings(); // trusted 0.5 s before the fault, blended over 0.3 s
    Controller c(model, s, scripted);
    int k = 0;
    scripted.next = 5.0;
    for (; k < 200; ++k) { // 2 s of a steady 5
        tick(c, inputAt(k));
    }
    scripted.next = 9.0; // the cause (a knock) teaches it 9 for 0.2 s before a limit trips
    for (; k < 220; ++k) {
        tick(c, inputAt(k));
    }
    ASSERT_EQ(c.estimate()[0], 9.0);
    c.holdTrustedEstimate();
    ASSERT_TRUE(c.holdingTrustedEstimate());
    double previous = 9.0;
    for (int j = 0; j < 40; ++j, ++k) {
        c.command(inputAt(k));
        c.learn(c.lastOutput().tau_c, Learning::Freeze);
        const double theta = c.estimate()[0];
        EXPECT_LE(theta, previous);                   // on its way back, never past it
        EXPECT_LE(previous - theta, 4.0 / 30 + 1e-9); // a blend over 30 ticks, not a step
        previous = theta;
    }
    EXPECT_EQ(c.estimate()[0], 5.0);
    // Learning resumes from the trusted estimate, not from what the estimator had learned.
    scripted.next = 5.5;
    tick(c, inputAt(k++));
    EXPECT_EQ(scripted.restarts, 1);
    EXPECT_FALSE(c.holdingTrustedEstimate());
    EXPECT_EQ(c.estimate()[0], 5.5);
    EXPECT_EQ(scripted.resets, 0); // a fault never resets the estimate
}

// Ticks from k up to `until` with the scripted estimator teaching `value`; returns until.
int teach(Controller& c, ScriptedEstimator& scripted, double value, int k, int until)
{
    scripted.next = value;
    for (; k < until; ++k) {
        tick(c, inputAt(k));
    }
    return until;
}

TEST(Controller, AFaultWithAKnownCauseFallsBackToTheEstimateFromBeforeThatCause)
{
    const ReducedModel model(relevantSet(8), FullGravityParameters::Zero(), 1);
    const ControlSettings s = settings(); // horizon 0.5 s: snapshots every 0.125 s, 6 s kept
    auto settle = [](Controller& c, int ticks) {
        for (int j = 0; j < ticks; ++j) {
            c.command(inputAt(j));
            c.learn(c.lastOutput().tau_c, Learning::Freeze);
        }
    };
    {
        // A fault the backend reported in this tick's reading taught nothing: keep the estimate.
        ScriptedEstimator scripted(5.0);
        Controller c(model, s, scripted);
        int k = 0;
        for (; k < 200; ++k) {
            scripted.next = 5.0 + 0.01 * k; // still converging
            tick(c, inputAt(k));
        }
        const double now = c.estimate()[0];
        c.holdTrustedEstimate(0.0);
        settle(c, 40);
        EXPECT_EQ(c.estimate()[0], now);
    }
    {
        // A counter that froze unseen 3 s before it was found: from before those 3 s, not the
        // horizon's 0.5 s.
        ScriptedEstimator scripted(5.0);
        Controller c(model, s, scripted);
        const int k = teach(c, scripted, 5.0, 0, 200);
        teach(c, scripted, 7.0, k, 500); // learning from a blind counter
        c.holdTrustedEstimate(3.0);
        settle(c, 40);
        EXPECT_EQ(c.estimate()[0], 5.0);
    }
    {
        // With the drives off nothing applies the estimate: no force to step, so no blend.
        ScriptedEstimator scripted(5.0);
        Controller c(model, s, scripted);
        const int k = teach(c, scripted, 5.0, 0, 200);
        teach(c, scripted, 7.0, k, 300);
        c.holdTrustedEstimate(1.2, EstimateBlend::AtOnce); // the cause 1 s ago
        EXPECT_EQ(c.estimate()[0], 5.0);
    }
}

TEST(Controller, OnlyTheTherapistsResetReturnsToThePrior)
{
    const ReducedModel model(relevantSet(8), FullGravityParameters::Zero(), 2);
    RecursiveLeastSquares rls;
    RecursiveLeastSquaresOptions o;
    o.theta0 = Eigen::VectorXd(model.initialEstimate());
    rls.configure(o);
    Controller c(model, settings(), rls);
    for (int k = 0; k < 20; ++k) {
        tick(c, inputAt(k));
    }
    ASSERT_NE(c.estimate(), model.initialEstimate());
    c.resetEstimate();
    EXPECT_EQ(rls.estimate(), model.initialEstimate());
    EXPECT_EQ(rls.counters().steps, 0u);
    for (int k = 0; k < 40; ++k) {
        c.command(inputAt(20 + k));
        c.learn(c.lastOutput().tau_c, Learning::Freeze);
    }
    EXPECT_EQ(c.estimate(), model.initialEstimate());
}

} // namespace
} // namespace genu::control
