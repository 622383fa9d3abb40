#include "core/model/actuator_jacobian.hpp"

#include "core/model/inverse_kinematics.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/allocation_guard.hpp"
#include "tests/support/cf1_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace genu::model;

using genu::test::cf1;

TEST(ActuatorJacobian, MatchesCentralFiniteDifferencesOfInverseKinematics)
{
    const Geometry g = cf1();
    const Pose poses[] = {{0.0, 0.70, 0.0, 0.0}, {0.029390, 0.608390, 0.082380, 0.025656},
        {-0.15, 0.72, -0.2, 0.2}, {0.1, 0.78, 0.15, -0.25}};
    const double h = 1e-6;
    for (const Pose& x : poses) {
        const Eigen::Matrix4d j = actuatorJacobian(g, x);
        for (int c = 0; c < 4; ++c) {
            const Eigen::Vector4d fd = genu::test::centralDifferenceAt(
                [&](const Pose& p) { return actuatorLengths(g, p); }, x, c, h);
            EXPECT_TRUE(genu::test::matrixNear(j.col(c), fd, 1e-8))
                << "column " << c << " at " << x.transpose();
        }
    }
}

TEST(ActuatorJacobian, DoesNotAllocate)
{
    const Geometry g = cf1();
    genu::test::AllocationGuard guard;
    const Eigen::Matrix4d j = actuatorJacobian(g, Pose(0.02, 0.7, 0.05, 0.02));
    EXPECT_EQ(guard.allocations(), 0u);
    EXPECT_TRUE(j.allFinite());
}

} // namespace
