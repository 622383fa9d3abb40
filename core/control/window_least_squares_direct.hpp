#pragma once

// The literal definition of Algorithm 1 (design/algorithms.md, "WLS"): every tick it stacks the
// candidate window into W (4S x EP) and T, and takes cond(W) and pinv(W) T from a singular value
// decomposition. It is the reference WindowLeastSquares is tested and benchmarked against; the
// controller uses WindowLeastSquares.

#include "core/control/estimator.hpp"
#include "core/control/sample_window.hpp"
#include "core/control/window_least_squares.hpp"

#include <Eigen/SVD>

namespace genu::control {

class WindowLeastSquaresDirect final : public Estimator {
public:
    // Throws std::invalid_argument on invalid options.
    void configure(const WindowLeastSquaresOptions& options);

    EstimatorKind kind() const noexcept override { return EstimatorKind::WindowLeastSquaresDirect; }
    int parameterCount() const noexcept override { return static_cast<int>(thetaNew_.size()); }
    void reset(const ParameterVector& theta0) noexcept override;
    void restart(const ParameterVector& theta) noexcept override;
    void step(const EstimatorInput& input) noexcept override;
    const ParameterVector& estimate() const noexcept override { return thetaNew_; }
    EstimatorCounters counters() const noexcept override { return counters_; }

    int windowCount() const noexcept { return window_.size(); }
    double lastCondition() const noexcept { return lastCondition_; }
    double windowCondition() const noexcept { return windowCondition_; }

private:
    WindowLeastSquaresOptions options_;
    SampleWindow window_;
    ParameterVector thetaNew_;
    ParameterVector thetaPrev_;
    // The candidate stacked in its first 4n rows; the rest stays zero, which changes neither the
    // nonzero singular values nor the least-squares solution, and keeps the size (and the SVD's
    // storage) fixed.
    Eigen::MatrixXd stackedRegressor_; // W, 4S x EP
    Eigen::VectorXd stackedForce_;     // T, 4S
    Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
    ParameterVector projected_; // U^T T
    double lastCondition_ = 0.0;
    double windowCondition_ = 0.0; // as WindowLeastSquares: the rule for EP > 1
    EstimatorCounters counters_;
};

} // namespace genu::control
