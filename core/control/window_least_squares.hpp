#pragma once

// Window-based least squares, the paper's Algorithm 1 (eq. 25-27), exactly as design/algorithms.md
// states it. This implementation keeps the normal equations of the window, W^T W and W^T T, up to
// date as samples enter and leave (O(EP^2) per tick plus an EP x EP eigenvalue problem), instead of
// decomposing the 4S x EP stacked matrix; WindowLeastSquaresDirect is the literal definition it is
// tested against.

#include "core/control/estimator.hpp"
#include "core/control/sample_window.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace genu::control {

struct WindowLeastSquaresOptions {
    Eigen::VectorXd theta0;             // theta_new = theta_prev = theta0 at start, EP x 1
    int windowSize = 400;               // S: samples in a full window, >= EP
    double errorThreshold = 0.001;      // et: mean |e_i| that starts identification (m)
    double convergenceThreshold = 0.001; // ct: mean |theta_new - theta_prev| that keeps it going
    double conditionThreshold = 400.0;  // nt: a candidate window must have cond(W) < nt
    double velocityThreshold = 0.001;   // qpt: a sample needs mean |q_dot_i| > qpt (m/s)
};

// Throws std::invalid_argument naming the first invalid option; returns EP.
int validateWindowLeastSquaresOptions(const WindowLeastSquaresOptions& options, const char* what);

// cond(W) of design/algorithms.md from the eigenvalues (ascending) of W^T W, when W has `rows` rows:
// the ratio of the extreme singular values over the min(rows, EP) largest ones; 1 for EP = 1;
// infinity when the smallest of them is zero.
double conditionFromGramEigenvalues(const ParameterVector& ascendingEigenvalues, Eigen::Index rows) noexcept;

class WindowLeastSquares final : public Estimator {
public:
    // Throws std::invalid_argument on invalid options.
    void configure(const WindowLeastSquaresOptions& options);

    EstimatorKind kind() const noexcept override { return EstimatorKind::WindowLeastSquares; }
    int parameterCount() const noexcept override { return static_cast<int>(thetaNew_.size()); }
    void reset(const ParameterVector& theta0) noexcept override;
    void step(const EstimatorInput& input) noexcept override;
    const ParameterVector& estimate() const noexcept override { return thetaNew_; }
    // The standard errors of the last solution: sqrt(s^2 [(W^T W)^-1]_jj), s^2 = RSS / (4S - EP)
    // the residual variance of the window's fit. It counts the noise and the model error the fit
    // leaves in the residual, not a bias the regressor absorbs (on the twin, unmodelled friction
    // shifts the leg mass by about 1 kg with a standard error of 0.05 kg): the band is the
    // estimate's spread, not a bound on its error. Empty before the first solution.
    ParameterVector uncertainty() const noexcept override { return uncertainty_; }
    EstimatorCounters counters() const noexcept override { return counters_; }

    int windowCount() const noexcept { return window_.size(); }
    // cond of the last candidate window examined (0 before the first).
    double lastCondition() const noexcept { return lastCondition_; }

private:
    void dropOldest() noexcept;
    void append(const EstimatedRegressor& K_E, const Eigen::Vector4d& tau_E) noexcept;
    // When every sample left in the window entered since the current epoch began, the shadow sums
    // (built by additions only) are the sums of the window: they replace the running ones, which
    // carry the round-off of every subtraction, and a new epoch begins. So the sums are rebuilt
    // once per window length of drops at O(EP^2) per tick, without a periodic O(S EP^2) spike.
    void refreshSumsIfEpochComplete() noexcept;
    // The standard errors of the solution just computed (cholesky_ holds W^T W's factor).
    void updateUncertainty() noexcept;

    WindowLeastSquaresOptions options_;
    SampleWindow window_;
    ParameterVector thetaNew_;  // theta_{k+1}
    ParameterVector thetaPrev_; // theta_k
    ParameterMatrix gram_;      // W^T W of the window
    ParameterVector moment_;    // W^T T of the window
    double forceSquares_ = 0.0; // T^T T of the window (N^2)
    ParameterMatrix shadowGram_;
    ParameterVector shadowMoment_;
    double shadowForceSquares_ = 0.0;
    std::uint64_t epochStart_ = 0; // sequence number of the first sample of the current epoch
    ParameterMatrix candidateGram_;
    Eigen::SelfAdjointEigenSolver<ParameterMatrix> eigenSolver_;
    Eigen::LLT<ParameterMatrix> cholesky_;
    ParameterMatrix inverseGram_;
    ParameterVector uncertainty_;
    double lastCondition_ = 0.0;
    EstimatorCounters counters_;
};

} // namespace genu::control
