#pragma once

// Window-based least squares, the paper's Algorithm 1 (eq. 25-27), as design/algorithms.md states
// it, with one rule for EP > 1 that the paper (EP = 1, where cond is 1 by definition) never needed:
// the condition gate keeps a well-conditioned window (cond < nt) from getting worse, while a window
// that is not yet well conditioned (one sample of 4 rows cannot be, for EP = 4) keeps taking
// samples; a full window is solved only when its cond is below nt. For EP = 1 this is the paper's
// algorithm unchanged (docs/leg-mass.md). This implementation keeps the normal equations of the
// window, W^T W and W^T T, up to date as samples enter and leave (O(EP^2) per tick plus an EP x EP
// eigenvalue problem), instead of decomposing the 4S x EP stacked matrix; WindowLeastSquaresDirect
// is the literal definition it is tested against.

#include "core/control/estimate_band.hpp"
#include "core/control/estimator.hpp"
#include "core/control/sample_window.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace genu::control {

struct WindowLeastSquaresOptions {
    Eigen::VectorXd theta0;              // theta_new = theta_prev = theta0 at start, EP x 1
    int windowSize = 400;                // S: samples in a full window, >= EP
    double errorThreshold = 0.001;       // et: mean |e_i| that starts identification (m)
    double convergenceThreshold = 0.001; // ct: mean |theta_new - theta_prev| that keeps it going
    double conditionThreshold = 400.0;   // nt: a candidate window must have cond(W) < nt
    double velocityThreshold = 0.001;    // qpt: a sample needs mean |q_dot_i| > qpt (m/s)
    FrictionUncertainty friction;        // for the band (estimate_band.hpp)
    ParameterBounds bounds; // a solution outside them, or too uncertain for them, is refused
};

// Throws std::invalid_argument naming the first invalid option; returns EP.
int validateWindowLeastSquaresOptions(const WindowLeastSquaresOptions& options, const char* what);

// cond(W) of design/algorithms.md from the eigenvalues (ascending) of W^T W, when W has `rows`
// rows: the ratio of the extreme singular values over the min(rows, EP) largest ones; 1 for EP = 1;
// infinity when the smallest of them is zero.
double conditionFromGramEigenvalues(
    const ParameterVector& ascendingEigenvalues, Eigen::Index rows) noexcept;

class WindowLeastSquares final : public Estimator {
public:
    // Throws std::invalid_argument on invalid options.
    void configure(const WindowLeastSquaresOptions& options);

    EstimatorKind kind() const noexcept override { return EstimatorKind::WindowLeastSquares; }
    int parameterCount() const noexcept override { return static_cast<int>(thetaNew_.size()); }
    void reset(const ParameterVector& theta0) noexcept override;
    void restart(const ParameterVector& theta) noexcept override;
    void step(const EstimatorInput& input) noexcept override;
    const ParameterVector& estimate() const noexcept override { return thetaNew_; }
    // The standard deviations of the last solution (estimate_band.hpp: the window's residuals,
    // their autocorrelation and the friction model's uncertainty). Empty before the first solution.
    ParameterVector uncertainty() const noexcept override { return uncertainty_; }
    EstimatorCounters counters() const noexcept override { return counters_; }

    int windowCount() const noexcept { return window_.size(); }
    // cond of the last candidate window examined (0 before the first).
    double lastCondition() const noexcept { return lastCondition_; }
    // cond of the window as it stands (infinity when not known to be below nt: empty, or shrunk).
    double windowCondition() const noexcept { return windowCondition_; }

private:
    void dropOldest() noexcept;
    void append(const EstimatedRegressor& K_E, const Eigen::Vector4d& tau_E,
        const Eigen::Vector4d& qDot) noexcept;
    // When every sample left in the window entered since the current epoch began, the shadow sums
    // (built by additions only) are the sums of the window: they replace the running ones, which
    // carry the round-off of every subtraction, and a new epoch begins. So the sums are rebuilt
    // once per window length of drops at O(EP^2) per tick, without a periodic O(S EP^2) spike.
    void refreshSumsIfEpochComplete() noexcept;
    // The band of a solution of this window, from the window's samples; false when it has none.
    bool bandOf(const ParameterVector& theta, ParameterVector& sigma) noexcept;
    // Within the bounds, and pinned down to a band narrower than a quarter of their span.
    bool plausible(
        const ParameterVector& theta, const ParameterVector& sigma, bool banded) const noexcept;

    WindowLeastSquaresOptions options_;
    SampleWindow window_;
    ParameterVector lower_; // the bounds (infinite where there are none)
    ParameterVector upper_;
    ParameterVector candidate_; // a solution before the bounds accept it
    ParameterVector candidateSigma_;
    ParameterVector thetaNew_;  // theta_{k+1}
    ParameterVector thetaPrev_; // theta_k
    ParameterMatrix gram_;      // W^T W of the window
    ParameterVector moment_;    // W^T T of the window
    ParameterMatrix shadowGram_;
    ParameterVector shadowMoment_;
    std::uint64_t epochStart_ = 0; // sequence number of the first sample of the current epoch
    ParameterMatrix candidateGram_;
    Eigen::SelfAdjointEigenSolver<ParameterMatrix> eigenSolver_;
    Eigen::LLT<ParameterMatrix> cholesky_;
    BandSums band_;
    ParameterVector uncertainty_;
    double lastCondition_ = 0.0;
    double windowCondition_ = 0.0;
    EstimatorCounters counters_;
};

} // namespace genu::control
