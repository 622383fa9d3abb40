#include "core/model/friction_model.hpp"

#include "core/model/rigid_body.hpp"
#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace genu::model;

std::array<Friction, kActuatorCount> friction()
{
    return {Friction{25.0, 100.0, 0.001}, Friction{25.0, 100.0, 0.001},
        Friction{25.0, 100.0, 0.001}, Friction{100.0, 1500.0, 0.001}};
}

TEST(FrictionModel, SignLawIsCoulombPlusViscousAndZeroAtRest)
{
    const ActuatorVector f =
        frictionForce(friction(), ActuatorVector(0.01, -0.02, 0.0, 0.005), FrictionLaw::Sign);
    EXPECT_DOUBLE_EQ(f[0], 25.0 + 1.0);
    EXPECT_DOUBLE_EQ(f[1], -25.0 - 2.0);
    EXPECT_DOUBLE_EQ(f[2], 0.0);
    EXPECT_DOUBLE_EQ(f[3], 100.0 + 7.5);
}

TEST(FrictionModel, SmoothLawApproachesSignLawAwayFromRestAndIsOddAndContinuous)
{
    const ActuatorVector fast(0.02, -0.02, 0.05, -0.01);
    const ActuatorVector smooth = frictionForce(friction(), fast, FrictionLaw::Smooth);
    const ActuatorVector sign = frictionForce(friction(), fast, FrictionLaw::Sign);
    EXPECT_LT((smooth - sign).cwiseAbs().maxCoeff(), 1e-6);
    const ActuatorVector slow(1e-4, -1e-4, 0.0, 5e-4);
    const ActuatorVector f = frictionForce(friction(), slow, FrictionLaw::Smooth);
    EXPECT_NEAR(f[0], 25.0 * std::tanh(0.1) + 0.01, 1e-12);
    EXPECT_DOUBLE_EQ(f[1], -f[0]);
    EXPECT_DOUBLE_EQ(f[2], 0.0);
    EXPECT_NEAR(f[3], 100.0 * std::tanh(0.5) + 0.75, 1e-12);
}

TEST(FrictionModel, NoneGivesZero)
{
    EXPECT_EQ(frictionForce(friction(), ActuatorVector(0.1, 0.2, 0.3, 0.4), FrictionLaw::None),
        ActuatorVector::Zero());
    EXPECT_EQ(frictionRegressor(friction(), ActuatorVector(0.1, 0.2, 0.3, 0.4), FrictionLaw::None),
        FrictionRegressor::Zero());
}

TEST(FrictionModel, RegressorTimesParametersEqualsForce)
{
    const ActuatorVector qDot(0.003, -0.0004, 0.02, -0.001);
    for (const FrictionLaw law : {FrictionLaw::Smooth, FrictionLaw::Sign}) {
        const ActuatorVector direct = frictionForce(friction(), qDot, law);
        EXPECT_LT(
            (frictionRegressor(friction(), qDot, law) * frictionParameters(friction()) - direct)
                .norm(),
            1e-12);
    }
}

TEST(FrictionModel, DoesNotAllocate)
{
    genu::test::AllocationGuard guard;
    const ActuatorVector f =
        frictionForce(friction(), ActuatorVector(0.01, -0.02, 0.0, 0.005), FrictionLaw::Smooth);
    const FrictionRegressor k =
        frictionRegressor(friction(), ActuatorVector(0.01, -0.02, 0.0, 0.005), FrictionLaw::Sign);
    EXPECT_EQ(guard.allocations(), 0u);
    EXPECT_TRUE(f.allFinite() && k.allFinite());
}

TEST(RigidBody, CombiningTwoPointMassesGivesTheirCommonCentreAndInertia)
{
    InertialBody a, b;
    a.mass = 1.0;
    a.centreOfMass = Eigen::Vector3d(1.0, 0.0, 0.0);
    b.mass = 3.0;
    b.centreOfMass = Eigen::Vector3d(-1.0, 2.0, 0.0);
    const InertialBody sum = combineRigidBodies(a, b);
    EXPECT_DOUBLE_EQ(sum.mass, 4.0);
    const Eigen::Vector3d com(-0.5, 1.5, 0.0);
    EXPECT_LT((sum.centreOfMass - com).norm(), 1e-15);
    // Inertia about the common COM of the two points, directly.
    Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
    for (const InertialBody* p : {&a, &b}) {
        const Eigen::Vector3d d = p->centreOfMass - com;
        expected += p->mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    EXPECT_LT((sum.inertia - expected).norm(), 1e-14);
}

TEST(RigidBody, CombiningWithAMasslessBodyKeepsTheBody)
{
    InertialBody a;
    a.mass = 9.82033;
    a.centreOfMass = Eigen::Vector3d(0.00393, -0.00181, 0.03710);
    a.inertia << 0.26398, 0.01131, 0.00083, 0.01131, 0.21707, -0.00038, 0.00083, -0.00038, 0.47887;
    const InertialBody sum = combineRigidBodies(a, InertialBody{});
    EXPECT_DOUBLE_EQ(sum.mass, a.mass);
    EXPECT_LT((sum.centreOfMass - a.centreOfMass).norm(), 1e-17);
    EXPECT_LT((sum.inertia - a.inertia).norm(), 1e-17);
    const InertialBody none = combineRigidBodies(InertialBody{}, InertialBody{});
    EXPECT_EQ(none.mass, 0.0);
    EXPECT_EQ(none.centreOfMass, Eigen::Vector3d::Zero());
}

} // namespace
