#include "core/identification/base_parameters.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace genu::identification {

namespace {

Eigen::MatrixXd selectColumns(const Eigen::MatrixXd& m, const std::vector<int>& columns)
{
    Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k) {
        out.col(static_cast<Eigen::Index>(k)) = m.col(columns[k]);
    }
    return out;
}

void checkRegressor(const Eigen::MatrixXd& w, const std::vector<int>& priority)
{
    if (w.cols() == 0) {
        throw std::invalid_argument("the regressor has no columns");
    }
    if (w.rows() < w.cols()) {
        throw std::invalid_argument("too few rows: the regressor has " + std::to_string(w.rows()) +
            " rows for " + std::to_string(w.cols()) +
            " parameters (at least as many rows as parameters needed)");
    }
    for (Eigen::Index c = 0; c < w.cols(); ++c) {
        for (Eigen::Index r = 0; r < w.rows(); ++r) {
            if (!std::isfinite(w(r, c))) {
                throw std::invalid_argument("the regressor has a non-finite value at row " +
                    std::to_string(r + 1) + ", column " + std::to_string(c + 1));
            }
        }
    }
    std::vector<int> sorted = priority;
    std::sort(sorted.begin(), sorted.end());
    bool permutation = static_cast<Eigen::Index>(sorted.size()) == w.cols();
    for (std::size_t k = 0; permutation && k < sorted.size(); ++k) {
        permutation = sorted[k] == static_cast<int>(k);
    }
    if (!permutation) {
        throw std::invalid_argument("the priority order is not a permutation of the " +
            std::to_string(w.cols()) + " regressor columns");
    }
}

std::string formatCoefficient(double magnitude)
{
    char text[32];
    if (magnitude >= 1e-3 && magnitude < 1e3) {
        std::snprintf(text, sizeof text, "%.3f", magnitude);
    } else {
        std::snprintf(text, sizeof text, "%.3g", magnitude);
    }
    return text;
}

} // namespace

Eigen::VectorXd singularValues(const Eigen::MatrixXd& m)
{
    if (m.rows() > m.cols()) {
        // R of W = QR has the singular values of W; the SVD then works on a small square matrix.
        const Eigen::HouseholderQR<Eigen::MatrixXd> qr(m);
        const Eigen::MatrixXd r = qr.matrixQR().topRows(m.cols()).triangularView<Eigen::Upper>();
        return Eigen::JacobiSVD<Eigen::MatrixXd>(r).singularValues();
    }
    return Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
}

double conditionNumber(const Eigen::MatrixXd& m)
{
    const Eigen::VectorXd s = singularValues(m);
    if (s.size() == 0 || s(s.size() - 1) == 0.0) {
        return std::numeric_limits<double>::infinity();
    }
    return s(0) / s(s.size() - 1);
}

BaseParameterSet identifyBaseParameters(
    const Eigen::MatrixXd& w, const std::vector<int>& priority, const BaseParameterOptions& options)
{
    checkRegressor(w, priority);
    BaseParameterSet result;
    result.parameterCount = static_cast<int>(w.cols());

    const Eigen::VectorXd norms = w.colwise().norm().transpose();
    const double maxNorm = norms.maxCoeff();
    if (maxNorm == 0.0) {
        throw std::invalid_argument(
            "singular data: every column of the regressor is zero, no parameter has an effect");
    }
    for (Eigen::Index c = 0; c < w.cols(); ++c) {
        (norms(c) <= options.nullColumnTolerance * maxNorm ? result.nullParameters
                                                           : result.nonNullParameters)
            .push_back(static_cast<int>(c));
    }

    const Eigen::MatrixXd nonNull = selectColumns(w, result.nonNullParameters);
    const Eigen::VectorXd sigma = singularValues(nonNull);
    result.rank = static_cast<int>((sigma.array() > options.rankTolerance * sigma(0)).count());
    result.conditionFull = sigma(sigma.size() - 1) > 0.0 ? sigma(0) / sigma(sigma.size() - 1)
                                                         : std::numeric_limits<double>::infinity();

    // Priority selection: Gram-Schmidt with one re-orthogonalization pass (twice is enough, Giraud
    // et al. 2005) on the stacked columns, so that round-off does not make a dependent column look
    // new.
    std::vector<int> leading;
    Eigen::MatrixXd basis(w.rows(), result.rank);
    Eigen::Index basisSize = 0;
    for (const int c : priority) {
        if (norms(c) <= options.nullColumnTolerance * maxNorm) {
            continue;
        }
        Eigen::VectorXd v = w.col(c);
        for (int pass = 0; pass < 2 && basisSize > 0; ++pass) {
            v -= basis.leftCols(basisSize) * (basis.leftCols(basisSize).transpose() * v);
        }
        const double residual = v.norm();
        if (residual > options.rankTolerance * norms(c)) {
            if (basisSize == result.rank) {
                throw std::runtime_error("the rank is numerically ambiguous: the SVD gives " +
                    std::to_string(result.rank) +
                    " but more columns are independent in the priority order (rank tolerance " +
                    formatCoefficient(options.rankTolerance) + ")");
            }
            basis.col(basisSize++) = v / residual;
            leading.push_back(c);
        }
    }
    if (basisSize != result.rank) {
        throw std::runtime_error("the rank is numerically ambiguous: the SVD gives " +
            std::to_string(result.rank) + " but the priority order finds " +
            std::to_string(basisSize) + " independent columns");
    }

    result.baseRegressor = selectColumns(w, leading);
    result.conditionBase = conditionNumber(result.baseRegressor);

    std::vector<int> dependent;
    for (const int c : result.nonNullParameters) {
        if (std::find(leading.begin(), leading.end(), c) == leading.end()) {
            dependent.push_back(c);
        }
    }
    // beta = W_base \ W_dependent (least squares; W_base has full column rank).
    const Eigen::MatrixXd beta = dependent.empty()
        ? Eigen::MatrixXd(result.rank, 0)
        : Eigen::MatrixXd(
              result.baseRegressor.colPivHouseholderQr().solve(selectColumns(w, dependent)));

    for (std::size_t j = 0; j < leading.size(); ++j) {
        BaseParameter p;
        p.leading = leading[j];
        p.terms.push_back({leading[j], 1.0});
        for (std::size_t d = 0; d < dependent.size(); ++d) {
            const double b = beta(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(d));
            if (std::abs(b) * norms(leading[j]) >
                options.coefficientTolerance * norms(dependent[d])) {
                p.terms.push_back({dependent[d], b});
            }
        }
        result.parameters.push_back(std::move(p));
    }
    return result;
}

Eigen::VectorXd baseParameterValues(const BaseParameterSet& base, const Eigen::VectorXd& phi)
{
    if (phi.size() != base.parameterCount) {
        throw std::invalid_argument("the parameter vector has " + std::to_string(phi.size()) +
            " values for " + std::to_string(base.parameterCount) + " parameters");
    }
    Eigen::VectorXd values(static_cast<Eigen::Index>(base.parameters.size()));
    for (std::size_t j = 0; j < base.parameters.size(); ++j) {
        double v = 0.0;
        for (const model::ParameterTerm& t : base.parameters[j].terms) {
            v += t.coefficient * phi(t.parameter);
        }
        values(static_cast<Eigen::Index>(j)) = v;
    }
    return values;
}

std::string formatExpression(
    const std::vector<model::ParameterTerm>& terms, const std::vector<std::string>& names)
{
    std::string out;
    for (const model::ParameterTerm& t : terms) {
        const std::string& name = names.at(static_cast<std::size_t>(t.parameter));
        const bool negative = t.coefficient < 0.0;
        const double magnitude = std::abs(t.coefficient);
        if (out.empty()) {
            out += negative ? "-" : "";
        } else {
            out += negative ? " - " : " + ";
        }
        if (std::abs(magnitude - 1.0) > 1e-9) {
            out += formatCoefficient(magnitude) + " ";
        }
        out += name;
    }
    return out;
}

std::vector<int> robotPriorityOrder(const std::vector<std::string>& names)
{
    std::vector<std::string> order = {"m_m", "mx_m", "my_m", "mz_m", "m12", "m22", "m32"};
    for (const char* rod : {"12", "22", "32"}) {
        for (const char* moment : {"mx", "my", "mz"}) {
            order.push_back(std::string(moment) + rod);
        }
    }
    for (const char* body : {"11", "21", "31", "42", "41"}) {
        for (const char* value : {"m", "mx", "my", "mz"}) {
            order.push_back(std::string(value) + body);
        }
    }
    if (names.size() != order.size()) {
        throw std::invalid_argument("the robot's priority order needs its " +
            std::to_string(order.size()) + " gravitational parameter names, got " +
            std::to_string(names.size()));
    }
    std::vector<int> columns;
    for (const std::string& name : order) {
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) {
            throw std::invalid_argument(
                "the robot's priority order needs the parameter '" + name + "'");
        }
        columns.push_back(static_cast<int>(it - names.begin()));
    }
    return columns;
}

} // namespace genu::identification
