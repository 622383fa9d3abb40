#include "core/identification/relevant_parameters.hpp"

#include "core/identification/base_parameters.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace genu::identification {

RelevantSelection selectRelevantParameters(
    const Eigen::MatrixXd& wBase, const Eigen::VectorXd& phiBase, double threshold)
{
    if (wBase.cols() != phiBase.size() || wBase.cols() == 0) {
        throw std::invalid_argument("the base regressor has " + std::to_string(wBase.cols()) +
            " columns for " + std::to_string(phiBase.size()) + " base parameter values");
    }
    if (!(threshold > 0.0 && threshold <= 1.0)) {
        throw std::invalid_argument("the relevance threshold must be in (0, 100] %");
    }
    const Eigen::Index r = wBase.cols();
    Eigen::VectorXd contribution(r);
    for (Eigen::Index j = 0; j < r; ++j) {
        contribution(j) = wBase.col(j).norm() * std::abs(phiBase(j));
    }
    const double total = contribution.sum();
    const Eigen::VectorXd g = wBase * phiBase;
    const double gNorm = g.norm();
    if (!(total > 0.0) || !(gNorm > 0.0)) {
        throw std::invalid_argument(
            "singular data: the base parameters give no gravitational term (G = 0)");
    }

    std::vector<int> order(static_cast<std::size_t>(r));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
        [&](int a, int b) { return contribution(a) > contribution(b); });

    RelevantSelection selection;
    Eigen::VectorXd gPartial = Eigen::VectorXd::Zero(wBase.rows());
    Eigen::MatrixXd subset(wBase.rows(), 0);
    double cumulative = 0.0;
    for (const int j : order) {
        RankedParameter p;
        p.base = j;
        p.contribution = contribution(j);
        p.share = contribution(j) / total;
        cumulative += p.share;
        p.cumulativeShare = cumulative;
        gPartial += wBase.col(j) * phiBase(j);
        p.influence = gPartial.norm() / gNorm;
        subset.conservativeResize(Eigen::NoChange, subset.cols() + 1);
        subset.col(subset.cols() - 1) = wBase.col(j);
        p.condition = conditionNumber(subset);
        const bool reached =
            !selection.relevant.empty() && selection.ranking.back().cumulativeShare >= threshold;
        if (!reached) {
            selection.relevant.push_back(j);
            selection.influence = p.influence;
            selection.condition = p.condition;
        }
        selection.ranking.push_back(p);
    }
    return selection;
}

LeastSquaresEstimate estimateLeastSquares(const Eigen::MatrixXd& w, const Eigen::VectorXd& t)
{
    if (w.rows() != t.size()) {
        throw std::invalid_argument("the right-hand side has " + std::to_string(t.size()) +
            " rows for a regressor of " + std::to_string(w.rows()) + " rows");
    }
    if (w.rows() <= w.cols()) {
        throw std::invalid_argument("too few rows: " + std::to_string(w.rows()) + " rows for " +
            std::to_string(w.cols()) +
            " parameters (more rows than parameters needed for a residual)");
    }
    if (!w.allFinite() || !t.allFinite()) {
        throw std::invalid_argument("the data have a non-finite value");
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(w);
    if (qr.rank() < w.cols()) {
        throw std::invalid_argument("singular data: the regressor has rank " +
            std::to_string(qr.rank()) + " for " + std::to_string(w.cols()) + " parameters");
    }
    LeastSquaresEstimate e;
    e.values = qr.solve(t);
    const Eigen::VectorXd residual = t - w * e.values;
    const double squared = residual.squaredNorm();
    const auto rows = static_cast<double>(w.rows());
    e.residualRms = std::sqrt(squared / rows);
    const double sigma2 = squared / (rows - static_cast<double>(w.cols()));
    // (W^T W)^-1 = (R^T R)^-1 permuted back: from the QR, without forming W^T W (which squares
    // cond).
    const Eigen::Index n = w.cols();
    const Eigen::MatrixXd rInverse =
        qr.matrixR().topLeftCorner(n, n).triangularView<Eigen::Upper>().solve(
            Eigen::MatrixXd::Identity(n, n));
    const Eigen::MatrixXd covariancePermuted = rInverse * rInverse.transpose();
    const Eigen::MatrixXd covariance =
        qr.colsPermutation() * covariancePermuted * qr.colsPermutation().transpose();
    e.standardDeviations = (sigma2 * covariance.diagonal()).cwiseSqrt();
    e.condition = conditionNumber(w);
    return e;
}

} // namespace genu::identification
