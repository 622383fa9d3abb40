#include "core/control/recursive_least_squares.hpp"

#include <stdexcept>
#include <string>

namespace genu::control {

void RecursiveLeastSquares::configure(const RecursiveLeastSquaresOptions& options)
{
    const int ep = detail::validatedParameterCount(options.theta0, "RLS");
    if (!(options.forgettingFactor > 0.0 && options.forgettingFactor <= 1.0)) {
        throw std::invalid_argument("RLS: the forgetting factor lambda_f must be in (0, 1], got " +
            std::to_string(options.forgettingFactor));
    }
    detail::requireNonNegative(options.varianceThreshold, "RLS: variance threshold vt");
    detail::requirePositiveDefinite(options.noiseCovariance, 4, "RLS: noise covariance V");
    if (options.initialCovariance.size() == 0) {
        initialCovariance_ = 1e-5 * ParameterMatrix::Identity(ep, ep);
    } else {
        detail::requirePositiveDefinite(
            options.initialCovariance, ep, "RLS: initial covariance Sigma0");
        initialCovariance_ = options.initialCovariance;
    }
    forgettingFactor_ = options.forgettingFactor;
    varianceThreshold_ = options.varianceThreshold;
    noiseCovariance_ = options.noiseCovariance;
    if (!options.friction.coulomb.allFinite() || !options.friction.viscous.allFinite() ||
        options.friction.coulomb.minCoeff() < 0.0 || options.friction.viscous.minCoeff() < 0.0) {
        throw std::invalid_argument("RLS: the friction uncertainties must be finite and >= 0");
    }
    friction_ = options.friction;
    band_.configure(ep);
    uncertainty_.setZero(ep);
    lambda_.setZero(ep, ep);
    work_.setZero(ep, ep);
    ParameterVector theta0 = options.theta0;
    reset(theta0);
}

void RecursiveLeastSquares::reset(const ParameterVector& theta0) noexcept
{
    theta_ = theta0;
    sigma_ = initialCovariance_;
    band_.clear();
    uncertainty_.resize(0);
    counters_ = {};
}

bool RecursiveLeastSquares::largestEigenvalueBelowThreshold(const ParameterMatrix& m) noexcept
{
    // Cheap exact answers first: the largest eigenvalue is at least the largest diagonal entry and
    // at most the largest absolute row sum (Gershgorin).
    if (m.diagonal().maxCoeff() >= varianceThreshold_) {
        return false;
    }
    if (m.cwiseAbs().rowwise().sum().maxCoeff() < varianceThreshold_) {
        return true;
    }
    work_ = -m;
    work_.diagonal().array() += varianceThreshold_;
    gateCholesky_.compute(work_);
    return gateCholesky_.info() == Eigen::Success;
}

void RecursiveLeastSquares::step(const EstimatorInput& in) noexcept
{
    ++counters_.steps;
    const Eigen::Index ep = theta_.size();
    lambda_ = sigma_ / forgettingFactor_;
    if (largestEigenvalueBelowThreshold(lambda_)) {
        ++counters_.accepted;
        band_.scale(forgettingFactor_);
    } else {
        lambda_ = sigma_;
        ++counters_.rejected;
    }
    const auto& K = in.K_E;
    // P = Lambda K^T (EP x 4); S_k = K P + V; G = P S_k^-1, computed as G^T = S_k^-1 P^T.
    Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxEstimatedParameters, 4> p(ep, 4);
    p.noalias() = lambda_ * K.transpose();
    Eigen::Matrix4d innovation = noiseCovariance_;
    innovation.noalias() += K * p;
    innovationCholesky_.compute(innovation);
    Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxEstimatedParameters> gainTransposed =
        p.transpose();
    innovationCholesky_.solveInPlace(gainTransposed);
    const Eigen::Vector4d residual = in.tau_E - K * theta_;
    theta_.noalias() += gainTransposed.transpose() * residual;
    band_.add(K, in.tau_E, in.q_dot);
    if (!band_.standardDeviations(friction_, theta_, uncertainty_)) {
        uncertainty_.resize(0);
    }
    // Sigma = Lambda - G K Lambda = Lambda - G P^T (Lambda is symmetric).
    sigma_ = lambda_;
    sigma_.noalias() -= gainTransposed.transpose() * p.transpose();
    work_ = 0.5 * (sigma_ + sigma_.transpose());
    sigma_ = work_;
}

} // namespace genu::control
