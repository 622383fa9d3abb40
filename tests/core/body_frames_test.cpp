#include "core/model/body_frames.hpp"

#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"
#include "tests/support/allocation_guard.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace genu::model;

const Geometry& cf1()
{
    static const Geometry geometry = defaultRobotDescription().geometry;
    return geometry;
}

const Pose kPoses[] = {
    {0.0, 0.70, 0.0, 0.0}, {0.029390, 0.608390, 0.082380, 0.025656}, {-0.15, 0.72, -0.2, 0.2}};

Eigen::Matrix3d rotation(const BodyFrame<double>& f)
{
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(f.rotation.data());
}
Eigen::Vector3d origin(const BodyFrame<double>& f)
{
    return Eigen::Map<const Eigen::Vector3d>(f.origin.data());
}

TEST(BodyFrames, RotationsAreProperAndOrthonormal)
{
    for (const Pose& x : kPoses) {
        const BodyFrames<double> frames = bodyFrames<double>(cf1(), {x[0], x[1], x[2], x[3]});
        for (const BodyFrame<double>& f : frames.body) {
            const Eigen::Matrix3d r = rotation(f);
            EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-14);
            EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
        }
    }
}

TEST(BodyFrames, FollowTheJointDefinitionsThroughTheLimbAngles)
{
    // robot-model.md, "Joints (derived)", built here from the IK angles with trigonometry.
    for (const Pose& x : kPoses) {
        const BodyFrames<double> frames = bodyFrames<double>(cf1(), {x[0], x[1], x[2], x[3]});
        const Coordinates q = inverseKinematics(cf1(), x);
        const Eigen::Vector3d p(x[0], 0.0, x[1]);
        for (int i = 0; i < 3; ++i) {
            const double c1 = std::cos(q[2 * i]), s1 = std::sin(q[2 * i]);
            const double c2 = std::cos(q[2 * i + 1]), s2 = std::sin(q[2 * i + 1]);
            Eigen::Matrix3d expected;
            expected.col(0) << c1 * c2, s2, s1 * c2;
            expected.col(1) << -s1, 0.0, c1;
            expected.col(2) << c1 * s2, -c2, s1 * s2;
            const Eigen::Vector3d a = cf1().baseJoints[static_cast<std::size_t>(i)];
            const BodyFrame<double>& cylinder = frames.body[static_cast<std::size_t>(2 * i)];
            const BodyFrame<double>& rod = frames.body[static_cast<std::size_t>(2 * i + 1)];
            EXPECT_LT((rotation(cylinder) - expected).norm(), 1e-14) << "limb " << i + 1;
            EXPECT_LT((rotation(rod) - expected).norm(), 1e-14) << "limb " << i + 1;
            EXPECT_LT((origin(cylinder) - a).norm(), 1e-15);
            // The rod's origin is the spherical joint B_i = A_i + q_i3 u_i.
            EXPECT_LT((origin(rod) - (a + q[kQ13 + i] * expected.col(2))).norm(), 1e-14);
            EXPECT_NEAR(frames.actuators[static_cast<std::size_t>(i)], q[kQ13 + i], 1e-15);
        }
        const double q41 = q[kQ41], q42 = q[kQ42];
        const Eigen::Vector3d w(-std::sin(q41), 0.0, std::cos(q41));
        const Eigen::Vector3d a4(cf1().centralOffset, 0.0, 0.0);
        const BodyFrame<double>& cylinder = frames.body[bodyIndex(Body::CentralCylinder)];
        EXPECT_LT((rotation(cylinder).col(2) - w).norm(), 1e-15);
        EXPECT_LT(
            (rotation(cylinder).col(0) - Eigen::Vector3d(std::cos(q41), 0.0, std::sin(q41))).norm(),
            1e-15);
        EXPECT_LT((origin(cylinder) - a4).norm(), 1e-15);
        const BodyFrame<double>& rod = frames.body[bodyIndex(Body::CentralRod)];
        EXPECT_LT((rotation(rod).col(1) + w).norm(), 1e-15);
        EXPECT_LT((rotation(rod).col(2) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
        // The rod's COM (0, 0.15148, 0) lies q42 - 0.15148 from A4 along w.
        const Eigen::Vector3d com =
            origin(rod) + rotation(rod) * Eigen::Vector3d(0.0, 0.15148, 0.0);
        EXPECT_LT((com - (a4 + (q42 - 0.15148) * w)).norm(), 1e-14);
        EXPECT_NEAR(frames.actuators[3], q42, 1e-15);
        const BodyFrame<double>& platform = frames.body[bodyIndex(Body::Platform)];
        EXPECT_LT((origin(platform) - p).norm(), 1e-15);
        const Eigen::Matrix3d expectedPlatform =
            (Eigen::AngleAxisd(x[2], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(x[3], Eigen::Vector3d::UnitZ()))
                .toRotationMatrix();
        EXPECT_LT((rotation(platform) - expectedPlatform).norm(), 1e-15);
    }
}

TEST(BodyFrames, DoesNotAllocate)
{
    const Geometry& g = cf1();
    genu::test::AllocationGuard guard;
    const BodyFrames<double> frames = bodyFrames<double>(g, {0.02, 0.7, 0.05, 0.02});
    EXPECT_EQ(guard.allocations(), 0u);
    EXPECT_TRUE(std::isfinite(frames.actuators[0]));
}

} // namespace
