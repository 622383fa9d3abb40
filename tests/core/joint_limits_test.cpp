#include "core/model/joint_limits.hpp"

#include "core/model/inverse_kinematics.hpp"
#include "core/model/singularity.hpp"
#include "tests/support/allocation_guard.hpp"
#include "tests/support/cf1_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace genu::model;

using genu::test::cf1;

Limits cf1Limits()
{
    Limits l;
    l.strokes = {{{0.6537, 0.9337}, {0.6474, 0.9274}, {0.6502, 0.9302}, {0.549, 0.829}}};
    l.sphericalConeMax = 38.0 * M_PI / 180.0;
    l.centralUJointMax = M_PI / 2;
    l.determinantMin = 0.015;
    l.otsAngleMin = 2.0 * M_PI / 180.0;
    return l;
}

TEST(JointLimits, CentralPoseIsWithinEveryLimit)
{
    const LimitCheck check =
        checkLimits(cf1Limits(), inverseKinematics(cf1(), Pose(0.0, 0.7, 0.0, 0.0)));
    EXPECT_TRUE(check.withinLimits());
    EXPECT_TRUE(describeViolations(check, cf1Limits()).empty());
    // Limb 1 runs from (-0.4, 0, 0) to (-0.3, 0, 0.7): atan(0.1/0.7) from the normal z.
    EXPECT_NEAR(check.coneAngles[0], std::atan(0.1 / 0.7), 1e-12);
    // Central limb: q41 = atan2(d4 - x, z) = atan2(0.15, 0.7).
    EXPECT_NEAR(check.centralUJointAngle, std::atan2(0.15, 0.7), 1e-12);
}

TEST(JointLimits, FeasibleRangesOfRobotModelAreFeasibleAndEndNearTheirEdges)
{
    // robot-model.md, feasible x at theta = psi = 0 (within limits and away from singularity): the
    // edges it gives are feasible, and 5 cm beyond each edge the robot is not.
    const Geometry g = cf1();
    const Limits limits = cf1Limits();
    const auto feasible = [&](double x, double z) {
        const Pose pose(x, z, 0.0, 0.0);
        return checkLimits(limits, inverseKinematics(g, pose)).withinLimits() &&
            !singularityIndices(g, limits, pose).singular;
    };
    const double ranges[4][3] = {
        {0.65, -0.20, 0.175}, {0.70, -0.25, 0.175}, {0.75, -0.20, 0.15}, {0.80, -0.05, 0.125}};
    for (const auto& r : ranges) {
        EXPECT_TRUE(feasible(r[1], r[0])) << "z " << r[0] << " x " << r[1];
        EXPECT_TRUE(feasible(r[2], r[0])) << "z " << r[0] << " x " << r[2];
        EXPECT_FALSE(feasible(r[1] - 0.05, r[0])) << "z " << r[0];
        EXPECT_FALSE(feasible(r[2] + 0.05, r[0])) << "z " << r[0];
    }
}

TEST(JointLimits, ReportsStrokeViolationWithValueAndBound)
{
    const Limits limits = cf1Limits();
    Coordinates q = inverseKinematics(cf1(), Pose(0.0, 0.7, 0.0, 0.0));
    q[kQ23] = 0.95;
    q[kQ42] = 0.5;
    const LimitCheck check = checkLimits(limits, q);
    EXPECT_EQ(check.violations, kStrokeQ23 | kStrokeQ42);
    const std::vector<std::string> lines = describeViolations(check, limits);
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0], "q23 stroke: 0.95 > 0.9274 m");
    EXPECT_EQ(lines[1], "q42 stroke: 0.5 < 0.549 m");
}

TEST(JointLimits, ReportsSphericalConeAndCentralUJoint)
{
    Limits limits = cf1Limits();
    const Coordinates q = inverseKinematics(cf1(), Pose(0.0, 0.7, 0.3, 0.0));
    const LimitCheck base = checkLimits(limits, q);
    limits.sphericalConeMax = base.coneAngles[1] - 1e-3;
    limits.centralUJointMax = std::abs(base.centralUJointAngle) - 1e-3;
    const LimitCheck check = checkLimits(limits, q);
    EXPECT_NE(check.violations & kCone2, 0u);
    EXPECT_NE(check.violations & kCentralUJoint, 0u);
    bool coneLine = false, uJointLine = false;
    for (const std::string& line : describeViolations(check, limits)) {
        coneLine = coneLine || line.rfind("spherical joint 2 cone: ", 0) == 0;
        uJointLine = uJointLine || line.rfind("central U joint: |theta + q41| = ", 0) == 0;
    }
    EXPECT_TRUE(coneLine);
    EXPECT_TRUE(uJointLine);
}

TEST(JointLimits, ConeAngleIsAngleBetweenLimbAndPlatformNormal)
{
    const Geometry g = cf1();
    const Pose x(0.05, 0.72, 0.2, -0.15);
    const LimitCheck check = checkLimits(cf1Limits(), inverseKinematics(g, x));
    const std::array<double, 9> r = platformRotation(x[2], x[3]);
    const Eigen::Matrix3d rotation =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
    for (int i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Eigen::Vector3d l =
            Eigen::Vector3d(x[0], 0.0, x[1]) + rotation * g.platformJoints[k] - g.baseJoints[k];
        EXPECT_NEAR(check.coneAngles[k], std::acos(l.normalized().dot(rotation.col(2))), 1e-12)
            << "limb " << i + 1;
    }
}

TEST(JointLimits, NonFiniteCoordinatesAreAViolation)
{
    Coordinates q = Coordinates::Zero();
    q[kQ13] = std::nan("");
    const LimitCheck check = checkLimits(cf1Limits(), q);
    EXPECT_EQ(check.violations, kNonFinite);
    EXPECT_FALSE(check.withinLimits());
}

TEST(JointLimits, DoesNotAllocate)
{
    const Limits limits = cf1Limits();
    const Coordinates q = inverseKinematics(cf1(), Pose(0.02, 0.7, 0.05, 0.02));
    genu::test::AllocationGuard guard;
    const LimitCheck check = checkLimits(limits, q);
    EXPECT_EQ(guard.allocations(), 0u);
    EXPECT_TRUE(check.withinLimits());
}

} // namespace
