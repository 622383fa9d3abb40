#include "core/model/forward_kinematics.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "tests/support/allocation_guard.hpp"
#include "tests/support/cf1_geometry.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace genu::model;

using genu::test::cf1;

bool withinStrokes(const ActuatorVector& q)
{
    const double lo[4] = {0.6537, 0.6474, 0.6502, 0.549};
    const double hi[4] = {0.9337, 0.9274, 0.9302, 0.829};
    for (int i = 0; i < 4; ++i) {
        if (q[i] < lo[i] || q[i] > hi[i]) {
            return false;
        }
    }
    return true;
}

TEST(ForwardKinematics, InvertsInverseKinematicsOverSampledWorkspace)
{
    const Geometry g = cf1();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> zs(0.62, 0.80), xs(-0.20, 0.15), angles(-0.25, 0.25);
    int tested = 0;
    for (int n = 0; n < 4000 && tested < 1000; ++n) {
        const Pose x(xs(rng), zs(rng), angles(rng), angles(rng));
        const ActuatorVector q = actuatorLengths(g, x);
        if (!withinStrokes(q) || std::abs(actuatorJacobian(g, x).determinant()) < 0.015) {
            continue;
        }
        ++tested;
        // Warm start as at 100 Hz with a few cm and a few degrees of motion in between.
        const Pose start = x + Pose(0.01, -0.01, 0.03, -0.03);
        const ForwardKinematicsResult r = forwardKinematics(g, q, start);
        ASSERT_TRUE(r.converged) << "pose " << x.transpose();
        EXPECT_EQ(r.status, ForwardKinematicsStatus::Converged);
        EXPECT_LE(r.residual, 1e-12);
        EXPECT_LE((r.pose - x).cwiseAbs().maxCoeff(), 1e-10) << "pose " << x.transpose();
        EXPECT_LE(r.iterations, 8);
    }
    EXPECT_GE(tested, 500);
}

TEST(ForwardKinematics, ReproducesFirstRowOfLabTrr1)
{
    const ForwardKinematicsResult r = forwardKinematics(
        cf1(), ActuatorVector(0.646425, 0.652297, 0.655796, 0.620230), Pose(0.0, 0.70, 0.0, 0.0));
    ASSERT_TRUE(r.converged);
    const Pose expected(0.029390, 0.608390, 0.082380, 0.025656);
    // The lab's files carry 6 decimals: 1 um of actuator rounding moves the pose by a few um/urad.
    EXPECT_LE((r.pose - expected).cwiseAbs().maxCoeff(), 2e-5);
}

// Rows of the lab's files (trrK_cart: x z theta psi, trrK_qinde: q13 q23 q33 q42; row 1/3 into
// each), so that the check against the lab's own kinematics runs without the reference data too.
TEST(ForwardKinematics, ReproducesRowsOfLabTrr2589BothWays)
{
    struct Row {
        Pose pose;
        ActuatorVector q;
    };
    const Row rows[] = {
        {{0.046400, 0.700000, 0.161408, 0.000000},
            {0.763159, 0.729780, 0.739053, 0.707625}}, // trr2 row 18801
        {{0.000000, 0.670000, 0.000000, -0.276460},
            {0.684115, 0.751092, 0.762863, 0.686586}}, // trr5 row 7425
        {{0.021700, 0.719623, 0.111245, -0.086651},
            {0.763498, 0.757488, 0.777565, 0.730970}}, // trr8 row 16831
        {{0.150000, 0.670000, 0.349066, -0.181165},
            {0.819523, 0.726354, 0.712662, 0.670000}}, // trr9 row 8047
    };
    const Geometry g = cf1();
    for (const Row& row : rows) {
        EXPECT_LE((actuatorLengths(g, row.pose) - row.q).cwiseAbs().maxCoeff(), 5e-6)
            << row.pose.transpose();
        const ForwardKinematicsResult r = forwardKinematics(g, row.q, Pose(0.0, 0.70, 0.0, 0.0));
        ASSERT_TRUE(r.converged) << row.pose.transpose();
        EXPECT_LE((r.pose - row.pose).cwiseAbs().maxCoeff(), 2e-5) << row.pose.transpose();
    }
}

TEST(ForwardKinematics, ReportsNonFiniteInput)
{
    const double nan = std::nan("");
    const ForwardKinematicsResult r =
        forwardKinematics(cf1(), ActuatorVector(0.7, nan, 0.7, 0.7), Pose(0.0, 0.7, 0.0, 0.0));
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.status, ForwardKinematicsStatus::NonFinite);
    EXPECT_TRUE(r.pose.array().isNaN().all());
}

TEST(ForwardKinematics, ReportsFailureForUnreachableLengths)
{
    // Limbs far longer than the central one cannot close the chain.
    const ForwardKinematicsResult r =
        forwardKinematics(cf1(), ActuatorVector(1.9, 0.3, 1.9, 0.6), Pose(0.0, 0.7, 0.0, 0.0));
    EXPECT_FALSE(r.converged);
    EXPECT_NE(r.status, ForwardKinematicsStatus::Converged);
    EXPECT_TRUE(r.pose.array().isNaN().all());
}

// A Type II singular pose: det J changes sign in theta at x = 0.0166, z = 0.7076, psi = 0 (found by
// bisection, so the test does not depend on a printed constant).
Pose singularPose(const Geometry& g)
{
    const auto det = [&](double theta) {
        return actuatorJacobian(g, Pose(0.0166, 0.7076, theta, 0.0)).determinant();
    };
    double lo = -0.6, hi = -0.5;
    EXPECT_LT(det(lo) * det(hi), 0.0);
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((det(mid) > 0.0) == (det(hi) > 0.0) ? hi : lo) = mid;
    }
    return Pose(0.0166, 0.7076, lo, 0.0);
}

TEST(ForwardKinematics, ReportsNonConvergenceAtSingularPose)
{
    const Geometry g = cf1();
    const Pose singular = singularPose(g);
    const ActuatorVector q = actuatorLengths(g, singular);
    for (const double offset : {1e-1, 1e-2, 1e-3, 1e-4, 1e-6}) {
        for (const double sign : {1.0, -1.0}) {
            const ForwardKinematicsResult r = forwardKinematics(
                g, q, singular + Pose(0.3 * offset, -0.5 * offset, sign * offset, offset));
            EXPECT_FALSE(r.converged) << "offset " << offset;
            EXPECT_TRUE(r.pose.array().isNaN().all());
        }
    }
    const ForwardKinematicsResult atPose = forwardKinematics(g, q, singular);
    EXPECT_FALSE(atPose.converged);
    EXPECT_EQ(atPose.status, ForwardKinematicsStatus::SingularJacobian);
}

TEST(ForwardKinematics, ReportsJumpAcrossSingularityNearSingularPose)
{
    const Geometry g = cf1();
    const Pose near = singularPose(g) + Pose(0.0, 0.0, 0.01, 0.0);
    const ActuatorVector q = actuatorLengths(g, near);
    // From a warm start on the same side the pose is found ...
    const ForwardKinematicsResult same = forwardKinematics(g, q, near + Pose(0.0, 0.0, 0.004, 0.0));
    ASSERT_TRUE(same.converged);
    EXPECT_LE((same.pose - near).cwiseAbs().maxCoeff(), 1e-10);
    // ... from a warm start farther off, Newton lands in the mirror assembly mode, which is
    // reported.
    const ForwardKinematicsResult across =
        forwardKinematics(g, q, near + Pose(0.001, 0.001, 0.01, 0.01));
    EXPECT_FALSE(across.converged);
    EXPECT_EQ(across.status, ForwardKinematicsStatus::AssemblyModeChanged);
}

TEST(ForwardKinematics, DoesNotAllocate)
{
    const Geometry g = cf1();
    const Pose x(0.02, 0.70, 0.05, 0.02);
    const ActuatorVector q = actuatorLengths(g, x);
    genu::test::AllocationGuard guard;
    const ForwardKinematicsResult r = forwardKinematics(g, q, Pose(0.0, 0.7, 0.0, 0.0));
    EXPECT_EQ(guard.allocations(), 0u);
    EXPECT_TRUE(r.converged);
}

} // namespace

namespace {

TEST(ForwardKinematics, EveryStatusHasItsOwnText)
{
    using genu::model::ForwardKinematicsStatus;
    const ForwardKinematicsStatus all[] = {ForwardKinematicsStatus::Converged,
        ForwardKinematicsStatus::NotConverged, ForwardKinematicsStatus::SingularJacobian,
        ForwardKinematicsStatus::NonFinite, ForwardKinematicsStatus::AssemblyModeChanged};
    for (const auto a : all) {
        for (const auto b : all) {
            EXPECT_EQ(
                std::string(genu::model::statusText(a)) == genu::model::statusText(b), a == b);
        }
    }
}

} // namespace
