#include "core/identification/base_parameters.hpp"

#include "core/model/gravity_parameter_names.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace genu::identification;

const std::vector<std::string> kNames = {"a", "b", "c", "d", "e", "f", "g", "h"};

Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index c = 0; c < cols; ++c) {
        for (Eigen::Index r = 0; r < rows; ++r) {
            m(r, c) = n(rng);
        }
    }
    return m;
}

// 8 columns a..h, rank 5: c null, f = a + 2 b, g = -0.5 d; a, b, d, e, h independent.
Eigen::MatrixXd syntheticRegressor()
{
    const Eigen::MatrixXd x = randomMatrix(200, 5, 7);
    Eigen::MatrixXd w(200, 8);
    w.col(0) = x.col(0);
    w.col(1) = x.col(1);
    w.col(2).setZero();
    w.col(3) = x.col(2);
    w.col(4) = x.col(3);
    w.col(5) = x.col(0) + 2.0 * x.col(1);
    w.col(6) = -0.5 * x.col(2);
    w.col(7) = x.col(4);
    return w;
}

double termCoefficient(const BaseParameter& p, int parameter)
{
    for (const auto& t : p.terms) {
        if (t.parameter == parameter) {
            return t.coefficient;
        }
    }
    return 0.0;
}

std::vector<int> identity(int n)
{
    std::vector<int> order;
    for (int k = 0; k < n; ++k) {
        order.push_back(k);
    }
    return order;
}

TEST(BaseParameters, FindsNullColumnsRankAndLeadingColumnsInPriorityOrder)
{
    const BaseParameterSet base =
        identifyBaseParameters(syntheticRegressor(), {3, 6, 0, 1, 2, 4, 5, 7});
    EXPECT_EQ(base.parameterCount, 8);
    EXPECT_EQ(base.nullParameters, std::vector<int>{2});
    EXPECT_EQ(base.nonNullParameters.size(), 7u);
    EXPECT_EQ(base.rank, 5);
    ASSERT_EQ(base.parameters.size(), 5u);
    const std::vector<int> expectedLeading = {3, 0, 1, 4, 7};
    for (std::size_t j = 0; j < 5; ++j) {
        EXPECT_EQ(base.parameters[j].leading, expectedLeading[j]) << "base parameter " << j;
        EXPECT_EQ(base.parameters[j].terms.front().parameter, expectedLeading[j]);
        EXPECT_DOUBLE_EQ(base.parameters[j].terms.front().coefficient, 1.0);
    }
    EXPECT_EQ(base.baseRegressor.cols(), 5);
    EXPECT_TRUE(std::isfinite(base.conditionBase));
    EXPECT_GT(base.conditionFull, 1e12) << "the non-null columns are dependent";
}

TEST(BaseParameters, ExpressesDependentColumnsWithTheirCoefficients)
{
    const BaseParameterSet base =
        identifyBaseParameters(syntheticRegressor(), {3, 6, 0, 1, 2, 4, 5, 7});
    // d leading: d - 0.5 g; a: a + f; b: b + 2 f; e and h alone.
    EXPECT_NEAR(termCoefficient(base.parameters[0], 6), -0.5, 1e-12);
    EXPECT_NEAR(termCoefficient(base.parameters[1], 5), 1.0, 1e-12);
    EXPECT_NEAR(termCoefficient(base.parameters[2], 5), 2.0, 1e-12);
    EXPECT_EQ(base.parameters[0].terms.size(), 2u);
    EXPECT_EQ(base.parameters[1].terms.size(), 2u);
    EXPECT_EQ(base.parameters[2].terms.size(), 2u);
    EXPECT_EQ(base.parameters[3].terms.size(), 1u);
    EXPECT_EQ(base.parameters[4].terms.size(), 1u);
    EXPECT_EQ(formatExpression(base.parameters[0].terms, kNames), "d - 0.500 g");
    EXPECT_EQ(formatExpression(base.parameters[1].terms, kNames), "a + f");
    EXPECT_EQ(formatExpression(base.parameters[2].terms, kNames), "b + 2.000 f");
}

TEST(BaseParameters, AnotherPriorityOrderChangesTheLeadingColumns)
{
    // f first: then a is leading and b = (f - a) / 2 is dependent.
    const BaseParameterSet base =
        identifyBaseParameters(syntheticRegressor(), {5, 0, 1, 6, 3, 4, 7, 2});
    ASSERT_EQ(base.rank, 5);
    const std::vector<int> expectedLeading = {5, 0, 6, 4, 7};
    for (std::size_t j = 0; j < 5; ++j) {
        EXPECT_EQ(base.parameters[j].leading, expectedLeading[j]) << "base parameter " << j;
    }
    EXPECT_EQ(formatExpression(base.parameters[0].terms, kNames), "f + 0.500 b");
    EXPECT_EQ(formatExpression(base.parameters[1].terms, kNames), "a - 0.500 b");
    EXPECT_EQ(formatExpression(base.parameters[2].terms, kNames), "g - 2.000 d");
}

TEST(BaseParameters, BaseReproducesRegressorTimesAnyParameterVector)
{
    const Eigen::MatrixXd w = syntheticRegressor();
    for (const std::vector<int>& order : {identity(8), std::vector<int>{7, 6, 5, 4, 3, 2, 1, 0}}) {
        const BaseParameterSet base = identifyBaseParameters(w, order);
        for (unsigned seed = 1; seed <= 5; ++seed) {
            const Eigen::VectorXd phi = randomMatrix(8, 1, seed * 31u).col(0);
            const Eigen::VectorXd full = w * phi;
            const Eigen::VectorXd reduced = base.baseRegressor * baseParameterValues(base, phi);
            EXPECT_LT((full - reduced).norm(), 1e-12 * full.norm()) << "seed " << seed;
        }
    }
}

TEST(BaseParameters, ToleranceIsRelativeToColumnScale)
{
    // Columns of very different units: a dependency with coefficient 1e-6 is real, not round-off.
    Eigen::MatrixXd w = syntheticRegressor();
    w.col(0) *= 1e3;
    w.col(1) *= 1e-3;
    w.col(5) = w.col(0) * 1e-6 + w.col(1) * 4e3;
    const BaseParameterSet base = identifyBaseParameters(w, identity(8));
    ASSERT_EQ(base.rank, 5);
    EXPECT_NEAR(termCoefficient(base.parameters[0], 5), 1e-6, 1e-15);
    EXPECT_NEAR(termCoefficient(base.parameters[1], 5), 4e3, 1e-9);
    const Eigen::VectorXd phi = randomMatrix(8, 1, 3).col(0);
    const Eigen::VectorXd full = w * phi;
    EXPECT_LT(
        (full - base.baseRegressor * baseParameterValues(base, phi)).norm(), 1e-12 * full.norm());
}

TEST(BaseParameters, DropsRoundOffCoefficients)
{
    // g = -0.5 d exactly, plus round-off sized noise in the other directions.
    Eigen::MatrixXd w = syntheticRegressor();
    w.col(6) += 1e-14 * w.col(0);
    const BaseParameterSet base = identifyBaseParameters(w, identity(8));
    for (const BaseParameter& p : base.parameters) {
        if (p.leading == 0) {
            EXPECT_EQ(formatExpression(p.terms, kNames), "a + f")
                << "the 1e-14 share of a in g is round-off";
        }
    }
}

TEST(BaseParameters, RejectsTooFewRows)
{
    EXPECT_THROW(identifyBaseParameters(randomMatrix(5, 8, 1), identity(8)), std::invalid_argument);
}

TEST(BaseParameters, RejectsNonFiniteValues)
{
    Eigen::MatrixXd w = syntheticRegressor();
    w(17, 3) = std::nan("");
    EXPECT_THROW(identifyBaseParameters(w, identity(8)), std::invalid_argument);
}

TEST(BaseParameters, RejectsAllZeroRegressor)
{
    EXPECT_THROW(
        identifyBaseParameters(Eigen::MatrixXd::Zero(20, 4), identity(4)), std::invalid_argument);
}

TEST(BaseParameters, RejectsPriorityThatIsNotAPermutation)
{
    EXPECT_THROW(identifyBaseParameters(syntheticRegressor(), {0, 1, 2, 3, 4, 5, 6, 6}),
        std::invalid_argument);
    EXPECT_THROW(identifyBaseParameters(syntheticRegressor(), {0, 1, 2}), std::invalid_argument);
}

TEST(BaseParameters, FormatsNegativeAndSmallCoefficients)
{
    const std::vector<genu::model::ParameterTerm> terms = {
        {1, -1.0}, {0, 0.19284}, {2, -2.5e-5}, {3, 1234.5}};
    EXPECT_EQ(formatExpression(terms, kNames), "-b + 0.193 a - 2.5e-05 c + 1.23e+03 d");
}

TEST(BaseParameters, RobotPriorityOrderStartsWithPlatformThenRodMasses)
{
    std::vector<std::string> names;
    for (const auto n : genu::model::gravityParameterNames()) {
        names.emplace_back(n);
    }
    const std::vector<int> order = robotPriorityOrder(names);
    ASSERT_EQ(order.size(), 36u);
    const std::vector<std::string> expectedStart = {
        "m_m", "mx_m", "my_m", "mz_m", "m12", "m22", "m32", "mx12", "my12"};
    for (std::size_t k = 0; k < expectedStart.size(); ++k) {
        EXPECT_EQ(names[static_cast<std::size_t>(order[k])], expectedStart[k]);
    }
    EXPECT_EQ(names[static_cast<std::size_t>(order[35])], "mz41");
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, identity(36));
    names[5] = "unknown";
    EXPECT_THROW(robotPriorityOrder(names), std::invalid_argument);
}

} // namespace
