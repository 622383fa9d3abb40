#include "core/model/inverse_kinematics.hpp"
#include "tests/support/cf1_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace genu::model;

using genu::test::cf1;

TEST(InverseKinematics, ReproducesFirstRowOfLabTrr1)
{
    const ActuatorVector q = actuatorLengths(cf1(), Pose(0.029390, 0.608390, 0.082380, 0.025656));
    const ActuatorVector expected(0.646425, 0.652297, 0.655796, 0.620230);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(q[i], expected[i], 5e-6) << "actuator " << i;
    }
}

TEST(InverseKinematics, ReproducesDerivedCentralPose)
{
    const ActuatorVector q = actuatorLengths(cf1(), Pose(0.0, 0.70, 0.0, 0.0));
    const ActuatorVector expected(0.707107, 0.745754, 0.755178, 0.715891);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(q[i], expected[i], 1e-6) << "actuator " << i;
    }
}

} // namespace
