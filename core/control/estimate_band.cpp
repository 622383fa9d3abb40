#include "core/control/estimate_band.hpp"

#include <algorithm>
#include <cmath>

namespace genu::control {

void BandSums::configure(int parameterCount)
{
    gram_.setZero(parameterCount, parameterCount);
    lagGram_.setZero(parameterCount, parameterCount);
    moment_.setZero(parameterCount);
    lagMomentNow_.setZero(parameterCount);
    lagMomentBefore_.setZero(parameterCount);
    for (std::size_t i = 0; i < 4; ++i) {
        coulomb_[i].setZero(parameterCount);
        viscous_[i].setZero(parameterCount);
        previousRow_[i].setZero(parameterCount);
    }
    work_.setZero(parameterCount);
    clear();
}

void BandSums::clear() noexcept
{
    gram_.setZero();
    lagGram_.setZero();
    moment_.setZero();
    lagMomentNow_.setZero();
    lagMomentBefore_.setZero();
    for (std::size_t i = 0; i < 4; ++i) {
        coulomb_[i].setZero();
        viscous_[i].setZero();
    }
    squares_ = lagSquares_ = rows_ = lagRows_ = 0.0;
    havePrevious_.fill(false);
}

void BandSums::scale(double factor) noexcept
{
    gram_ *= factor;
    lagGram_ *= factor;
    moment_ *= factor;
    lagMomentNow_ *= factor;
    lagMomentBefore_ *= factor;
    for (std::size_t i = 0; i < 4; ++i) {
        coulomb_[i] *= factor;
        viscous_[i] *= factor;
    }
    squares_ *= factor;
    lagSquares_ *= factor;
    rows_ *= factor;
    lagRows_ *= factor;
}

void BandSums::add(const EstimatedRegressor& K_E, const Eigen::Vector4d& tau_E,
    const Eigen::Vector4d& qDot) noexcept
{
    for (int i = 0; i < 4; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const auto row = K_E.row(i);
        const double force = tau_E[i];
        if (!(row.squaredNorm() > 0.0) || !std::isfinite(force)) {
            havePrevious_[k] = false;
            continue;
        }
        gram_.noalias() += row.transpose() * row;
        moment_.noalias() += force * row.transpose();
        squares_ += force * force;
        const double sign = qDot[i] > 0.0 ? 1.0 : (qDot[i] < 0.0 ? -1.0 : 0.0);
        coulomb_[k].noalias() += sign * row.transpose();
        viscous_[k].noalias() += qDot[i] * row.transpose();
        rows_ += 1.0;
        if (havePrevious_[k]) {
            lagSquares_ += force * previousForce_[i];
            lagMomentNow_.noalias() += previousForce_[i] * row.transpose();
            lagMomentBefore_.noalias() += force * previousRow_[k].transpose();
            lagGram_.noalias() += row.transpose() * previousRow_[k];
            lagRows_ += 1.0;
        }
        previousRow_[k] = row;
        previousForce_[i] = force;
        havePrevious_[k] = true;
    }
}

double BandSums::residualVariance(const ParameterVector& theta) const noexcept
{
    const double dof = rows_ - static_cast<double>(theta.size());
    if (!(dof > 0.0)) {
        return 0.0;
    }
    // sum (tau - K theta)^2 = sum tau^2 - 2 theta^T sum K^T tau + theta^T G theta (clamped:
    // round-off).
    const double squares = squares_ - 2.0 * theta.dot(moment_) + theta.dot(gram_ * theta);
    return std::max(0.0, squares) / dof;
}

double BandSums::residualCorrelation(const ParameterVector& theta) const noexcept
{
    const double squares = squares_ - 2.0 * theta.dot(moment_) + theta.dot(gram_ * theta);
    if (!(squares > 0.0) || !(lagRows_ > 0.0)) {
        return 0.0;
    }
    // sum r_t r_{t-1} over consecutive rows, against sum r_t^2 (the same series one row longer).
    const double lag = lagSquares_ - theta.dot(lagMomentNow_) - theta.dot(lagMomentBefore_) +
        theta.dot(lagGram_ * theta);
    return std::clamp(lag / squares, 0.0, kMaximumResidualCorrelation);
}

bool BandSums::standardDeviations(const FrictionUncertainty& friction, const ParameterVector& theta,
    ParameterVector& out) noexcept
{
    const Eigen::Index ep = gram_.rows();
    cholesky_.compute(gram_);
    if (cholesky_.info() != Eigen::Success || !(rows_ > static_cast<double>(ep)) ||
        theta.size() != ep) {
        return false;
    }
    const double rho = residualCorrelation(theta);
    const double variance = residualVariance(theta) * (1.0 + rho) / (1.0 - rho);
    out.setZero(ep);
    for (Eigen::Index j = 0; j < ep; ++j) {
        work_.setZero();
        work_[j] = 1.0;
        cholesky_.solveInPlace(work_);
        out[j] = variance * work_[j];
    }
    for (std::size_t i = 0; i < 4; ++i) {
        const auto a = static_cast<Eigen::Index>(i);
        if (friction.coulomb[a] > 0.0) {
            work_ = coulomb_[i];
            cholesky_.solveInPlace(work_);
            out += (friction.coulomb[a] * work_).cwiseAbs2();
        }
        if (friction.viscous[a] > 0.0) {
            work_ = viscous_[i];
            cholesky_.solveInPlace(work_);
            out += (friction.viscous[a] * work_).cwiseAbs2();
        }
    }
    out = out.cwiseMax(0.0).cwiseSqrt();
    return out.allFinite();
}

} // namespace genu::control
