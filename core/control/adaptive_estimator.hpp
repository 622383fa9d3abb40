#pragma once

// Bayard-Wen adaptive law (the paper's eq. 22-24) with Y = K_E:
//   theta_hat <- theta_hat - dt Gamma0 Y^T s1,   s1 = e_dot + lambda1 e,
// integrated with the measured period dt of each tick (algorithms.md, "Adaptive controller"), with
// two guards the law itself lacks: dt is capped (after a stall one step must not integrate the
// whole interruption at once), and theta is projected onto a box of plausible values after every
// step (parameter projection: a mass never goes negative, nor beyond what the platform can carry).

#include "core/control/estimator.hpp"

namespace genu::control {

struct AdaptiveEstimatorOptions {
    Eigen::VectorXd theta0; // initial estimate, EP x 1
    Eigen::MatrixXd
        gamma0; // Gamma0: adaptation gain, EP x EP, symmetric positive definite (unit^2 / (N s))
    double lambda1 = 1.0;         // lambda1: weight of e in s1 (1/s), >= 0
    ParameterBounds bounds;       // the box theta stays in (theta0 inside)
    double maxStepSeconds = 0.02; // the largest dt one step integrates (s), > 0
};

class AdaptiveEstimator final : public Estimator {
public:
    // Throws std::invalid_argument on invalid options.
    void configure(const AdaptiveEstimatorOptions& options);

    EstimatorKind kind() const noexcept override { return EstimatorKind::Adaptive; }
    int parameterCount() const noexcept override { return static_cast<int>(theta_.size()); }
    void reset(const ParameterVector& theta0) noexcept override;
    void restart(const ParameterVector& theta) noexcept override;
    void step(const EstimatorInput& input) noexcept override;
    const ParameterVector& estimate() const noexcept override { return theta_; }
    EstimatorCounters counters() const noexcept override { return counters_; }

private:
    ParameterMatrix gamma0_;
    double lambda1_ = 0.0;
    ParameterVector lower_;
    ParameterVector upper_;
    double maxStep_ = 0.0;
    ParameterVector theta_;
    ParameterVector regressorTimesS1_; // Y^T s1, per-tick scratch
    EstimatorCounters counters_;
};

} // namespace genu::control
