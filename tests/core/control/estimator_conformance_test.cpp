// One conformance suite over every estimator and the controller (architecture.md, "Tests").
#include "core/control/adaptive_estimator.hpp"
#include "core/control/controller.hpp"
#include "core/control/fixed_estimator.hpp"
#include "core/control/recursive_least_squares.hpp"
#include "core/control/window_least_squares.hpp"
#include "core/control/window_least_squares_direct.hpp"
#include "tests/core/control/estimator_streams.hpp"
#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace genu::control {
namespace {

enum class SubjectKind { Fixed, Adaptive, Wls, WlsDirect, Rls, Controller };

// What the suite needs of a subject: configure with good options, a list of bad configurations, one
// tick and its outputs.
class Subject {
public:
    virtual ~Subject() = default;
    virtual void configure(const Eigen::VectorXd& theta0) = 0;
    virtual std::vector<std::function<void()>> badConfigurations(int ep) = 0;
    virtual void step(const EstimatorInput& in) = 0;
    virtual ParameterVector estimate() const = 0;
    // The PD correction of the last tick (zero vector for a bare estimator: the controller's PD
    // part is what corrects; an estimator "corrects" by moving its estimate).
    virtual Eigen::Vector4d correction() const { return Eigen::Vector4d::Zero(); }
    // Every output of the last tick, for the finiteness check.
    virtual Eigen::VectorXd outputs() const
    {
        const ParameterVector theta = estimate();
        return theta;
    }
};

WindowLeastSquaresOptions wlsOptions(const Eigen::VectorXd& theta0)
{
    WindowLeastSquaresOptions o;
    o.theta0 = theta0;
    o.windowSize = 12;
    return o;
}

template <class Wls> class WlsSubject : public Subject {
public:
    void configure(const Eigen::VectorXd& theta0) override { wls_.configure(wlsOptions(theta0)); }
    std::vector<std::function<void()>> badConfigurations(int ep) override
    {
        const Eigen::VectorXd theta0 = Eigen::VectorXd::Ones(ep);
        auto with = [this, theta0](std::function<void(WindowLeastSquaresOptions&)> change) {
            return [this, theta0, change] {
                WindowLeastSquaresOptions o = wlsOptions(theta0);
                change(o);
                wls_.configure(o);
            };
        };
        return {
            with([ep](WindowLeastSquaresOptions& o) { o.windowSize = ep - 1; }),
            with([](WindowLeastSquaresOptions& o) { o.windowSize = 0; }),
            with([](WindowLeastSquaresOptions& o) { o.errorThreshold = -1e-3; }),
            with([](WindowLeastSquaresOptions& o) { o.convergenceThreshold = -1e-3; }),
            with([](WindowLeastSquaresOptions& o) { o.velocityThreshold = -1e-3; }),
            with([](WindowLeastSquaresOptions& o) { o.conditionThreshold = -400.0; }),
            with([](WindowLeastSquaresOptions& o) { o.conditionThreshold = std::nan(""); }),
            with([](WindowLeastSquaresOptions& o) { o.theta0 = Eigen::VectorXd(); }),
            with([](WindowLeastSquaresOptions& o) { o.theta0 = Eigen::VectorXd::Zero(9); }),
        };
    }
    void step(const EstimatorInput& in) override { wls_.step(in); }
    ParameterVector estimate() const override { return wls_.estimate(); }

private:
    Wls wls_;
};

RecursiveLeastSquaresOptions rlsOptions(const Eigen::VectorXd& theta0)
{
    RecursiveLeastSquaresOptions o;
    o.theta0 = theta0;
    return o;
}

class RlsSubject : public Subject {
public:
    void configure(const Eigen::VectorXd& theta0) override { rls_.configure(rlsOptions(theta0)); }
    std::vector<std::function<void()>> badConfigurations(int ep) override
    {
        const Eigen::VectorXd theta0 = Eigen::VectorXd::Ones(ep);
        auto with = [this, theta0](std::function<void(RecursiveLeastSquaresOptions&)> change) {
            return [this, theta0, change] {
                RecursiveLeastSquaresOptions o = rlsOptions(theta0);
                change(o);
                rls_.configure(o);
            };
        };
        return {
            with([](RecursiveLeastSquaresOptions& o) { o.forgettingFactor = 0.0; }),
            with([](RecursiveLeastSquaresOptions& o) { o.forgettingFactor = 1.0001; }),
            with([](RecursiveLeastSquaresOptions& o) { o.forgettingFactor = -0.5; }),
            with([](RecursiveLeastSquaresOptions& o) { o.varianceThreshold = -1e-3; }),
            with([](RecursiveLeastSquaresOptions& o) {
                o.noiseCovariance = Eigen::Matrix4d::Zero();
            }),
            with([](RecursiveLeastSquaresOptions& o) { o.noiseCovariance(0, 0) = -0.01; }),
            with([](RecursiveLeastSquaresOptions& o) { o.noiseCovariance(0, 1) = 0.005; }),
            with([ep](RecursiveLeastSquaresOptions& o) {
                o.initialCovariance = -Eigen::MatrixXd::Identity(ep, ep);
            }),
            with([ep](RecursiveLeastSquaresOptions& o) {
                o.initialCovariance = Eigen::MatrixXd::Identity(ep + 1, ep + 1);
            }),
            with([](RecursiveLeastSquaresOptions& o) { o.theta0 = Eigen::VectorXd(); }),
            with([](RecursiveLeastSquaresOptions& o) { o.theta0 = Eigen::VectorXd::Zero(9); }),
        };
    }
    void step(const EstimatorInput& in) override { rls_.step(in); }
    ParameterVector estimate() const override { return rls_.estimate(); }
    Eigen::VectorXd outputs() const override
    {
        // Without a band (too little data yet) the uncertainty is empty: the estimate alone.
        const ParameterVector theta = rls_.estimate();
        const ParameterVector sigma = rls_.uncertainty();
        Eigen::VectorXd all(theta.size() + sigma.size());
        all.head(theta.size()) = theta;
        all.tail(sigma.size()) = sigma;
        return all;
    }

private:
    RecursiveLeastSquares rls_;
};

class FixedSubject : public Subject {
public:
    void configure(const Eigen::VectorXd& theta0) override { fixed_.configure({theta0}); }
    std::vector<std::function<void()>> badConfigurations(int) override
    {
        return {
            [this] { fixed_.configure({Eigen::VectorXd()}); },
            [this] { fixed_.configure({Eigen::VectorXd::Zero(9)}); },
            [this] { fixed_.configure({Eigen::VectorXd::Constant(2, std::nan(""))}); },
        };
    }
    void step(const EstimatorInput& in) override { fixed_.step(in); }
    ParameterVector estimate() const override { return fixed_.estimate(); }

private:
    FixedEstimator fixed_;
};

AdaptiveEstimatorOptions adaptiveOptions(const Eigen::VectorXd& theta0)
{
    AdaptiveEstimatorOptions o;
    o.theta0 = theta0;
    o.gamma0 = 0.5 * Eigen::MatrixXd::Identity(theta0.size(), theta0.size());
    o.lambda1 = 2.0;
    return o;
}

class AdaptiveSubject : public Subject {
public:
    void configure(const Eigen::VectorXd& theta0) override
    {
        adaptive_.configure(adaptiveOptions(theta0));
    }
    std::vector<std::function<void()>> badConfigurations(int ep) override
    {
        const Eigen::VectorXd theta0 = Eigen::VectorXd::Ones(ep);
        auto with = [this, theta0](std::function<void(AdaptiveEstimatorOptions&)> change) {
            return [this, theta0, change] {
                AdaptiveEstimatorOptions o = adaptiveOptions(theta0);
                change(o);
                adaptive_.configure(o);
            };
        };
        return {
            with([](AdaptiveEstimatorOptions& o) { o.lambda1 = -1.0; }),
            with([ep](AdaptiveEstimatorOptions& o) {
                o.gamma0 = -Eigen::MatrixXd::Identity(ep, ep);
            }),
            with([ep](AdaptiveEstimatorOptions& o) {
                o.gamma0 = Eigen::MatrixXd::Identity(ep + 1, ep + 1);
            }),
            with([](AdaptiveEstimatorOptions& o) { o.theta0 = Eigen::VectorXd(); }),
            with([ep](AdaptiveEstimatorOptions& o) {
                o.bounds.lower = Eigen::VectorXd::Constant(ep + 1, -1.0);
            }),
            with([ep](AdaptiveEstimatorOptions& o) {
                o.bounds.lower = Eigen::VectorXd::Constant(ep, 2.0);
            }), // theta0 = 1 below it
            with([ep](AdaptiveEstimatorOptions& o) {
                o.bounds.lower = Eigen::VectorXd::Constant(ep, 0.0);
                o.bounds.upper = Eigen::VectorXd::Constant(ep, -1.0);
            }),
            with([](AdaptiveEstimatorOptions& o) { o.maxStepSeconds = 0.0; }),
        };
    }
    void step(const EstimatorInput& in) override { adaptive_.step(in); }
    ParameterVector estimate() const override { return adaptive_.estimate(); }

private:
    AdaptiveEstimator adaptive_;
};

// The controller with an RLS estimator, on a reduced model whose 8 relevant parameters lead with
// K_G columns 35, 34, ...: the test's K_E goes into those columns of K_G, the other K_G columns
// carry the fixed part.
class ControllerSubject : public Subject {
public:
    static std::vector<model::RelevantParameter> relevantSet()
    {
        std::vector<model::RelevantParameter> set;
        for (int j = 0; j < kMaxRelevantParameters; ++j) {
            model::RelevantParameter p;
            p.name = "p" + std::to_string(j);
            p.leading = 35 - 3 * j;
            p.terms = {{p.leading, 1.0}, {p.leading - 1, 0.5}};
            set.push_back(p);
        }
        return set;
    }
    static FullGravityParameters phiG()
    {
        FullGravityParameters phi;
        for (int i = 0; i < 36; ++i) {
            phi[i] = 0.1 * std::sin(1.0 + i);
        }
        return phi;
    }
    static ControlSettings settings()
    {
        ControlSettings s;
        s.kp = Eigen::Vector4d::Constant(5800.0);
        s.kd = Eigen::Vector4d::Constant(400.0);
        s.forceLimit = Eigen::Vector4d::Constant(1e6);
        s.frictionZoneSpeed = 0.0; // the streams' slow ticks teach, as a bare estimator's do
        return s;
    }

    void configure(const Eigen::VectorXd& theta0) override
    {
        const int ep = static_cast<int>(theta0.size());
        // Phi_rel(1:EP) = theta0 through identified values, so that the model is exact.
        std::vector<model::RelevantParameter> set = relevantSet();
        for (int j = 0; j < ep; ++j) {
            set[static_cast<std::size_t>(j)].hasIdentifiedValue = true;
            set[static_cast<std::size_t>(j)].identifiedValue = theta0[j];
        }
        model_ = std::make_unique<ReducedModel>(set, phiG(), ep);
        rls_.configure(rlsOptions(theta0));
        controller_ = std::make_unique<Controller>(*model_, settings(), rls_);
    }
    std::vector<std::function<void()>> badConfigurations(int ep) override
    {
        auto with = [this, ep](std::function<void(ControlSettings&)> change) {
            return [this, ep, change] {
                model_ = std::make_unique<ReducedModel>(relevantSet(), phiG(), ep);
                rls_.configure(rlsOptions(Eigen::VectorXd::Ones(ep)));
                ControlSettings s = settings();
                change(s);
                controller_ = std::make_unique<Controller>(*model_, s, rls_);
            };
        };
        return {
            with([](ControlSettings& s) { s.kp[1] = -1.0; }),
            with([](ControlSettings& s) { s.kd[2] = std::nan(""); }),
            with([](ControlSettings& s) { s.forceLimit[3] = 0.0; }),
            with([](ControlSettings& s) { s.gainTransitionSeconds = -1.0; }),
            with([](ControlSettings& s) { s.friction[0].smoothingVelocity = -1.0; }),
            with([](ControlSettings& s) { s.frictionLaw = model::FrictionLaw::Smooth; }),
            with([](ControlSettings& s) { s.frictionZoneSpeed = -1.0; }),
            with([](ControlSettings& s) { s.trustHorizonSeconds = std::nan(""); }),
            with([](ControlSettings& s) { s.estimateBlendSeconds = -0.1; }),
            [this, ep] {
                std::vector<model::RelevantParameter> set = relevantSet();
                set.resize(static_cast<std::size_t>(ep));
                model_ = std::make_unique<ReducedModel>(set, phiG(), ep);
                rls_.configure(rlsOptions(Eigen::VectorXd::Ones(ep + 1)));
                controller_ = std::make_unique<Controller>(*model_, settings(), rls_);
            },
            [this, ep] { model_ = std::make_unique<ReducedModel>(relevantSet(), phiG(), ep + 9); },
        };
    }
    void step(const EstimatorInput& in) override
    {
        input_.K_G.setZero();
        for (int c = 0; c < 36; ++c) {
            input_.K_G.col(c) = in.K_E.col(0) * std::cos(0.3 * c);
        }
        for (Eigen::Index j = 0; j < in.K_E.cols(); ++j) {
            input_.K_G.col(model_->leadingParameters()[static_cast<std::size_t>(j)]) =
                in.K_E.col(j);
        }
        input_.e = in.e;
        input_.e_dot = in.e_dot;
        input_.q_dot = in.q_dot;
        input_.dt = in.dt;
        if (thetaBefore_.size() != controller_->estimate().size()) {
            thetaBefore_ = controller_->estimate(); // the first step after configure
        }
        // One tick of normal running: the command reaches the drives unchanged and teaches.
        const ControlOutput& out = controller_->command(input_);
        controller_->learn(out.tau_c, Learning::Learn);
        correction_ = out.tau_PD;
        tau_c_ = out.tau_c;
        // The command must be exactly the PD part plus K_E theta_hat + G_NE with the estimate it
        // had.
        EstimatedRegressor K_E;
        Eigen::Vector4d G_NE;
        model_->split(input_.K_G, K_E, G_NE);
        gravityMismatch_ = std::max(
            gravityMismatch_, (out.gravity - K_E * thetaBefore_ - G_NE).cwiseAbs().maxCoeff());
        thetaBefore_ = controller_->estimate();
    }
    ParameterVector estimate() const override { return controller_->estimate(); }
    Eigen::Vector4d correction() const override { return correction_; }
    Eigen::VectorXd outputs() const override
    {
        const ParameterVector theta = controller_->estimate();
        const ParameterVector sigma = controller_->uncertainty(); // empty without a band
        Eigen::VectorXd all(4 + theta.size() + sigma.size());
        all.head(4) = tau_c_;
        all.segment(4, theta.size()) = theta;
        all.tail(sigma.size()) = sigma;
        return all;
    }
    double gravityMismatch() const { return gravityMismatch_; }
    void startChecks()
    {
        thetaBefore_ = controller_->estimate();
        gravityMismatch_ = 0.0;
    }

private:
    std::unique_ptr<ReducedModel> model_;
    RecursiveLeastSquares rls_;
    std::unique_ptr<Controller> controller_;
    ControlInput input_;
    Eigen::Vector4d correction_ = Eigen::Vector4d::Zero();
    Eigen::Vector4d tau_c_ = Eigen::Vector4d::Zero();
    ParameterVector thetaBefore_;
    double gravityMismatch_ = 0.0;
};

std::unique_ptr<Subject> makeSubject(SubjectKind kind)
{
    switch (kind) {
    case SubjectKind::Fixed:
        return std::make_unique<FixedSubject>();
    case SubjectKind::Adaptive:
        return std::make_unique<AdaptiveSubject>();
    case SubjectKind::Wls:
        return std::make_unique<WlsSubject<WindowLeastSquares>>();
    case SubjectKind::WlsDirect:
        return std::make_unique<WlsSubject<WindowLeastSquaresDirect>>();
    case SubjectKind::Rls:
        return std::make_unique<RlsSubject>();
    case SubjectKind::Controller:
        return std::make_unique<ControllerSubject>();
    }
    return nullptr;
}

class EstimatorConformance : public ::testing::TestWithParam<SubjectKind> { };

const int kParameterCounts[] = {1, 2, 4, 8};

TEST_P(EstimatorConformance, RejectsInvalidOptions)
{
    for (const int ep : kParameterCounts) {
        auto subject = makeSubject(GetParam());
        const auto bad = subject->badConfigurations(ep);
        ASSERT_FALSE(bad.empty());
        for (std::size_t i = 0; i < bad.size(); ++i) {
            EXPECT_THROW(bad[i](), std::invalid_argument)
                << "EP = " << ep << ", bad configuration " << i;
        }
        EXPECT_NO_THROW(subject->configure(Eigen::VectorXd::Ones(ep))) << "EP = " << ep;
    }
}

TEST_P(EstimatorConformance, ZeroErrorAndExactModelGiveNoCorrection)
{
    for (const int ep : kParameterCounts) {
        auto subject = makeSubject(GetParam());
        const ParameterVector truth = test::trueParameters(ep);
        subject->configure(Eigen::VectorXd(truth));
        if (auto* c = dynamic_cast<ControllerSubject*>(subject.get())) {
            c->startChecks();
        }
        test::StreamOptions o;
        o.parameterCount = ep;
        o.ticks = 1500;
        const test::Stream stream = test::makeStream(o);
        for (EstimatorInput in : stream.inputs) {
            in.e.setZero();
            in.e_dot.setZero();
            in.tau_E = in.K_E * truth;
            subject->step(in);
            ASSERT_EQ(subject->correction(), Eigen::Vector4d::Zero());
        }
        EXPECT_LT((subject->estimate() - truth).cwiseAbs().maxCoeff(), 1e-9) << "EP = " << ep;
        if (auto* c = dynamic_cast<ControllerSubject*>(subject.get())) {
            EXPECT_LT(c->gravityMismatch(), 1e-9);
        }
    }
}

TEST_P(EstimatorConformance, ASampleWithoutInformationNeverMovesTheEstimate)
{
    // A zero regressor (the friction zone on every actuator, a motionless platform): no estimator
    // may step its estimate for it, least of all to zero (a step in the gravity compensation).
    for (const int ep : kParameterCounts) {
        auto subject = makeSubject(GetParam());
        const ParameterVector truth = test::trueParameters(ep);
        subject->configure(Eigen::VectorXd(truth));
        test::StreamOptions o;
        o.parameterCount = ep;
        o.ticks = 900;
        const test::Stream stream = test::makeStream(o);
        for (EstimatorInput in : stream.inputs) {
            in.K_E.setZero();
            in.tau_E.setZero();
            in.e.setZero();
            in.e_dot.setZero();
            subject->step(in);
        }
        EXPECT_EQ(subject->estimate(), truth) << "EP = " << ep;
    }
}

TEST_P(EstimatorConformance, OutputsStayFiniteOnNoisyStreams)
{
    for (const int ep : kParameterCounts) {
        auto subject = makeSubject(GetParam());
        subject->configure(Eigen::VectorXd::Zero(ep));
        test::StreamOptions o;
        o.parameterCount = ep;
        o.ticks = 6000;
        o.noise = 2.0;
        o.payloadSteps = true;
        o.pauses = true;
        o.idleStretches = true;
        o.nearCollinear = true;
        const test::Stream stream = test::makeStream(o);
        for (const EstimatorInput& in : stream.inputs) {
            subject->step(in);
            ASSERT_TRUE(subject->outputs().allFinite()) << "EP = " << ep;
        }
    }
}

TEST_P(EstimatorConformance, StepDoesNotAllocateAfterConfigure)
{
    for (const int ep : kParameterCounts) {
        auto subject = makeSubject(GetParam());
        subject->configure(Eigen::VectorXd::Zero(ep));
        test::StreamOptions o;
        o.parameterCount = ep;
        o.ticks = 400;
        o.noise = 0.5;
        o.pauses = true;
        o.idleStretches = true;
        o.dt = 0.05;
        const test::Stream stream = test::makeStream(o);
        std::size_t allocations = 0;
        for (const EstimatorInput& in : stream.inputs) {
            genu::test::AllocationGuard guard;
            subject->step(in);
            allocations += guard.allocations();
        }
        EXPECT_EQ(allocations, 0u) << "EP = " << ep;
    }
}

std::string subjectName(const ::testing::TestParamInfo<SubjectKind>& info)
{
    switch (info.param) {
    case SubjectKind::Fixed:
        return "Fixed";
    case SubjectKind::Adaptive:
        return "Adaptive";
    case SubjectKind::Wls:
        return "WindowLeastSquares";
    case SubjectKind::WlsDirect:
        return "WindowLeastSquaresDirect";
    case SubjectKind::Rls:
        return "RecursiveLeastSquares";
    case SubjectKind::Controller:
        return "Controller";
    }
    return "Unknown";
}

INSTANTIATE_TEST_SUITE_P(AllEstimators, EstimatorConformance,
    ::testing::Values(SubjectKind::Fixed, SubjectKind::Adaptive, SubjectKind::Wls,
        SubjectKind::WlsDirect, SubjectKind::Rls, SubjectKind::Controller),
    subjectName);

} // namespace
} // namespace genu::control
