#include "core/control/window_least_squares_direct.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace genu::control {

void WindowLeastSquaresDirect::configure(const WindowLeastSquaresOptions& options)
{
    const int ep = validateWindowLeastSquaresOptions(options, "WLS (direct)");
    if (!options.bounds.empty()) {
        // The reference is the algorithm as written; the bounds are WindowLeastSquares' guard.
        throw std::invalid_argument("WLS (direct): the literal algorithm takes no bounds");
    }
    options_ = options;
    window_.configure(options.windowSize, ep);
    const Eigen::Index rows = 4 * static_cast<Eigen::Index>(options.windowSize);
    stackedRegressor_.setZero(rows, ep);
    stackedForce_.setZero(rows);
    svd_ = Eigen::JacobiSVD<Eigen::MatrixXd>(rows, ep, Eigen::ComputeThinU | Eigen::ComputeThinV);
    projected_.setZero(ep);
    ParameterVector theta0 = options.theta0;
    reset(theta0);
}

void WindowLeastSquaresDirect::reset(const ParameterVector& theta0) noexcept
{
    thetaNew_ = theta0;
    thetaPrev_ = theta0;
    window_.clear();
    lastCondition_ = 0.0;
    windowCondition_ = std::numeric_limits<double>::infinity();
    counters_ = {};
}

void WindowLeastSquaresDirect::restart(const ParameterVector& theta) noexcept
{
    thetaNew_ = theta;
    thetaPrev_ = theta;
    window_.clear();
    windowCondition_ = std::numeric_limits<double>::infinity();
}

void WindowLeastSquaresDirect::step(const EstimatorInput& in) noexcept
{
    ++counters_.steps;
    const double meanError = in.e.cwiseAbs().mean();
    const double convergence = (thetaNew_ - thetaPrev_).cwiseAbs().mean();
    thetaPrev_ = thetaNew_;
    if (!(in.weighing || meanError > options_.errorThreshold ||
            convergence > options_.convergenceThreshold)) {
        if (!window_.empty()) {
            window_.popFront();
            ++counters_.dropped;
            windowCondition_ =
                thetaNew_.size() == 1 ? 1.0 : std::numeric_limits<double>::infinity();
        }
        return;
    }
    // Candidate: the window without its oldest sample when full, then this sample.
    const int first = window_.full() ? 1 : 0;
    Eigen::Index row = 0;
    for (int i = first; i < window_.size(); ++i, row += 4) {
        stackedRegressor_.middleRows<4>(row) = window_.regressor(i);
        stackedForce_.segment<4>(row) = window_.force(i);
    }
    stackedRegressor_.middleRows<4>(row) = in.K_E;
    stackedForce_.segment<4>(row) = in.tau_E;
    row += 4;
    const Eigen::Index stackedRows = row;
    stackedRegressor_.bottomRows(stackedRegressor_.rows() - row).setZero();
    stackedForce_.tail(stackedForce_.size() - row).setZero();

    svd_.compute(stackedRegressor_, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const auto& sigma = svd_.singularValues(); // descending
    const Eigen::Index ep = sigma.size();
    if (ep == 1) {
        lastCondition_ = 1.0;
    } else {
        const double smallest = sigma[std::min(stackedRows, ep) - 1];
        lastCondition_ =
            smallest > 0.0 ? sigma[0] / smallest : std::numeric_limits<double>::infinity();
    }
    const double meanSpeed = in.q_dot.cwiseAbs().mean();
    const bool windowGood = windowCondition_ < options_.conditionThreshold;
    if (!((lastCondition_ < options_.conditionThreshold || !windowGood) &&
            meanSpeed > options_.velocityThreshold)) {
        ++counters_.rejected;
        return;
    }
    if (window_.full()) {
        window_.popFront();
    }
    window_.pushBack(in.K_E, in.tau_E, in.q_dot);
    windowCondition_ = lastCondition_;
    ++counters_.accepted;
    if (window_.full() && windowCondition_ < options_.conditionThreshold) {
        // pinv(W) T = V diag(1/sigma) U^T T over the singular values above Eigen's rank threshold.
        const double threshold = sigma[0] * static_cast<double>(stackedRegressor_.rows()) *
            std::numeric_limits<double>::epsilon();
        // A window with no information (all singular values zero) solves nothing: the estimate
        // stays.
        if (sigma[0] > 0.0) {
            projected_.noalias() = svd_.matrixU().transpose() * stackedForce_;
            for (Eigen::Index j = 0; j < ep; ++j) {
                projected_[j] =
                    sigma[j] > threshold && sigma[j] > 0.0 ? projected_[j] / sigma[j] : 0.0;
            }
            thetaNew_.noalias() = svd_.matrixV() * projected_;
        }
        ++counters_.solves;
    }
}

} // namespace genu::control
