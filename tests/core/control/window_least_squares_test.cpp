#include "core/control/window_least_squares.hpp"
#include "core/control/window_least_squares_direct.hpp"
#include "tests/core/control/estimator_streams.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace genu::control {
namespace {

WindowLeastSquaresOptions options(int ep, int windowSize)
{
    WindowLeastSquaresOptions o;
    o.theta0 = Eigen::VectorXd::Zero(ep);
    o.windowSize = windowSize;
    return o;
}

struct Agreement {
    std::uint64_t solves = 0;
    std::uint64_t rejected = 0;
};

// Runs both implementations on the stream and compares estimates, window sizes and counters tick by
// tick.
Agreement expectSameTickByTick(const test::Stream& stream, const WindowLeastSquaresOptions& o)
{
    WindowLeastSquares incremental;
    WindowLeastSquaresDirect direct;
    incremental.configure(o);
    direct.configure(o);
    for (std::size_t k = 0; k < stream.inputs.size(); ++k) {
        incremental.step(stream.inputs[k]);
        direct.step(stream.inputs[k]);
        const EstimatorCounters a = incremental.counters();
        const EstimatorCounters b = direct.counters();
        const double scale = 1.0 + direct.estimate().cwiseAbs().maxCoeff();
        const double difference =
            (incremental.estimate() - direct.estimate()).cwiseAbs().maxCoeff();
        const double ca = incremental.lastCondition();
        const double cb = direct.lastCondition();
        // Through W^T W both the condition number and the solution carry round-off of about
        // eps cond^2 (relative), against eps cond for the SVD.
        const bool conditionAgrees =
            !(std::isfinite(cb) && cb < 1e6) || std::abs(ca - cb) <= (1e-9 + 1e-14 * cb * cb) * cb;
        const double tolerance = 1e-9 + 1e-14 * std::min(cb * cb, 1e10);
        const bool same = a.accepted == b.accepted && a.rejected == b.rejected &&
            a.solves == b.solves && a.dropped == b.dropped &&
            incremental.windowCount() == direct.windowCount() && difference <= tolerance * scale &&
            conditionAgrees;
        if (!same) {
            ADD_FAILURE() << "first disagreement at tick " << k << ": accepted " << a.accepted
                          << "/" << b.accepted << ", rejected " << a.rejected << "/" << b.rejected
                          << ", solves " << a.solves << "/" << b.solves << ", dropped " << a.dropped
                          << "/" << b.dropped << ", window " << incremental.windowCount() << "/"
                          << direct.windowCount() << ", estimate difference " << difference
                          << ", cond " << ca << "/" << cb;
            break;
        }
    }
    return {direct.counters().solves, direct.counters().rejected};
}

TEST(WindowLeastSquares, IncrementalEqualsDirectOnRichStreams)
{
    for (const int ep : {1, 2, 4, 8}) {
        test::StreamOptions s;
        s.parameterCount = ep;
        s.ticks = 20000;
        s.noise = 1.0;
        s.payloadSteps = true;
        s.pauses = true;
        s.idleStretches = true;
        s.nearCollinear = true;
        s.seed = static_cast<unsigned>(10 + ep);
        const Agreement a = expectSameTickByTick(test::makeStream(s), options(ep, 40));
        EXPECT_GT(a.solves, 1000u) << "EP = " << ep;
        EXPECT_GT(a.rejected, 100u)
            << "EP = " << ep; // the pause and, for EP > 1, the condition gate acted
    }
}

TEST(WindowLeastSquares, IncrementalEqualsDirectWithTheDefaultWindow)
{
    for (const int ep : {1, 8}) {
        test::StreamOptions s;
        s.parameterCount = ep;
        s.ticks = 6000;
        s.noise = 0.5;
        s.payloadSteps = true;
        s.pauses = true;
        s.nearCollinear = true;
        const Agreement a = expectSameTickByTick(test::makeStream(s), options(ep, 400));
        EXPECT_GT(a.solves, 100u) << "EP = " << ep;
    }
}

TEST(WindowLeastSquares, ConditionGateRejectsNearCollinearSamples)
{
    test::StreamOptions s;
    s.parameterCount = 4;
    s.ticks = 6000;
    s.nearCollinear = true;
    const test::Stream stream = test::makeStream(s);
    WindowLeastSquaresDirect direct;
    direct.configure(options(4, 40));
    std::uint64_t rejectedWhileMoving = 0;
    for (const EstimatorInput& in : stream.inputs) {
        const std::uint64_t before = direct.counters().rejected;
        direct.step(in);
        if (direct.counters().rejected > before) {
            // Nothing but the condition gate can refuse a moving sample.
            ASSERT_GT(in.q_dot.cwiseAbs().mean(), 0.001);
            ASSERT_GE(direct.lastCondition(), 400.0);
            ++rejectedWhileMoving;
        }
    }
    EXPECT_GT(rejectedWhileMoving, 100u);
}

TEST(WindowLeastSquares, RunningSumsRecoverAfterHugeSamplesLeaveTheWindow)
{
    // A few samples a million times larger than the rest pass through the window. Subtracting their
    // contribution (1e12 times the others') leaves round-off as large as the normal samples' own
    // sums; the sums rebuilt from the window must bring the estimate back to the direct one.
    for (const int ep : {1, 2}) {
        test::StreamOptions s;
        s.parameterCount = ep;
        s.ticks = 3000;
        s.noise = 0.1;
        test::Stream stream = test::makeStream(s);
        for (std::size_t k = 500; k < 505; ++k) {
            stream.inputs[k].K_E *= 1e6;
            stream.inputs[k].tau_E *= 1e6;
        }
        WindowLeastSquaresOptions o = options(ep, 30);
        o.conditionThreshold = 1e300;
        WindowLeastSquares incremental;
        WindowLeastSquaresDirect direct;
        incremental.configure(o);
        direct.configure(o);
        double worst = 0.0;
        for (std::size_t k = 0; k < stream.inputs.size(); ++k) {
            incremental.step(stream.inputs[k]);
            direct.step(stream.inputs[k]);
            if (k >= 505 + 2 * 30) {
                worst = std::max(
                    worst, (incremental.estimate() - direct.estimate()).cwiseAbs().maxCoeff());
            }
        }
        EXPECT_GT(direct.counters().solves, 2000u);
        EXPECT_EQ(incremental.counters().solves, direct.counters().solves);
        EXPECT_LT(worst, 1e-9) << "EP = " << ep;
    }
}

TEST(WindowLeastSquares, ReachesTheTrueParametersOnExactData)
{
    for (const int ep : {1, 2, 4, 8}) {
        test::StreamOptions s;
        s.parameterCount = ep;
        s.ticks = 500;
        const test::Stream stream = test::makeStream(s);
        WindowLeastSquares wls;
        wls.configure(options(ep, 400));
        for (const EstimatorInput& in : stream.inputs) {
            wls.step(in);
        }
        ASSERT_GT(wls.counters().solves, 0u);
        EXPECT_LT((wls.estimate() - stream.truth.back()).cwiseAbs().maxCoeff(), 1e-8)
            << "EP = " << ep;
    }
}

// Bounds (the robot's and twice the patient's expected leg, in a session): a solution outside them
// is refused and counted, and the estimate stays where it was instead of stepping to it; inside
// them the same data are solved as before.
TEST(WindowLeastSquares, RefusesASolutionOutsideItsBoundsAndKeepsTheEstimate)
{
    test::StreamOptions s;
    s.ticks = 500;
    const test::Stream stream = test::makeStream(s); // theta_1 = 14.14
    WindowLeastSquaresOptions o = options(1, 400);
    o.theta0 = Eigen::VectorXd::Constant(1, 5.0);
    o.bounds.lower = Eigen::VectorXd::Constant(1, 0.0);
    o.bounds.upper = Eigen::VectorXd::Constant(1, 10.0);
    WindowLeastSquares refusing;
    refusing.configure(o);
    o.bounds.upper = Eigen::VectorXd::Constant(1, 20.0);
    WindowLeastSquares accepting;
    accepting.configure(o);
    for (const EstimatorInput& in : stream.inputs) {
        refusing.step(in);
        accepting.step(in);
    }
    ASSERT_GT(refusing.counters().solves, 0u);
    EXPECT_EQ(refusing.counters().refused, refusing.counters().solves);
    EXPECT_EQ(refusing.estimate()[0], 5.0);
    EXPECT_EQ(accepting.counters().refused, 0u);
    EXPECT_NEAR(accepting.estimate()[0], stream.truth.back()[0], 1e-8);
}

// The band of estimate_band.hpp computed here from its definition, over the S samples of the
// window.
Eigen::VectorXd expectedBand(
    const std::vector<EstimatorInput>& window, const FrictionUncertainty& friction)
{
    const Eigen::Index ep = window.front().K_E.cols();
    const auto rows = static_cast<Eigen::Index>(4 * window.size());
    Eigen::MatrixXd W(rows, ep);
    Eigen::VectorXd T(rows);
    for (std::size_t i = 0; i < window.size(); ++i) {
        W.middleRows(4 * static_cast<Eigen::Index>(i), 4) = window[i].K_E;
        T.segment(4 * static_cast<Eigen::Index>(i), 4) = window[i].tau_E;
    }
    const Eigen::MatrixXd inverse = (W.transpose() * W).inverse();
    const Eigen::VectorXd theta = inverse * W.transpose() * T;
    const Eigen::VectorXd r = T - W * theta;
    double lag = 0.0;
    for (Eigen::Index k = 4; k < rows; ++k) {
        lag += r[k] * r[k - 4];
    }
    const double rho = std::clamp(lag / r.squaredNorm(), 0.0, kMaximumResidualCorrelation);
    const double variance =
        r.squaredNorm() / static_cast<double>(rows - ep) * (1.0 + rho) / (1.0 - rho);
    Eigen::VectorXd band = variance * inverse.diagonal();
    for (int i = 0; i < 4; ++i) {
        Eigen::VectorXd c = Eigen::VectorXd::Zero(ep), v = Eigen::VectorXd::Zero(ep);
        for (const EstimatorInput& in : window) {
            c += (in.q_dot[i] > 0 ? 1.0 : -1.0) * in.K_E.row(i).transpose();
            v += in.q_dot[i] * in.K_E.row(i).transpose();
        }
        band += (friction.coulomb[i] * inverse * c).cwiseAbs2() +
            (friction.viscous[i] * inverse * v).cwiseAbs2();
    }
    return band.cwiseSqrt();
}

TEST(WindowLeastSquares, TheBandIsTheWindowsResidualAndFrictionUncertaintyByTheirDefinition)
{
    for (const int ep : {1, 2, 4}) {
        SCOPED_TRACE("EP = " + std::to_string(ep));
        test::StreamOptions s;
        s.parameterCount = ep;
        s.ticks = 700;
        s.noise = 0.5; // N on tau_E
        const test::Stream stream = test::makeStream(s);
        const int window = 100;
        WindowLeastSquaresOptions o = options(ep, window);
        o.friction.coulomb = Eigen::Vector4d(0.5, 0.5, 0.5, 3.0);
        o.friction.viscous = Eigen::Vector4d(10.0, 10.0, 10.0, 150.0);
        WindowLeastSquares wls;
        wls.configure(o);
        EXPECT_EQ(wls.uncertainty().size(), 0); // no solution yet
        for (const EstimatorInput& in : stream.inputs) {
            wls.step(in);
        }
        // Every sample of this stream enters the window, so it holds the last S of them.
        ASSERT_EQ(wls.counters().accepted, wls.counters().steps);
        ASSERT_GT(wls.counters().solves, 0u);
        const std::vector<EstimatorInput> last(stream.inputs.end() - window, stream.inputs.end());
        const Eigen::VectorXd expected = expectedBand(last, o.friction);
        ASSERT_EQ(wls.uncertainty().size(), ep);
        for (int j = 0; j < ep; ++j) {
            EXPECT_NEAR(wls.uncertainty()[j], expected[j], 1e-6 * expected[j]) << j;
            // With only the noise as error, the truth lies within a few standard deviations.
            EXPECT_LT(
                std::abs(wls.estimate()[j] - stream.truth.back()[j]), 3.0 * wls.uncertainty()[j])
                << j;
        }
        wls.reset(Eigen::VectorXd::Zero(ep));
        EXPECT_EQ(wls.uncertainty().size(), 0);
    }
}

TEST(WindowLeastSquares, TheFrictionTermCoversACoulombErrorOfOneStandardDeviation)
{
    // The window's samples all move one way: a Coulomb coefficient off by its standard deviation
    // biases the fit, and the band must be at least that bias.
    test::StreamOptions s;
    s.parameterCount = 1;
    s.ticks = 600;
    test::Stream stream = test::makeStream(s);
    const double coulombError = 3.0; // N on actuator 4
    for (EstimatorInput& in : stream.inputs) {
        in.q_dot[3] = 0.02;
        in.tau_E[3] += coulombError;
    }
    WindowLeastSquaresOptions o = options(1, 200);
    WindowLeastSquares withFriction;
    o.friction.coulomb[3] = coulombError;
    withFriction.configure(o);
    WindowLeastSquares without;
    o.friction.coulomb[3] = 0.0;
    without.configure(o);
    for (const EstimatorInput& in : stream.inputs) {
        withFriction.step(in);
        without.step(in);
    }
    const double bias = std::abs(withFriction.estimate()[0] - stream.truth.back()[0]);
    ASSERT_GT(bias, 0.05);
    EXPECT_GT(withFriction.uncertainty()[0], without.uncertainty()[0]);
    EXPECT_GE(1.96 * withFriction.uncertainty()[0], bias * 0.999); // the band covers it
}

TEST(WindowLeastSquares, AutocorrelatedResidualsWidenTheBand)
{
    test::StreamOptions s;
    s.parameterCount = 2;
    s.ticks = 600;
    test::Stream white = test::makeStream(s);
    test::Stream smooth = white;
    std::mt19937 random(7);
    std::normal_distribution<double> gaussian(0.0, 0.5);
    double drift = 0.0;
    for (std::size_t k = 0; k < white.inputs.size(); ++k) {
        white.inputs[k].tau_E[0] += gaussian(random);
        drift = 0.98 * drift + 0.1 * gaussian(random); // AR(1), rho 0.98
        smooth.inputs[k].tau_E[0] += drift;
    }
    WindowLeastSquares a, b;
    a.configure(options(2, 200));
    b.configure(options(2, 200));
    for (std::size_t k = 0; k < white.inputs.size(); ++k) {
        a.step(white.inputs[k]);
        b.step(smooth.inputs[k]);
    }
    // The smooth residual is smaller sample by sample, yet the band is wider: fewer independent
    // samples.
    EXPECT_GT(b.uncertainty()[0], a.uncertainty()[0]);
}

EstimatorInput movingSample(double error, double speed)
{
    EstimatorInput in;
    in.K_E.resize(4, 1);
    in.K_E << 7.0, 8.0, 9.0, 10.0;
    in.tau_E = in.K_E * 20.0;
    in.e = Eigen::Vector4d::Constant(error);
    in.q_dot = Eigen::Vector4d::Constant(speed);
    in.dt = 0.01;
    return in;
}

TEST(WindowLeastSquares, SolvesOnlyWhenItsConditionsSaySo)
{
    WindowLeastSquaresOptions o = options(1, 5);
    WindowLeastSquares wls;
    wls.configure(o);
    // Large error but no motion: every candidate is refused, nothing is stored.
    for (int k = 0; k < 10; ++k) {
        wls.step(movingSample(0.01, 0.0));
    }
    EXPECT_EQ(wls.windowCount(), 0);
    EXPECT_EQ(wls.counters().rejected, 10u);
    EXPECT_EQ(wls.counters().solves, 0u);
    // Moving with a large error: four samples fill the window without a solve, the fifth solves.
    for (int k = 0; k < 4; ++k) {
        wls.step(movingSample(0.01, 0.01));
    }
    EXPECT_EQ(wls.windowCount(), 4);
    EXPECT_EQ(wls.counters().solves, 0u);
    EXPECT_EQ(wls.estimate()[0], 0.0);
    wls.step(movingSample(0.01, 0.01));
    EXPECT_EQ(wls.counters().solves, 1u);
    EXPECT_NEAR(wls.estimate()[0], 20.0, 1e-12);
    // Small error: the estimate changed last tick (by 20 > ct), so identification goes on once
    // more...
    wls.step(movingSample(0.0, 0.01));
    EXPECT_EQ(wls.counters().solves, 2u);
    // ...then it has converged: the window drains one sample per tick and no solve happens.
    for (int k = 0; k < 5; ++k) {
        wls.step(movingSample(0.0, 0.01));
        EXPECT_EQ(wls.windowCount(), 4 - k);
    }
    EXPECT_EQ(wls.counters().solves, 2u);
    EXPECT_EQ(wls.counters().dropped, 5u);
    wls.step(movingSample(0.0, 0.01));
    EXPECT_EQ(wls.windowCount(), 0);
    EXPECT_EQ(wls.counters().dropped, 5u);
    EXPECT_NEAR(wls.estimate()[0], 20.0, 1e-12);
}

TEST(WindowLeastSquares, ResetRestartsFromTheGivenEstimate)
{
    WindowLeastSquares wls;
    wls.configure(options(1, 3));
    for (int k = 0; k < 5; ++k) {
        wls.step(movingSample(0.01, 0.01));
    }
    ASSERT_GT(wls.counters().solves, 0u);
    ParameterVector theta0(1);
    theta0 << 3.5;
    wls.reset(theta0);
    EXPECT_EQ(wls.estimate()[0], 3.5);
    EXPECT_EQ(wls.windowCount(), 0);
    EXPECT_EQ(wls.counters().solves, 0u);
}

TEST(ConditionFromGramEigenvalues, UsesTheSingularValuesOfTheStackedMatrix)
{
    ParameterVector ev(3);
    ev << 0.0, 4.0, 16.0;
    EXPECT_DOUBLE_EQ(
        conditionFromGramEigenvalues(ev, 2), 2.0); // 2 x 3: two singular values, 4 and 2
    EXPECT_TRUE(std::isinf(conditionFromGramEigenvalues(ev, 4)));
    ParameterVector one(1);
    one << 0.0;
    EXPECT_EQ(conditionFromGramEigenvalues(one, 4), 1.0);
}

} // namespace
} // namespace genu::control
