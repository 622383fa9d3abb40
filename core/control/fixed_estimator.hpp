#pragma once

#include "core/control/estimator.hpp"

namespace genu::control {

struct FixedEstimatorOptions {
    Eigen::VectorXd theta0; // the held estimate, EP x 1 (PD+G: Phi_rel(1:EP))
};

// The PD+G baseline (algorithms.md, "Control law"): theta_hat stays at theta0.
class FixedEstimator final : public Estimator {
public:
    // Throws std::invalid_argument on invalid options.
    void configure(const FixedEstimatorOptions& options);

    EstimatorKind kind() const noexcept override { return EstimatorKind::Fixed; }
    int parameterCount() const noexcept override { return static_cast<int>(theta_.size()); }
    void reset(const ParameterVector& theta0) noexcept override;
    void restart(const ParameterVector& theta) noexcept override { theta_ = theta; }
    void step(const EstimatorInput& input) noexcept override;
    const ParameterVector& estimate() const noexcept override { return theta_; }
    EstimatorCounters counters() const noexcept override { return counters_; }

private:
    ParameterVector theta_;
    EstimatorCounters counters_;
};

} // namespace genu::control
