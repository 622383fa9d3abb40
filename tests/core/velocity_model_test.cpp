#include "core/model/velocity_model.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/forward_kinematics.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/allocation_guard.hpp"
#include "tests/support/cf1_geometry.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace genu::model;

using genu::test::cf1;

const Pose kPoses[] = {{0.0, 0.70, 0.0, 0.0}, {0.029390, 0.608390, 0.082380, 0.025656},
    {-0.15, 0.72, -0.2, 0.2}, {0.1, 0.78, 0.15, -0.25}};

// All 15 coordinates as a function of q_ind, through the forward kinematics.
Coordinates coordinatesOf(const Geometry& g, const ActuatorVector& qInd, const Pose& near)
{
    const ForwardKinematicsResult r = forwardKinematics(g, qInd, near);
    EXPECT_TRUE(r.converged);
    return inverseKinematics(g, r.pose);
}

TEST(VelocityModel, ClosureVanishesOnInverseKinematics)
{
    const Geometry g = cf1();
    for (const Pose& x : kPoses) {
        EXPECT_LE(closureResidual(g, inverseKinematics(g, x)).cwiseAbs().maxCoeff(), 1e-15);
    }
}

TEST(VelocityModel, ClosureJacobiansMatchFiniteDifferences)
{
    const Geometry g = cf1();
    const double h = 1e-6;
    for (const Pose& x : kPoses) {
        const Coordinates q = inverseKinematics(g, x);
        const ClosureJacobians j = closureJacobians(g, q);
        for (int c = 0; c < kCoordinateCount; ++c) {
            const ClosureVector fd = genu::test::centralDifferenceAt(
                [&](const Coordinates& p) { return closureResidual(g, p); }, q, c, h);
            const ClosureVector analytic = c < kSecondaryCount
                ? ClosureVector(j.dependent.col(c))
                : ClosureVector(j.independent.col(c - kSecondaryCount));
            EXPECT_TRUE(genu::test::matrixNear(analytic, fd, 1e-8))
                << "column " << c << " at " << x.transpose();
        }
    }
}

TEST(VelocityModel, VelocityMapMatchesFiniteDifferencesThroughForwardKinematics)
{
    const Geometry g = cf1();
    const double h = 1e-6;
    for (const Pose& x : kPoses) {
        const Coordinates q = inverseKinematics(g, x);
        const ActuatorVector qInd = q.tail<4>();
        const VelocityMap map = velocityMap(g, q);
        for (int c = 0; c < kActuatorCount; ++c) {
            const Coordinates fd = genu::test::centralDifferenceAt(
                [&](const ActuatorVector& p) { return coordinatesOf(g, p, x); }, qInd, c, h);
            EXPECT_TRUE(genu::test::matrixNear(map.col(c), fd, 1e-7))
                << "column " << c << " at " << x.transpose();
        }
        // Its pose rows are J^-1 and its actuator rows the identity.
        EXPECT_LE(
            (map.block<4, 4>(kXm, 0) - actuatorJacobian(g, x).inverse()).cwiseAbs().maxCoeff(),
            1e-12);
        EXPECT_EQ(map.bottomRows<4>(), Eigen::Matrix4d::Identity());
    }
}

TEST(VelocityModel, AccelerationBiasMatchesSecondDifferenceAlongConstantActuatorSpeed)
{
    // q_ind(t) = q_ind0 + v t has q_ind_ddot = 0, so q_ddot(0) is the bias alone.
    const Geometry g = cf1();
    const ActuatorVector v(0.02, -0.015, 0.01, 0.025);
    const double h = 1e-3;
    for (const Pose& x : kPoses) {
        const Coordinates q = inverseKinematics(g, x);
        const ActuatorVector qInd = q.tail<4>();
        const VelocityModel model = velocityModel(g, q, v);
        ASSERT_TRUE(model.regular);
        const Coordinates ahead = coordinatesOf(g, qInd + h * v, x),
                          behind = coordinatesOf(g, qInd - h * v, x);
        const Coordinates velocityFd = (ahead - behind) / (2.0 * h);
        const Coordinates accelerationFd = (ahead - 2.0 * q + behind) / (h * h);
        EXPECT_LE((model.velocity - velocityFd).cwiseAbs().maxCoeff(), 1e-6) << x.transpose();
        EXPECT_LE((model.bias - accelerationFd).cwiseAbs().maxCoeff(),
            1e-6 * (1.0 + model.bias.cwiseAbs().maxCoeff()))
            << x.transpose();
        EXPECT_GT(model.bias.cwiseAbs().maxCoeff(), 1e-5); // the test sees a nonzero bias
        EXPECT_EQ(model.bias.tail<4>(), Eigen::Vector4d::Zero());
    }
}

TEST(VelocityModel, AccelerationsMatchSecondDifferenceOfPoseTrajectory)
{
    // X(t) = X0 + Xd t + Xdd t^2 / 2: q_ddot = R* q_ind_ddot + bias with q_ind_ddot from the same
    // difference.
    const Geometry g = cf1();
    const Pose xd(0.01, -0.02, 0.035, 0.05), xdd(-0.1, 0.2, 0.3, -0.4);
    const double h = 1e-3;
    for (const Pose& x : kPoses) {
        const Coordinates q = inverseKinematics(g, x);
        const Coordinates ahead = inverseKinematics(g, x + h * xd + 0.5 * h * h * xdd);
        const Coordinates behind = inverseKinematics(g, x - h * xd + 0.5 * h * h * xdd);
        const Coordinates velocityFd = (ahead - behind) / (2.0 * h);
        const Coordinates accelerationFd = (ahead - 2.0 * q + behind) / (h * h);
        const VelocityModel model = velocityModel(g, q, velocityFd.tail<4>());
        const Coordinates acceleration = model.map * accelerationFd.tail<4>() + model.bias;
        EXPECT_LE((acceleration - accelerationFd).cwiseAbs().maxCoeff(), 1e-5) << x.transpose();
    }
}

TEST(VelocityModel, DoesNotAllocate)
{
    const Geometry g = cf1();
    const Coordinates q = inverseKinematics(g, Pose(0.02, 0.7, 0.05, 0.02));
    const ActuatorVector v(0.01, 0.02, -0.01, 0.0);
    genu::test::AllocationGuard guard;
    const VelocityModel model = velocityModel(g, q, v);
    const VelocityMap map = velocityMap(g, q);
    EXPECT_EQ(guard.allocations(), 0u);
    EXPECT_TRUE(model.regular);
    EXPECT_TRUE(map.allFinite());
}

} // namespace
