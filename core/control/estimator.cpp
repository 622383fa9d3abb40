#include "core/control/estimator.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace genu::control {

const char* estimatorKindName(EstimatorKind kind) noexcept
{
    switch (kind) {
    case EstimatorKind::Fixed:
        return "fixed";
    case EstimatorKind::Adaptive:
        return "adaptive";
    case EstimatorKind::WindowLeastSquares:
        return "wls";
    case EstimatorKind::WindowLeastSquaresDirect:
        return "wls-direct";
    case EstimatorKind::RecursiveLeastSquares:
        return "rls";
    }
    return "unknown";
}

namespace detail {

int validatedParameterCount(const Eigen::VectorXd& theta0, const char* what)
{
    const Eigen::Index n = theta0.size();
    if (n < 1 || n > kMaxEstimatedParameters) {
        throw std::invalid_argument(std::string(what) +
            ": the number of estimated parameters EP must be 1.." +
            std::to_string(kMaxEstimatedParameters) + ", got " + std::to_string(n));
    }
    if (!theta0.allFinite()) {
        throw std::invalid_argument(std::string(what) + ": theta0 must be finite");
    }
    return static_cast<int>(n);
}

void requireNonNegative(double value, const char* what)
{
    if (!std::isfinite(value) || value < 0.0) {
        throw std::invalid_argument(
            std::string(what) + " must be finite and >= 0, got " + std::to_string(value));
    }
}

void requirePositiveDefinite(const Eigen::MatrixXd& m, Eigen::Index size, const char* what)
{
    if (m.rows() != size || m.cols() != size) {
        throw std::invalid_argument(std::string(what) + " must be " + std::to_string(size) + " x " +
            std::to_string(size) + ", got " + std::to_string(m.rows()) + " x " +
            std::to_string(m.cols()));
    }
    if (!m.allFinite() || !m.isApprox(m.transpose(), 1e-12)) {
        throw std::invalid_argument(std::string(what) + " must be finite and symmetric");
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(m);
    if (llt.info() != Eigen::Success) {
        throw std::invalid_argument(std::string(what) + " must be positive definite");
    }
}

void resolveBounds(const ParameterBounds& bounds, const Eigen::VectorXd& theta0, const char* what,
    ParameterVector& lower, ParameterVector& upper)
{
    const Eigen::Index ep = theta0.size();
    const double inf = std::numeric_limits<double>::infinity();
    const Eigen::VectorXd l =
        bounds.lower.size() == 0 ? Eigen::VectorXd::Constant(ep, -inf) : bounds.lower;
    const Eigen::VectorXd u =
        bounds.upper.size() == 0 ? Eigen::VectorXd::Constant(ep, inf) : bounds.upper;
    if (l.size() != ep || u.size() != ep || l.hasNaN() || u.hasNaN() ||
        (l.array() > u.array()).any()) {
        throw std::invalid_argument(
            std::string(what) + ": the bounds must have EP entries, lower <= upper");
    }
    if ((theta0.array() < l.array()).any() || (theta0.array() > u.array()).any()) {
        throw std::invalid_argument(std::string(what) + ": theta0 must lie within the bounds");
    }
    lower = l;
    upper = u;
}

} // namespace detail

} // namespace genu::control
