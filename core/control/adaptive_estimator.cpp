#include "core/control/adaptive_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace genu::control {

void AdaptiveEstimator::configure(const AdaptiveEstimatorOptions& options)
{
    const int ep = detail::validatedParameterCount(options.theta0, "adaptive estimator");
    detail::requirePositiveDefinite(options.gamma0, ep, "adaptive estimator: Gamma0");
    detail::requireNonNegative(options.lambda1, "adaptive estimator: lambda1");
    detail::resolveBounds(options.bounds, options.theta0, "adaptive estimator", lower_, upper_);
    if (!(options.maxStepSeconds > 0.0) || !std::isfinite(options.maxStepSeconds)) {
        throw std::invalid_argument(
            "adaptive estimator: the largest step must be a positive number of seconds");
    }
    maxStep_ = options.maxStepSeconds;
    gamma0_ = options.gamma0;
    lambda1_ = options.lambda1;
    theta_ = options.theta0;
    regressorTimesS1_.setZero(ep);
    counters_ = {};
}

void AdaptiveEstimator::reset(const ParameterVector& theta0) noexcept
{
    restart(theta0);
    counters_ = {};
}

void AdaptiveEstimator::restart(const ParameterVector& theta) noexcept
{
    theta_ = theta.cwiseMax(lower_).cwiseMin(upper_);
}

void AdaptiveEstimator::step(const EstimatorInput& in) noexcept
{
    ++counters_.steps;
    // A non-finite or negative period (a clock fault) must not integrate; the worker counts it.
    if (!(in.dt > 0.0) || !std::isfinite(in.dt)) {
        ++counters_.rejected;
        return;
    }
    const Eigen::Vector4d s1 = in.e_dot + lambda1_ * in.e;
    regressorTimesS1_.noalias() = in.K_E.transpose() * s1;
    const double dt = std::min(in.dt, maxStep_);
    theta_.noalias() -= dt * (gamma0_ * regressorTimesS1_);
    theta_ = theta_.cwiseMax(lower_).cwiseMin(upper_);
    ++counters_.accepted;
}

} // namespace genu::control
