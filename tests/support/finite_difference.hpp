#pragma once

// The one finite-difference helper of the derivative tests (the brief: every derivative has a
// finite-difference test), and the matrix comparison they assert with.

#include <Eigen/Core>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace genu::test {

// The central difference (f(x + h d) - f(x - h d)) / 2h of f along direction d: the derivative of
// f at x along d to O(h^2). f may return a scalar or any Eigen expression.
template <typename F, typename X> auto centralDifference(F&& f, const X& x, const X& d, double h)
{
    using Result = std::decay_t<decltype(f(x))>;
    if constexpr (std::is_arithmetic_v<Result>) {
        return (f(x + h * d) - f(x - h * d)) / (2.0 * h);
    } else {
        return typename Result::PlainObject((f(x + h * d) - f(x - h * d)) / (2.0 * h));
    }
}

// The central difference along coordinate `index` of a vector x.
template <typename F, typename X>
auto centralDifferenceAt(F&& f, const X& x, Eigen::Index index, double h)
{
    return centralDifference(f, x, X(X::Unit(x.size(), index)), h);
}

// Every coefficient of a within tolerance of b (absolute), naming the worst one when not.
template <typename A, typename B>
::testing::AssertionResult matrixNear(const A& a, const B& b, double tolerance)
{
    if (a.rows() != b.rows() || a.cols() != b.cols()) {
        return ::testing::AssertionFailure() << "sizes differ: " << a.rows() << "x" << a.cols()
                                             << " vs " << b.rows() << "x" << b.cols();
    }
    Eigen::Index row = 0, col = 0;
    const double worst = (Eigen::MatrixXd(a) - Eigen::MatrixXd(b)).cwiseAbs().maxCoeff(&row, &col);
    if (worst <= tolerance) {
        return ::testing::AssertionSuccess();
    }
    std::ostringstream text;
    text << "|difference| " << worst << " > " << tolerance << " at (" << row << ", " << col
         << "): " << a(row, col) << " vs " << b(row, col);
    return ::testing::AssertionFailure() << text.str();
}

} // namespace genu::test
