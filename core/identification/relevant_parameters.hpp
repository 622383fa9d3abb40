#pragma once

// Relevant parameters (the paper's section 2.6, eq. 20, Fig. 6) and the least-squares estimate of a
// parameter set (algorithms.md "Offline identification", steps 5-6). Offline code: may allocate and
// throw.

#include <Eigen/Core>

#include <vector>

namespace genu::identification {

// One base parameter in the contribution ranking, with the figures of the leading set ending at it.
struct RankedParameter {
    int base = 0; // index into the base parameters (column of W_base)
    double contribution =
        0.0;            // ||W_base[:, base] * Phi_base[base]||_2 over the stacked rows (N or N m)
    double share = 0.0; // contribution / sum of all contributions (0..1)
    double cumulativeShare = 0.0; // sum of the shares up to this one
    double influence =
        0.0; // eq. 20: ||G'|| / ||G|| with G' from the set up to this one (0..1, may exceed 1)
    double condition = 0.0; // cond(W_base[:, set up to this one])
};

struct RelevantSelection {
    std::vector<RankedParameter> ranking; // every base parameter, by contribution, descending
    std::vector<int> relevant; // the smallest leading set of the ranking reaching the threshold
    double influence = 0.0;    // eq. 20 of that set
    double condition = 0.0;    // cond(W_rel)
};

// Ranks the base parameters by contribution (Euclidean norm of W_base[:, j] Phi_base_j over the
// stacked data, ties kept in base order) and keeps the smallest leading set whose cumulative share
// of the total contribution reaches threshold (0 < threshold <= 1, e.g. 0.95). Throws
// std::invalid_argument on mismatched sizes, a threshold outside (0, 1] or an all-zero G.
RelevantSelection selectRelevantParameters(
    const Eigen::MatrixXd& wBase, const Eigen::VectorXd& phiBase, double threshold);

// Least squares T = W Phi: Phi = pinv(W) T, with sigma^2 = ||T - W Phi||^2 / (rows - columns) and
// standard deviations sqrt(diag(sigma^2 (W^T W)^-1)).
struct LeastSquaresEstimate {
    Eigen::VectorXd values;
    Eigen::VectorXd standardDeviations;
    double residualRms = 0.0; // sqrt(||T - W Phi||^2 / rows)
    double condition = 0.0;   // cond(W)
};

// Throws std::invalid_argument when the sizes differ, rows <= columns, a value is not finite or W
// is rank deficient (then the parameters are not identifiable from these data).
LeastSquaresEstimate estimateLeastSquares(const Eigen::MatrixXd& w, const Eigen::VectorXd& t);

} // namespace genu::identification
