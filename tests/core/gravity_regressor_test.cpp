#include "core/model/gravity_regressor.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/forward_kinematics.hpp"
#include "core/model/gravity_parameter_names.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/allocation_guard.hpp"
#include "tests/support/trajectory_shapes.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace {

using namespace genu::model;

const RobotDescription& cf1()
{
    static const RobotDescription description = defaultRobotDescription();
    return description;
}

const Pose kPoses[] = {{0.0, 0.70, 0.0, 0.0}, {0.029390, 0.608390, 0.082380, 0.025656},
    {-0.15, 0.72, -0.2, 0.2}, {0.1, 0.78, 0.15, -0.25}};

const char* const kNullParameters[] = {"m11", "m21", "m31", "m41", "my41", "mz42"};

GravityParameters randomParameters(unsigned seed)
{
    std::mt19937 generator(seed);
    std::uniform_real_distribution<double> value(-2.0, 2.0);
    GravityParameters phi;
    for (double& p : phi) {
        p = value(generator);
    }
    return phi;
}

TEST(GravityRegressor, PoseRegressorMatchesFiniteDifferencesOfPotentialEnergy)
{
    const Geometry& g = cf1().geometry;
    const double h = 1e-6;
    for (const Pose& x : kPoses) {
        const GravityRegressor poseRegressor = poseGravityRegressor(g, x);
        for (int k = 0; k < kGravityParameterCount; ++k) {
            const GravityParameters unit = GravityParameters::Unit(k);
            for (int c = 0; c < 4; ++c) {
                const double fd = genu::test::centralDifferenceAt(
                    [&](const Pose& p) { return potentialEnergy(g, unit, p); }, x, c, h);
                EXPECT_NEAR(poseRegressor(c, k), fd, 1e-7)
                    << gravityParameterNames()[static_cast<std::size_t>(k)] << " pose coordinate "
                    << c;
            }
        }
    }
}

TEST(GravityRegressor, EqualsInverseTransposeJacobianTimesPoseRegressor)
{
    const Geometry& g = cf1().geometry;
    for (const Pose& x : kPoses) {
        const Eigen::Matrix4d j = actuatorJacobian(g, x);
        const GravityRegressor back = j.transpose() * gravityRegressor(g, x);
        EXPECT_LT((back - poseGravityRegressor(g, x)).cwiseAbs().maxCoeff(), 1e-11);
    }
}

TEST(GravityRegressor, GravityEqualsDerivativeOfPotentialThroughTheClosedChain)
{
    // G_i = dU/dq_i with the other actuators held: U(FK(q_ind)), the chain closed by forward
    // kinematics.
    const Geometry& g = cf1().geometry;
    const GravityParameters phi = gravityParameters(cf1().bodies);
    const double h = 1e-6;
    for (const Pose& x : kPoses) {
        const ActuatorVector q = actuatorLengths(g, x);
        const ActuatorVector gravity = gravityForces(g, phi, x);
        for (int i = 0; i < 4; ++i) {
            const ActuatorVector step = ActuatorVector::Unit(i) * h;
            const ForwardKinematicsResult plus = forwardKinematics(g, q + step, x);
            const ForwardKinematicsResult minus = forwardKinematics(g, q - step, x);
            ASSERT_TRUE(plus.converged && minus.converged);
            const double fd =
                (potentialEnergy(g, phi, plus.pose) - potentialEnergy(g, phi, minus.pose)) /
                (2.0 * h);
            EXPECT_NEAR(gravity[i], fd, 1e-6 * (1.0 + std::abs(fd)))
                << "actuator " << i << " at " << x.transpose();
        }
    }
}

TEST(GravityRegressor, RegressorTimesParametersEqualsGravity)
{
    const Geometry& g = cf1().geometry;
    for (unsigned seed = 1; seed <= 3; ++seed) {
        const GravityParameters phi = randomParameters(seed);
        for (const Pose& x : kPoses) {
            const GravityTerms terms = gravityTerms(g, phi, x);
            const ActuatorVector direct = gravityForces(g, phi, x);
            EXPECT_LT((terms.regressor * phi - direct).norm(), 1e-11 * (1.0 + direct.norm()));
            EXPECT_LT((terms.gravity - direct).norm(), 1e-11 * (1.0 + direct.norm()));
            EXPECT_LT(
                (terms.regressor - gravityRegressor(g, x)).norm(), 1e-12 * terms.regressor.norm());
        }
    }
}

TEST(GravityRegressor, ParametersAreMassAndFirstMomentsInPaperOrder)
{
    const GravityParameters phi = gravityParameters(cf1().bodies);
    const InertialBody& rod = cf1().bodies[static_cast<std::size_t>(Body::CentralRod)];
    const int k = gravityParameterIndex("m42");
    ASSERT_GE(k, 0);
    EXPECT_DOUBLE_EQ(phi[k], rod.mass);
    EXPECT_DOUBLE_EQ(phi[gravityParameterIndex("my42")], rod.mass * rod.centreOfMass.y());
    EXPECT_DOUBLE_EQ(phi[gravityParameterIndex("mz_m")],
        cf1().bodies[static_cast<std::size_t>(Body::Platform)].mass *
            cf1().bodies[static_cast<std::size_t>(Body::Platform)].centreOfMass.z());
}

TEST(GravityRegressor, NullColumnsAreExactlyZeroEverywhere)
{
    const Geometry& g = cf1().geometry;
    for (const Pose& x : genu::test::trrLikePoses(7)) {
        const GravityRegressor k = gravityRegressor(g, x);
        for (const char* name : kNullParameters) {
            const int column = gravityParameterIndex(name);
            ASSERT_GE(column, 0);
            EXPECT_EQ(k.col(column).cwiseAbs().maxCoeff(), 0.0) << name;
        }
    }
}

TEST(GravityRegressor, HoldingForcesAtCentralPoseMatchDerivedValues)
{
    // robot-model.md: X = (0, 0.70, 0, 0) -> (21.8, 33.9, -49.4, 139.2) N without the boot.
    const ActuatorVector gravity =
        gravityForces(cf1().geometry, gravityParameters(cf1().bodies), Pose(0.0, 0.70, 0.0, 0.0));
    const ActuatorVector expected(21.8, 33.9, -49.4, 139.2);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(gravity[i], expected[i], 0.06) << "actuator " << i;
    }
}

TEST(GravityRegressor, StackedOverTrrLikePathsHasSixNullColumnsAndRankFifteen)
{
    const Geometry& g = cf1().geometry;
    const std::vector<Pose> poses = genu::test::trrLikePoses(25);
    Eigen::MatrixXd stacked(4 * static_cast<Eigen::Index>(poses.size()), kGravityParameterCount);
    for (std::size_t n = 0; n < poses.size(); ++n) {
        const ActuatorVector q = actuatorLengths(g, poses[n]);
        for (int i = 0; i < 4; ++i) {
            ASSERT_GE(q[i], cf1().limits.strokes[static_cast<std::size_t>(i)].min)
                << poses[n].transpose();
            ASSERT_LE(q[i], cf1().limits.strokes[static_cast<std::size_t>(i)].max)
                << poses[n].transpose();
        }
        ASSERT_GT(
            std::abs(actuatorJacobian(g, poses[n]).determinant()), cf1().limits.determinantMin)
            << poses[n].transpose();
        stacked.middleRows<4>(4 * static_cast<Eigen::Index>(n)) = gravityRegressor(g, poses[n]);
    }
    const double largest = stacked.colwise().norm().maxCoeff();
    std::vector<std::string> nullNames;
    for (int k = 0; k < kGravityParameterCount; ++k) {
        if (stacked.col(k).norm() <= 1e-12 * largest) {
            nullNames.emplace_back(gravityParameterNames()[static_cast<std::size_t>(k)]);
        }
    }
    EXPECT_EQ(nullNames, (std::vector<std::string>{"m11", "m21", "m31", "m41", "my41", "mz42"}));

    // Rank with a relative tolerance of 1e-9 of the largest singular value; the gap is checked too,
    // so that the count does not hinge on the tolerance.
    const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(stacked).singularValues();
    const double tolerance = 1e-9 * sigma[0];
    const Eigen::Index rank = (sigma.array() > tolerance).count();
    EXPECT_EQ(rank, 15);
    EXPECT_GT(sigma[14], 1e-6 * sigma[0]);
    EXPECT_LT(sigma[15], 1e-12 * sigma[0]);
}

TEST(GravityRegressor, EvaluationsDoNotAllocate)
{
    const Geometry& g = cf1().geometry;
    const GravityParameters phi = gravityParameters(cf1().bodies);
    const Pose x(0.02, 0.7, 0.05, 0.02);
    genu::test::AllocationGuard guard;
    const GravityRegressor k = gravityRegressor(g, x);
    const GravityRegressor kx = poseGravityRegressor(g, x);
    const GravityTerms terms = gravityTerms(g, phi, x);
    const ActuatorVector gravity = gravityForces(g, phi, x);
    const double u = potentialEnergy(g, phi, x);
    EXPECT_EQ(guard.allocations(), 0u);
    EXPECT_TRUE(k.allFinite() && kx.allFinite() && terms.regressor.allFinite() &&
        gravity.allFinite() && std::isfinite(u));
}

} // namespace
