#include "core/control/fixed_estimator.hpp"

namespace genu::control {

void FixedEstimator::configure(const FixedEstimatorOptions& options)
{
    detail::validatedParameterCount(options.theta0, "fixed estimator");
    theta_ = options.theta0;
    counters_ = {};
}

void FixedEstimator::reset(const ParameterVector& theta0) noexcept
{
    theta_ = theta0;
    counters_ = {};
}

void FixedEstimator::step(const EstimatorInput&) noexcept { ++counters_.steps; }

} // namespace genu::control
