// The shared finite-difference helper and matrix assertion: they must be right, and the assertion
// must be able to fail, or every derivative test that uses them proves nothing.
#include "tests/support/finite_difference.hpp"

#include <gtest/gtest.h>

namespace {

TEST(FiniteDifference, TheCentralDifferenceOfAPolynomialIsItsDerivativeToSecondOrder)
{
    const auto cube = [](double x) { return x * x * x; };
    for (const double h : {1e-2, 1e-3}) {
        const double fd = genu::test::centralDifference(cube, 2.0, 1.0, h);
        EXPECT_NEAR(fd, 12.0, 1.01 * h * h) << "h " << h; // error h^2 f'''/6 = h^2
    }
    const auto f = [](const Eigen::Vector2d& v) {
        return Eigen::Vector2d(v[0] * v[1], v[0] * v[0]);
    };
    const Eigen::Vector2d x(1.5, -2.0);
    EXPECT_TRUE(genu::test::matrixNear(
        genu::test::centralDifferenceAt(f, x, 0, 1e-6), Eigen::Vector2d(-2.0, 3.0), 1e-8));
    EXPECT_TRUE(genu::test::matrixNear(
        genu::test::centralDifferenceAt(f, x, 1, 1e-6), Eigen::Vector2d(1.5, 0.0), 1e-8));
}

TEST(FiniteDifference, MatrixNearFailsAndNamesTheWorstCoefficient)
{
    Eigen::Matrix2d a = Eigen::Matrix2d::Identity();
    Eigen::Matrix2d b = a;
    b(1, 0) = 1e-3;
    EXPECT_TRUE(genu::test::matrixNear(a, b, 2e-3));
    const ::testing::AssertionResult r = genu::test::matrixNear(a, b, 1e-4);
    EXPECT_FALSE(r);
    EXPECT_NE(std::string(r.message()).find("(1, 0)"), std::string::npos) << r.message();
    EXPECT_FALSE(genu::test::matrixNear(Eigen::MatrixXd(a), Eigen::MatrixXd::Zero(2, 1), 1.0))
        << "sizes differ";
}

} // namespace
