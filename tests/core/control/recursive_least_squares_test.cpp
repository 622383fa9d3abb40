#include "core/control/recursive_least_squares.hpp"
#include "tests/core/control/estimator_streams.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace genu::control {
namespace {

// Algorithm 2 written the obvious way: dynamic matrices, an explicit inverse, the eigenvalue gate
// and the covariance update of the paper's eq. 33.
struct TextbookRls {
    double lambdaF = 0.999;
    double vt = 0.001;
    Eigen::MatrixXd V = 0.01 * Eigen::MatrixXd::Identity(4, 4);
    Eigen::VectorXd theta;
    Eigen::MatrixXd sigma;

    void step(const Eigen::MatrixXd& K, const Eigen::VectorXd& tau)
    {
        const Eigen::MatrixXd lambdaAux = sigma / lambdaF;
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(lambdaAux);
        const Eigen::MatrixXd lambda = eig.eigenvalues().maxCoeff() < vt ? lambdaAux : sigma;
        const Eigen::MatrixXd S = K * lambda * K.transpose() + V;
        const Eigen::MatrixXd G = lambda * K.transpose() * S.inverse();
        theta = theta + G * (tau - K * theta);
        sigma = lambda - G * K * lambda;
    }
};

RecursiveLeastSquaresOptions options(const Eigen::VectorXd& theta0)
{
    RecursiveLeastSquaresOptions o;
    o.theta0 = theta0;
    return o;
}

TEST(RecursiveLeastSquares, EqualsTheTextbookAlgorithmTickByTick)
{
    for (const int ep : {1, 2, 4, 8}) {
        test::StreamOptions s;
        s.parameterCount = ep;
        s.ticks = 30000;
        s.noise = 1.0;
        s.payloadSteps = true;
        s.pauses = true;
        s.nearCollinear = true;
        s.seed = static_cast<unsigned>(ep);
        const test::Stream stream = test::makeStream(s);
        RecursiveLeastSquares rls;
        rls.configure(options(Eigen::VectorXd::Zero(ep)));
        TextbookRls reference;
        reference.theta = Eigen::VectorXd::Zero(ep);
        reference.sigma = 1e-5 * Eigen::MatrixXd::Identity(ep, ep);
        for (std::size_t k = 0; k < stream.inputs.size(); ++k) {
            EstimatorInput in = stream.inputs[k];
            if (k >= 5000 && k < 20000) {
                in.K_E.setZero(); // no excitation: Sigma grows until the variance gate holds it
            }
            rls.step(in);
            reference.step(Eigen::MatrixXd(in.K_E), Eigen::VectorXd(in.tau_E));
            const double scale = 1.0 + reference.theta.cwiseAbs().maxCoeff();
            ASSERT_LE((rls.estimate() - reference.theta).cwiseAbs().maxCoeff(), 1e-9 * scale)
                << "EP = " << ep << ", tick " << k;
            ASSERT_LE((rls.covariance() - reference.sigma).cwiseAbs().maxCoeff(),
                1e-9 * reference.sigma.cwiseAbs().maxCoeff())
                << "EP = " << ep << ", tick " << k;
        }
        // Both branches of the variance gate were taken.
        EXPECT_GT(rls.counters().accepted, 0u) << "EP = " << ep;
        EXPECT_GT(rls.counters().rejected, 0u) << "EP = " << ep;
    }
}

TEST(RecursiveLeastSquares, ReachesTheTrueParametersOnExactData)
{
    for (const int ep : {1, 2, 4, 8}) {
        test::StreamOptions s;
        s.parameterCount = ep;
        s.ticks = 20000;
        const test::Stream stream = test::makeStream(s);
        RecursiveLeastSquares rls;
        rls.configure(options(Eigen::VectorXd::Zero(ep)));
        for (const EstimatorInput& in : stream.inputs) {
            rls.step(in);
        }
        EXPECT_LT((rls.estimate() - stream.truth.back()).cwiseAbs().maxCoeff(), 1e-6)
            << "EP = " << ep;
    }
}

TEST(RecursiveLeastSquares, FollowsAPayloadStepAtTheRateOfTheForgettingFactor)
{
    // With steady excitation the estimate is the exponentially weighted least-squares fit, so the
    // share of a step still missing after n ticks is about lambda_f^n.
    const double lambdaF = 0.999;
    test::StreamOptions s;
    s.parameterCount = 1;
    s.ticks = 30000;
    s.payloadSteps = true; // +25 kg from tick 10000
    const test::Stream stream = test::makeStream(s);
    RecursiveLeastSquares rls;
    RecursiveLeastSquaresOptions o = options(Eigen::VectorXd::Zero(1));
    o.forgettingFactor = lambdaF;
    rls.configure(o);
    const std::size_t stepTick = 10000;
    auto missingShare = [&](std::size_t tick) {
        return (stream.truth[tick][0] - rls.estimate()[0]) / 25.0;
    };
    for (std::size_t k = 0; k < stream.inputs.size(); ++k) {
        rls.step(stream.inputs[k]);
        const std::size_t after = k + 1 - stepTick;
        if (k + 1 < stepTick) {
            continue;
        }
        if (after == 1000) { // lambda_f^1000 = 0.37
            EXPECT_GT(missingShare(k), 0.25);
            EXPECT_LT(missingShare(k), 0.5);
        }
        if (after == 7000) { // lambda_f^7000 = 0.0009
            EXPECT_LT(std::abs(missingShare(k)), 0.005);
        }
    }
}

TEST(RecursiveLeastSquares, CovarianceStopsGrowingWithoutExcitation)
{
    // No excitation (K_E = 0): Sigma grows by 1/lambda_f per tick only until its largest eigenvalue
    // reaches vt lambda_f, then stays: no windup.
    RecursiveLeastSquares rls;
    rls.configure(options(Eigen::VectorXd::Zero(3)));
    EstimatorInput in;
    in.K_E.setZero(4, 3);
    for (int k = 0; k < 100000; ++k) {
        rls.step(in);
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Eigen::MatrixXd(rls.covariance()));
    EXPECT_LT(eig.eigenvalues().maxCoeff(), 0.001);
    EXPECT_GE(eig.eigenvalues().maxCoeff(), 0.001 * 0.999 * (1 - 1e-12));
    EXPECT_GT(rls.counters().rejected, 90000u);
}

TEST(RecursiveLeastSquares, CovarianceStaysSymmetricPositiveDefiniteOverHoursAt1kHz)
{
    // One hour at 1 kHz with intermittent, sometimes degenerate excitation.
    test::StreamOptions s;
    s.parameterCount = 4;
    s.ticks = 20000;
    s.noise = 0.5;
    s.pauses = true;
    s.nearCollinear = true;
    const test::Stream stream = test::makeStream(s);
    RecursiveLeastSquares rls;
    rls.configure(options(Eigen::VectorXd::Zero(4)));
    for (int k = 0; k < 3600000; ++k) {
        EstimatorInput in = stream.inputs[static_cast<std::size_t>(k) % stream.inputs.size()];
        if ((k / 50000) % 3 == 2) {
            in.K_E.col(3) = in.K_E.col(2); // a rank-deficient stretch
        }
        rls.step(in);
    }
    const Eigen::MatrixXd sigma = rls.covariance();
    EXPECT_EQ(sigma, sigma.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sigma);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    EXPECT_LT(eig.eigenvalues().maxCoeff(), 0.001);
    EXPECT_TRUE(rls.estimate().allFinite());
    EXPECT_TRUE(rls.uncertainty().allFinite());
}

TEST(RecursiveLeastSquares, TheBandComesFromTheDataNotFromTheConfiguredNoise)
{
    // Sigma is the recursion's covariance for V = 0.01 N^2: it says a few grams whatever the data.
    // The band follows the residuals: four times the noise, four times the band; and it covers the
    // truth on noisy streams.
    double band[2] = {0.0, 0.0};
    double configured = 0.0; // sqrt(Sigma_00) at the end of the 0.5 N runs
    int covered = 0;
    const int seeds = 12;
    for (int run = 0; run < 2; ++run) {
        for (int seed = 1; seed <= seeds; ++seed) {
            test::StreamOptions s;
            s.parameterCount = 2;
            s.ticks = 10000; // long enough for theta0's pull (Sigma0 = 1e-5 I, forgotten at 0.999)
                             // to fade
            s.noise = run == 0 ? 0.5 : 2.0;
            s.seed = static_cast<unsigned>(seed);
            const test::Stream stream = test::makeStream(s);
            RecursiveLeastSquares rls;
            rls.configure(options(Eigen::VectorXd::Zero(2)));
            EXPECT_EQ(rls.uncertainty().size(), 0); // nothing learned yet
            for (const EstimatorInput& in : stream.inputs) {
                rls.step(in);
            }
            ASSERT_EQ(rls.uncertainty().size(), 2);
            band[run] += rls.uncertainty()[0] / seeds;
            if (run == 0) {
                configured += std::sqrt(rls.covariance()(0, 0)) / seeds;
            }
            covered +=
                std::abs(rls.estimate()[0] - stream.truth.back()[0]) <= 1.96 * rls.uncertainty()[0]
                ? 1
                : 0;
        }
    }
    EXPECT_NEAR(band[1] / band[0], 4.0, 0.8);
    EXPECT_GE(covered, static_cast<int>(0.9 * 2 * seeds));
    // V = 0.01 N^2 configures a tenth of a newton of noise; the data have 0.5 N.
    EXPECT_GT(band[0], 3.0 * configured);
}

TEST(RecursiveLeastSquares, AFrictionUncertaintyWidensTheBand)
{
    test::StreamOptions s;
    s.parameterCount = 1;
    s.ticks = 2000;
    s.noise = 0.2;
    const test::Stream stream = test::makeStream(s);
    RecursiveLeastSquaresOptions o = options(Eigen::VectorXd::Zero(1));
    RecursiveLeastSquares plain;
    plain.configure(o);
    o.friction.coulomb = Eigen::Vector4d::Constant(1.0);
    RecursiveLeastSquares withFriction;
    withFriction.configure(o);
    o.friction.coulomb[0] = -1.0;
    RecursiveLeastSquares bad;
    EXPECT_THROW(bad.configure(o), std::invalid_argument);
    for (const EstimatorInput& in : stream.inputs) {
        plain.step(in);
        withFriction.step(in);
    }
    EXPECT_GT(withFriction.uncertainty()[0], plain.uncertainty()[0]);
}

} // namespace
} // namespace genu::control
