#include "core/control/adaptive_estimator.hpp"

#include <cmath>

namespace genu::control {

void AdaptiveEstimator::configure(const AdaptiveEstimatorOptions& options)
{
    const int ep = detail::validatedParameterCount(options.theta0, "adaptive estimator");
    detail::requirePositiveDefinite(options.gamma0, ep, "adaptive estimator: Gamma0");
    detail::requireNonNegative(options.lambda1, "adaptive estimator: lambda1");
    gamma0_ = options.gamma0;
    lambda1_ = options.lambda1;
    theta_ = options.theta0;
    regressorTimesS1_.setZero(ep);
    counters_ = {};
}

void AdaptiveEstimator::reset(const ParameterVector& theta0) noexcept
{
    theta_ = theta0;
    counters_ = {};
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
    theta_.noalias() -= in.dt * (gamma0_ * regressorTimesS1_);
    ++counters_.accepted;
}

} // namespace genu::control
