#include "core/model/singularity.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "tests/support/allocation_guard.hpp"
#include "tests/support/cf1_geometry.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace genu::model;

using genu::test::cf1;

Limits cf1Limits()
{
    Limits l;
    l.determinantMin = 0.015;
    l.otsAngleMin = 2.0 * M_PI / 180.0;
    return l;
}

TEST(SingularityIndices, DeterminantOfHandComputedJacobianAtCentralPose)
{
    // X = (0, 0.7, 0, 0): R = I, n = z. Limb 1: l = (0.1, 0, 0.7), u = l/|l|, y x R b1 = (0, 0,
    // 0.3), z x R b1 = (0, -0.3, 0). Central limb: (x - d4, z)/q42 = (-0.15, 0.7)/sqrt(0.5125).
    const Eigen::Matrix4d j = actuatorJacobian(cf1(), Pose(0.0, 0.7, 0.0, 0.0));
    const double l1 = std::sqrt(0.5);
    EXPECT_NEAR(j(0, 0), 0.1 / l1, 1e-15);
    EXPECT_NEAR(j(0, 1), 0.7 / l1, 1e-15);
    EXPECT_NEAR(j(0, 2), 0.7 / l1 * 0.3, 1e-15);
    EXPECT_NEAR(j(0, 3), 0.0, 1e-15);
    EXPECT_NEAR(j(3, 0), -0.15 / std::sqrt(0.5125), 1e-15);
    EXPECT_NEAR(j(3, 1), 0.7 / std::sqrt(0.5125), 1e-15);
    const SingularityIndices s = singularityIndices(j, cf1Limits());
    EXPECT_NEAR(s.determinant, j.determinant(), 1e-15);
    EXPECT_GT(s.determinant, 0.015);
    EXPECT_FALSE(s.singular);
}

TEST(SingularityIndices, OtsAnglesMatchColumnsOfTheInverseJacobian)
{
    const Geometry g = cf1();
    const Pose poses[] = {{0.0, 0.70, 0.0, 0.0}, {0.029390, 0.608390, 0.082380, 0.025656},
        {-0.1, 0.75, 0.1, -0.2}, {0.0166, 0.7076, 0.150447, 0.3168}};
    for (const Pose& x : poses) {
        const Eigen::Matrix4d j = actuatorJacobian(g, x);
        const Eigen::Matrix4d inverse = j.inverse();
        const SingularityIndices s = singularityIndices(j, cf1Limits());
        double smallest = M_PI;
        for (std::size_t p = 0; p < kOtsPairs.size(); ++p) {
            const Eigen::Vector2d a = inverse.block<2, 1>(2, kOtsPairs[p][0]).normalized();
            const Eigen::Vector2d b = inverse.block<2, 1>(2, kOtsPairs[p][1]).normalized();
            double angle = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
            angle = std::min(angle, M_PI - angle);
            EXPECT_NEAR(s.otsAngles[p], angle, 1e-7) << "pair " << p << " at " << x.transpose();
            EXPECT_GE(s.otsAngles[p], 0.0);
            EXPECT_LE(s.otsAngles[p], M_PI / 2);
            smallest = std::min(smallest, angle);
        }
        EXPECT_NEAR(s.otsAngleSmallest, smallest, 1e-7);
    }
}

TEST(SingularityIndices, CriticalPairIsLimb3WithCentralLimbNearLabSingularity)
{
    // Row 1800 of the lab's trr15_vs1 (the pose of the run's closest approach).
    const SingularityIndices s =
        singularityIndices(cf1(), cf1Limits(), Pose(0.016600, 0.707600, 0.150447, 0.316777));
    EXPECT_TRUE(s.singular);
    EXPECT_LT(s.determinant, 0.015);
    EXPECT_LT(s.otsAngleSmallest, 0.5 * M_PI / 180.0);
    EXPECT_EQ(s.otsAngles[5], s.otsAngleSmallest); // pair (3, 4)
}

TEST(SingularityIndices, FlagsSingularWhenEitherIndexIsBelowItsThreshold)
{
    // Built from J^-1, whose columns are the twists of the single actuators; rows 2, 3 the angular
    // parts.
    Eigen::Matrix4d twists;
    twists << 1, 0, 0, 0, 0, 1, 0, 0, 1, 2, 1, 0, 0, 1, 1, 1;
    Limits limits = cf1Limits();
    const SingularityIndices regular = singularityIndices(twists.inverse(), limits);
    EXPECT_NEAR(regular.determinant, 1.0, 1e-15);
    // Smallest angle: between (2, 1) and (1, 1), atan(1/2) - atan(1/1) folded: 18.43 deg.
    EXPECT_NEAR(regular.otsAngleSmallest, std::atan(1.0) - std::atan(0.5), 1e-15);
    EXPECT_FALSE(regular.singular);
    limits.determinantMin = 1.5;
    EXPECT_TRUE(singularityIndices(twists.inverse(), limits).singular);
    // Actuators 1 and 2 now turn the platform about the same axis: OTS angle 0 with det J still 1.
    twists(3, 1) = 0.0;
    const SingularityIndices parallel = singularityIndices(twists.inverse(), cf1Limits());
    EXPECT_NEAR(parallel.determinant, 1.0, 1e-15);
    EXPECT_NEAR(parallel.otsAngles[0], 0.0, 1e-15);
    EXPECT_TRUE(parallel.singular);
}

TEST(SingularityIndices, StayFiniteAndFlaggedAtTheSingularity)
{
    Eigen::Matrix4d j;
    j << 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 2, 2; // rank 3
    const SingularityIndices s = singularityIndices(j, cf1Limits());
    EXPECT_EQ(s.determinant, 0.0);
    EXPECT_TRUE(std::isfinite(s.otsAngleSmallest));
    EXPECT_TRUE(s.singular);
}

TEST(SingularityIndices, DoesNotAllocate)
{
    const Geometry g = cf1();
    const Limits limits = cf1Limits();
    genu::test::AllocationGuard guard;
    const SingularityIndices s = singularityIndices(g, limits, Pose(0.02, 0.7, 0.05, 0.02));
    EXPECT_EQ(guard.allocations(), 0u);
    EXPECT_FALSE(s.singular);
}

} // namespace
