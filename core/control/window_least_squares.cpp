#include "core/control/window_least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace genu::control {

int validateWindowLeastSquaresOptions(const WindowLeastSquaresOptions& o, const char* what)
{
    const int ep = detail::validatedParameterCount(o.theta0, what);
    if (o.windowSize < ep) {
        throw std::invalid_argument(std::string(what) + ": the window size S (" +
            std::to_string(o.windowSize) + ") must be at least EP (" + std::to_string(ep) + ")");
    }
    const std::string prefix = std::string(what) + ": ";
    detail::requireNonNegative(o.errorThreshold, (prefix + "error threshold et").c_str());
    detail::requireNonNegative(
        o.convergenceThreshold, (prefix + "convergence threshold ct").c_str());
    detail::requireNonNegative(o.velocityThreshold, (prefix + "velocity threshold qpt").c_str());
    if (!std::isfinite(o.conditionThreshold) || o.conditionThreshold < 1.0) {
        throw std::invalid_argument(prefix +
            "condition number threshold nt must be finite and >= 1, got " +
            std::to_string(o.conditionThreshold));
    }
    return ep;
}

double conditionFromGramEigenvalues(const ParameterVector& ev, Eigen::Index rows) noexcept
{
    const Eigen::Index n = ev.size();
    if (n == 1) {
        return 1.0;
    }
    const Eigen::Index singularValues = std::min(rows, n);
    const double largest = ev[n - 1];
    const double smallest = ev[n - singularValues];
    if (!(smallest > 0.0) || !(largest > 0.0)) {
        return std::numeric_limits<double>::infinity();
    }
    return std::sqrt(largest / smallest);
}

void WindowLeastSquares::configure(const WindowLeastSquaresOptions& options)
{
    const int ep = validateWindowLeastSquaresOptions(options, "WLS");
    options_ = options;
    window_.configure(options.windowSize, ep);
    gram_.setZero(ep, ep);
    moment_.setZero(ep);
    shadowGram_.setZero(ep, ep);
    shadowMoment_.setZero(ep);
    candidateGram_.setZero(ep, ep);
    band_.configure(ep);
    uncertainty_.setZero(ep);
    detail::resolveBounds(options.bounds, options.theta0, "WLS", lower_, upper_);
    candidate_.setZero(ep);
    candidateSigma_.setZero(ep);
    ParameterVector theta0 = options.theta0;
    reset(theta0);
}

void WindowLeastSquares::reset(const ParameterVector& theta0) noexcept
{
    thetaNew_ = theta0;
    thetaPrev_ = theta0;
    window_.clear();
    gram_.setZero();
    moment_.setZero();
    shadowGram_.setZero();
    shadowMoment_.setZero();
    epochStart_ = window_.pushedCount();
    uncertainty_.resize(0);
    lastCondition_ = 0.0;
    windowCondition_ = std::numeric_limits<double>::infinity();
    counters_ = {};
}

void WindowLeastSquares::restart(const ParameterVector& theta) noexcept
{
    const ParameterVector uncertainty = uncertainty_;
    const EstimatorCounters counters = counters_;
    const double condition = lastCondition_;
    reset(theta);
    uncertainty_ = uncertainty;
    counters_ = counters;
    lastCondition_ = condition;
}

void WindowLeastSquares::refreshSumsIfEpochComplete() noexcept
{
    // Invariant: the shadow sums cover the samples pushed since epochStart_, all still in the
    // window (oldestSequence() <= epochStart_). When the oldest sample is the epoch's first, they
    // cover the whole window.
    if (window_.empty()) {
        gram_.setZero();
        moment_.setZero();
    } else if (window_.oldestSequence() == epochStart_) {
        gram_ = shadowGram_;
        moment_ = shadowMoment_;
    } else {
        return;
    }
    shadowGram_.setZero();
    shadowMoment_.setZero();
    epochStart_ = window_.pushedCount();
}

void WindowLeastSquares::dropOldest() noexcept
{
    const auto K = window_.regressor(0);
    gram_.noalias() -= K.transpose() * K;
    moment_.noalias() -= K.transpose() * window_.force(0);
    window_.popFront();
    refreshSumsIfEpochComplete();
}

void WindowLeastSquares::append(const EstimatedRegressor& K_E, const Eigen::Vector4d& tau_E,
    const Eigen::Vector4d& qDot) noexcept
{
    window_.pushBack(K_E, tau_E, qDot);
    gram_.noalias() += K_E.transpose() * K_E;
    moment_.noalias() += K_E.transpose() * tau_E;
    shadowGram_.noalias() += K_E.transpose() * K_E;
    shadowMoment_.noalias() += K_E.transpose() * tau_E;
    refreshSumsIfEpochComplete();
}

bool WindowLeastSquares::bandOf(const ParameterVector& theta, ParameterVector& sigma) noexcept
{
    // One pass over the window at a solve (at most one per tick): the residuals of the solution.
    band_.clear();
    for (int i = 0; i < window_.size(); ++i) {
        band_.add(window_.regressor(i), window_.force(i), window_.velocity(i));
    }
    return band_.standardDeviations(options_.friction, theta, sigma);
}

bool WindowLeastSquares::plausible(
    const ParameterVector& theta, const ParameterVector& sigma, bool banded) const noexcept
{
    if ((theta.array() < lower_.array()).any() || (theta.array() > upper_.array()).any()) {
        return false;
    }
    if (!banded) {
        return true;
    }
    // A window that hardly excites a parameter solves it anywhere in a wide band (at a path's end
    // where two actuators stand still: 12 +- 22 kg for a 4.5 kg leg): that is no measurement, and
    // a step to it in the compensation is a step of force on the leg.
    constexpr double kZ95 = 1.959963984540054;
    constexpr double kSpanShare = 0.25;
    for (Eigen::Index i = 0; i < theta.size(); ++i) {
        const double span = upper_[i] - lower_[i];
        if (std::isfinite(span) && 2.0 * kZ95 * sigma[i] > kSpanShare * span) {
            return false;
        }
    }
    return true;
}

void WindowLeastSquares::step(const EstimatorInput& in) noexcept
{
    ++counters_.steps;
    const double meanError = in.e.cwiseAbs().mean();
    const double convergence = (thetaNew_ - thetaPrev_).cwiseAbs().mean();
    thetaPrev_ = thetaNew_;
    if (in.weighing || meanError > options_.errorThreshold ||
        convergence > options_.convergenceThreshold) {
        // The candidate window's W^T W, without touching the window until it is accepted.
        candidateGram_ = gram_;
        candidateGram_.noalias() += in.K_E.transpose() * in.K_E;
        if (window_.full()) {
            const auto oldest = window_.regressor(0);
            candidateGram_.noalias() -= oldest.transpose() * oldest;
        }
        const int candidateCount = window_.full() ? window_.size() : window_.size() + 1;
        if (candidateGram_.rows() == 1) {
            lastCondition_ = 1.0;
        } else {
            eigenSolver_.compute(candidateGram_, Eigen::EigenvaluesOnly);
            lastCondition_ = conditionFromGramEigenvalues(
                eigenSolver_.eigenvalues(), 4 * Eigen::Index{candidateCount});
        }
        const double meanSpeed = in.q_dot.cwiseAbs().mean();
        const bool windowGood = windowCondition_ < options_.conditionThreshold;
        if ((lastCondition_ < options_.conditionThreshold || !windowGood) &&
            meanSpeed > options_.velocityThreshold) {
            if (window_.full()) {
                dropOldest();
            }
            append(in.K_E, in.tau_E, in.q_dot);
            windowCondition_ = lastCondition_;
            ++counters_.accepted;
            if (window_.full() && windowCondition_ < options_.conditionThreshold) {
                // Only a window without information gets no factor (a zero regressor with EP = 1,
                // whose cond is 1 by definition): the estimate stays where it was, never a step to
                // 0.
                cholesky_.compute(gram_);
                if (cholesky_.info() == Eigen::Success) {
                    candidate_ = cholesky_.solve(moment_);
                    const bool banded = bandOf(candidate_, candidateSigma_);
                    if (plausible(candidate_, candidateSigma_, banded)) {
                        thetaNew_ = candidate_;
                        if (banded) {
                            uncertainty_ = candidateSigma_;
                        } else {
                            uncertainty_.resize(0);
                        }
                    } else {
                        ++counters_.refused; // the estimate stays where it was
                    }
                }
                ++counters_.solves;
            }
        } else {
            ++counters_.rejected;
        }
    } else if (!window_.empty()) {
        dropOldest();
        ++counters_.dropped;
        // The smaller window's cond is not computed: not known to be good (always 1 for EP = 1).
        windowCondition_ = thetaNew_.size() == 1 ? 1.0 : std::numeric_limits<double>::infinity();
    }
}

} // namespace genu::control
