#pragma once

// Recursive least squares with a forgetting factor, the paper's Algorithm 2 (eq. 28-33), exactly as
// design/algorithms.md states it:
//   Lambda = Sigma / lambda_f if max eigenvalue(Sigma / lambda_f) < vt, else Sigma
//   S_k = K_E Lambda K_E^T + V,  G_k = Lambda K_E^T S_k^-1
//   theta += G_k (tau_E - K_E theta),  Sigma = Lambda - G_k K_E Lambda
// The variance gate is what stops windup when excitation stops: Sigma grows by 1/lambda_f per tick
// only while its largest eigenvalue stays below vt lambda_f. Sigma is symmetrized after every
// update: with the gate bounding it above and V > 0 bounding S_k below, that keeps it symmetric
// positive definite over hours of ticks (tested over an hour at 1 kHz) at a third of the Joseph
// form's cost. Sigma is the recursion's covariance for the configured V, not the estimate's
// uncertainty: the band comes from the data (estimate_band.hpp), over the same rows weighted by the
// same forgetting, with the residual before each update (algorithms.md, "RLS").

#include "core/control/estimate_band.hpp"
#include "core/control/estimator.hpp"

#include <Eigen/Cholesky>

namespace genu::control {

struct RecursiveLeastSquaresOptions {
    Eigen::VectorXd theta0;          // initial estimate, EP x 1
    double forgettingFactor = 0.999; // lambda_f in (0, 1]
    double varianceThreshold =
        0.001; // vt: bound on the largest eigenvalue of Sigma / lambda_f, >= 0
    Eigen::Matrix4d noiseCovariance =
        0.01 * Eigen::Matrix4d::Identity(); // V (N^2), positive definite
    Eigen::MatrixXd initialCovariance;      // Sigma0, EP x EP positive definite; empty: 1e-5 I_EP
    FrictionUncertainty friction;           // for the band
};

class RecursiveLeastSquares final : public Estimator {
public:
    // Throws std::invalid_argument on invalid options.
    void configure(const RecursiveLeastSquaresOptions& options);

    EstimatorKind kind() const noexcept override { return EstimatorKind::RecursiveLeastSquares; }
    int parameterCount() const noexcept override { return static_cast<int>(theta_.size()); }
    void reset(const ParameterVector& theta0) noexcept override;
    void restart(const ParameterVector& theta) noexcept override { theta_ = theta; }
    void step(const EstimatorInput& input) noexcept override;
    const ParameterVector& estimate() const noexcept override { return theta_; }
    // The band's standard deviations (estimate_band.hpp); empty until the rows taught determine
    // them.
    ParameterVector uncertainty() const noexcept override { return uncertainty_; }
    EstimatorCounters counters() const noexcept override { return counters_; }

    const ParameterMatrix& covariance() const noexcept { return sigma_; }

private:
    // max eigenvalue(m) < vt for symmetric m: vt I - m positive definite, by Cholesky.
    bool largestEigenvalueBelowThreshold(const ParameterMatrix& m) noexcept;

    double forgettingFactor_ = 1.0;
    double varianceThreshold_ = 0.0;
    Eigen::Matrix4d noiseCovariance_ = Eigen::Matrix4d::Identity();
    ParameterMatrix initialCovariance_;
    ParameterVector theta_;
    ParameterMatrix sigma_;  // Sigma, EP x EP
    ParameterMatrix lambda_; // Lambda, EP x EP
    ParameterMatrix work_;   // EP x EP scratch
    Eigen::LLT<ParameterMatrix> gateCholesky_;
    Eigen::LLT<Eigen::Matrix4d> innovationCholesky_;
    FrictionUncertainty friction_;
    BandSums band_;
    ParameterVector uncertainty_;
    EstimatorCounters counters_;
};

} // namespace genu::control
