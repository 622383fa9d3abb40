#include "core/identification/relevant_parameters.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using namespace genu::identification;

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

// Orthogonal columns of norms 1, 2, 4, 8 and values chosen so that the contributions are, in base
// order, 0.12, 0.55, 0.03, 0.30 (shares of a total of 1).
struct Constructed {
    Eigen::MatrixXd w;
    Eigen::VectorXd phi;
};

Constructed constructed()
{
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(randomMatrix(50, 4, 11));
    const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(50, 4);
    const Eigen::Vector4d norms(1.0, 2.0, 4.0, 8.0);
    const Eigen::Vector4d contributions(0.12, 0.55, 0.03, 0.30);
    Constructed c;
    c.w = q * norms.asDiagonal();
    c.phi = contributions.cwiseQuotient(norms);
    c.phi(1) = -c.phi(1); // the sign does not matter for the contribution
    return c;
}

TEST(RelevantParameters, RanksByContributionAndStopsAtThreshold)
{
    const Constructed c = constructed();
    const RelevantSelection s = selectRelevantParameters(c.w, c.phi, 0.95);
    ASSERT_EQ(s.ranking.size(), 4u);
    EXPECT_EQ(s.ranking[0].base, 1);
    EXPECT_EQ(s.ranking[1].base, 3);
    EXPECT_EQ(s.ranking[2].base, 0);
    EXPECT_EQ(s.ranking[3].base, 2);
    EXPECT_NEAR(s.ranking[0].share, 0.55, 1e-12);
    EXPECT_NEAR(s.ranking[1].cumulativeShare, 0.85, 1e-12);
    EXPECT_NEAR(s.ranking[2].cumulativeShare, 0.97, 1e-12);
    EXPECT_NEAR(s.ranking[3].cumulativeShare, 1.0, 1e-12);
    EXPECT_EQ(s.relevant, (std::vector<int>{1, 3, 0}));
}

TEST(RelevantParameters, ThresholdChangesTheSetSize)
{
    const Constructed c = constructed();
    EXPECT_EQ(selectRelevantParameters(c.w, c.phi, 0.5).relevant.size(), 1u);
    EXPECT_EQ(selectRelevantParameters(c.w, c.phi, 0.80).relevant.size(), 2u);
    EXPECT_EQ(selectRelevantParameters(c.w, c.phi, 0.99).relevant.size(), 4u);
    EXPECT_EQ(selectRelevantParameters(c.w, c.phi, 1.0).relevant.size(), 4u);
}

TEST(RelevantParameters, InfluenceAndConditionFollowEquation20)
{
    const Constructed c = constructed();
    const RelevantSelection s = selectRelevantParameters(c.w, c.phi, 0.95);
    // Orthogonal columns: ||G'||^2 is the sum of the squared contributions of the set.
    const double all = std::sqrt(0.55 * 0.55 + 0.30 * 0.30 + 0.12 * 0.12 + 0.03 * 0.03);
    EXPECT_NEAR(s.ranking[0].influence, 0.55 / all, 1e-12);
    EXPECT_NEAR(s.ranking[1].influence, std::hypot(0.55, 0.30) / all, 1e-12);
    EXPECT_NEAR(s.influence, std::sqrt(0.55 * 0.55 + 0.30 * 0.30 + 0.12 * 0.12) / all, 1e-12);
    EXPECT_NEAR(s.ranking[3].influence, 1.0, 1e-12);
    // cond of orthogonal columns = largest / smallest norm: {2}, {2, 8}, {2, 8, 1}, all.
    EXPECT_NEAR(s.ranking[0].condition, 1.0, 1e-9);
    EXPECT_NEAR(s.ranking[1].condition, 4.0, 1e-9);
    EXPECT_NEAR(s.ranking[2].condition, 8.0, 1e-9);
    EXPECT_NEAR(s.condition, 8.0, 1e-9);
}

TEST(RelevantParameters, RejectsBadInput)
{
    const Constructed c = constructed();
    EXPECT_THROW(selectRelevantParameters(c.w, c.phi, 0.0), std::invalid_argument);
    EXPECT_THROW(selectRelevantParameters(c.w, c.phi, 1.5), std::invalid_argument);
    EXPECT_THROW(
        selectRelevantParameters(c.w, Eigen::VectorXd::Zero(4), 0.95), std::invalid_argument);
    EXPECT_THROW(
        selectRelevantParameters(c.w, Eigen::VectorXd::Ones(3), 0.95), std::invalid_argument);
}

TEST(LeastSquares, RecoversExactParametersWithZeroResidual)
{
    const Eigen::MatrixXd w = randomMatrix(40, 3, 5);
    const Eigen::Vector3d phi(1.5, -2.0, 0.25);
    const LeastSquaresEstimate e = estimateLeastSquares(w, w * phi);
    EXPECT_LT((e.values - phi).norm(), 1e-12);
    EXPECT_LT(e.residualRms, 1e-12);
    EXPECT_LT(e.standardDeviations.maxCoeff(), 1e-12);
}

TEST(LeastSquares, StandardDeviationsAreSigmaSquaredTimesInverseNormalMatrix)
{
    const Eigen::MatrixXd w = randomMatrix(60, 3, 6);
    const Eigen::VectorXd noise = 0.1 * randomMatrix(60, 1, 8).col(0);
    const Eigen::VectorXd t = w * Eigen::Vector3d(1.0, 2.0, 3.0) + noise;
    const LeastSquaresEstimate e = estimateLeastSquares(w, t);
    // Reference through the normal equations (fine for this well-conditioned W).
    const Eigen::MatrixXd normal = w.transpose() * w;
    const Eigen::VectorXd reference = normal.ldlt().solve(w.transpose() * t);
    const Eigen::VectorXd residual = t - w * reference;
    const double sigma2 = residual.squaredNorm() / (60.0 - 3.0);
    const Eigen::VectorXd sd = (sigma2 * normal.inverse().diagonal()).cwiseSqrt();
    EXPECT_LT((e.values - reference).norm(), 1e-10);
    EXPECT_LT((e.standardDeviations - sd).norm(), 1e-10);
    EXPECT_NEAR(e.residualRms, std::sqrt(residual.squaredNorm() / 60.0), 1e-12);
}

TEST(LeastSquares, RejectsSingularShortOrNonFiniteData)
{
    Eigen::MatrixXd w = randomMatrix(30, 3, 9);
    w.col(2) = 2.0 * w.col(0);
    EXPECT_THROW(estimateLeastSquares(w, Eigen::VectorXd::Ones(30)), std::invalid_argument);
    EXPECT_THROW(estimateLeastSquares(randomMatrix(3, 3, 2), Eigen::VectorXd::Ones(3)),
        std::invalid_argument);
    EXPECT_THROW(estimateLeastSquares(randomMatrix(30, 3, 2), Eigen::VectorXd::Ones(29)),
        std::invalid_argument);
    Eigen::VectorXd t = Eigen::VectorXd::Ones(30);
    t(4) = std::nan("");
    EXPECT_THROW(estimateLeastSquares(randomMatrix(30, 3, 2), t), std::invalid_argument);
}

} // namespace
