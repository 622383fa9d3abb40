#pragma once

// Base parameters of a stacked linear regressor T = W Phi (the paper's eq. 15-18, section 2.5), by
// the priority-order rule of algorithms.md "Offline identification", step 3-4: null columns
// removed, rank by SVD, then the columns taken one by one in a fixed priority order, a column kept
// as "leading" when it raises the rank, every other non-null column written as a least-squares
// combination of the leading ones. Each base parameter is then
//   Phi_base_j = Phi[leading_j] + sum_d beta_jd Phi[d]     (d over the dependent columns)
// and W_base = W[:, leading] reproduces W Phi for every Phi: W Phi = W_base Phi_base.
// Offline code: dynamic sizes, may allocate and throw.

#include "core/model/robot_description.hpp"

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

namespace genu::identification {

// The tolerances, all relative so that the result does not depend on the units of the data.
struct BaseParameterOptions {
    // Column k is null when ||W[:, k]|| <= nullColumnTolerance * max_k ||W[:, k]||.
    double nullColumnTolerance = 1e-10;
    // A singular value counts towards the rank when sigma_i > rankTolerance * sigma_max. The same
    // bound is used for the priority selection: a column is leading when its component orthogonal
    // to the leading columns so far has norm > rankTolerance * its own norm.
    double rankTolerance = 1e-9;
    // beta_jd is round-off and dropped when |beta_jd| ||W[:, leading_j]|| <= coefficientTolerance
    // ||W[:, d]|| (its share of column d is negligible).
    double coefficientTolerance = 1e-9;
};

// One base parameter: its leading parameter (whose column of W is the regressor column) and its
// expression over the parameters of W. terms[0] is the leading parameter with coefficient 1; the
// dependent parameters follow in column order.
struct BaseParameter {
    int leading = 0;
    std::vector<model::ParameterTerm> terms;
};

struct BaseParameterSet {
    int parameterCount = 0;             // columns of W
    std::vector<int> nullParameters;    // null columns, ascending
    std::vector<int> nonNullParameters; // the others, ascending
    int rank = 0;                       // rank of W by SVD
    // sigma_max / sigma_min of W without its null columns (the paper's cond(W_G), 8.64e33 there:
    // a round-off figure that only says the non-null columns are dependent).
    double conditionFull = 0.0;
    double conditionBase = 0.0; // cond(W_base)
    std::vector<BaseParameter>
        parameters;                // rank of them, in the priority order of their leading columns
    Eigen::MatrixXd baseRegressor; // W_base = the leading columns of W, in that order
};

// Checks W (finite, at least as many rows as columns, not all zero) and computes the base
// parameters. priority: a permutation of 0..W.cols()-1, the order in which columns are offered as
// leading. Throws std::invalid_argument for bad input and std::runtime_error when the SVD rank and
// the priority selection disagree (a singular value too close to the tolerance to decide).
BaseParameterSet identifyBaseParameters(const Eigen::MatrixXd& w, const std::vector<int>& priority,
    const BaseParameterOptions& options = {});

// Phi_base from a full parameter vector Phi (one value per column of W).
Eigen::VectorXd baseParameterValues(const BaseParameterSet& base, const Eigen::VectorXd& phi);

// Singular values of a (tall) matrix, descending; via a QR first so that a tall W stays cheap.
Eigen::VectorXd singularValues(const Eigen::MatrixXd& m);
// sigma_max / sigma_min; infinity when sigma_min is zero.
double conditionNumber(const Eigen::MatrixXd& m);

// The expression of a base parameter with the parameter names, e.g. "mx_m - 0.300 m12 + 0.193 m22":
// coefficients of 1 and -1 (to 1e-9) as the bare name, others with 3 decimals (or 3 significant
// digits in exponent form below 0.001 and from 1000 on).
std::string formatExpression(
    const std::vector<model::ParameterTerm>& terms, const std::vector<std::string>& names);

// The robot's priority order of algorithms.md over its 36 gravitational parameter names (any order
// of the names given): platform (m_m, mx_m, my_m, mz_m); the external rods' masses m12, m22, m32,
// then their first moments (mx12, my12, mz12, mx22, ...); the external cylinders 11, 21, 31 (m, mx,
// my, mz each); the central limb, rod 42 before cylinder 41 as for the external limbs. Returns the
// column indices in that order; throws std::invalid_argument when a name is missing or unknown.
std::vector<int> robotPriorityOrder(const std::vector<std::string>& names);

} // namespace genu::identification
