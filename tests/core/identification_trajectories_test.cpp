#include "core/identification/identification_trajectories.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description.hpp"
#include "tests/support/cf1_geometry.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

namespace {

using namespace genu;
using identification::identificationTrajectories;
using identification::IdentificationTrajectoryOptions;

using genu::test::cf1;

// CF1's strokes (robot-model.md "Strokes").
constexpr double kStrokeMin[4] = {0.6537, 0.6474, 0.6502, 0.549};
constexpr double kStrokeMax[4] = {0.9337, 0.9274, 0.9302, 0.829};

TEST(IdentificationTrajectories, NineNamedTrajectoriesThatStartAndEndAtTheSamePose)
{
    const auto trajectories = identificationTrajectories();
    ASSERT_EQ(trajectories.size(), 9u);
    for (std::size_t k = 0; k < 9; ++k) {
        const auto& t = trajectories[k];
        EXPECT_EQ(t.name, "TRR" + std::to_string(k + 1));
        EXPECT_FALSE(t.motion.empty());
        ASSERT_GT(t.poses.size(), 1000u) << t.name;
        EXPECT_LT((t.poses.front() - t.poses.back()).norm(), 1e-12) << t.name;
    }
}

TEST(IdentificationTrajectories, StayWithinStrokesAndAwayFromTypeTwoSingularity)
{
    const model::Geometry g = cf1();
    for (const auto& t : identificationTrajectories()) {
        double smallestDeterminant = 1e9;
        for (const model::Pose& x : t.poses) {
            const model::ActuatorVector q = model::actuatorLengths(g, x);
            for (int i = 0; i < 4; ++i) {
                ASSERT_GT(q[i], kStrokeMin[i])
                    << t.name << " actuator " << i << " at " << x.transpose();
                ASSERT_LT(q[i], kStrokeMax[i])
                    << t.name << " actuator " << i << " at " << x.transpose();
            }
            smallestDeterminant = std::min(
                smallestDeterminant, std::abs(model::actuatorJacobian(g, x).determinant()));
        }
        EXPECT_GT(smallestDeterminant, 0.015)
            << t.name << ": robot-model.md's near-singular threshold";
    }
}

TEST(IdentificationTrajectories, PeakSpeedsAreTheNominalOnes)
{
    const IdentificationTrajectoryOptions o;
    for (const auto& t : identificationTrajectories(o)) {
        double linear = 0.0, angular = 0.0;
        for (std::size_t k = 1; k < t.poses.size(); ++k) {
            const model::Pose v = (t.poses[k] - t.poses[k - 1]) / o.samplePeriod;
            linear = std::max(linear, std::hypot(v[0], v[1]));
            angular = std::max({angular, std::abs(v[2]), std::abs(v[3])});
        }
        EXPECT_LE(linear, o.linearSpeed * 1.001) << t.name;
        EXPECT_LE(angular, o.angularSpeed * 1.001) << t.name;
        // The binding limit is nearly reached; on curved paths (TRR6-8) the fastest point of the
        // path is not where the time law peaks, so the peak stays somewhat below the nominal speed.
        EXPECT_GT(std::max(linear / o.linearSpeed, angular / o.angularSpeed), 0.85) << t.name;
    }
}

TEST(IdentificationTrajectories, MotionStartsAndStopsAtRest)
{
    const IdentificationTrajectoryOptions o;
    for (const auto& t : identificationTrajectories(o)) {
        const model::Pose first = (t.poses[1] - t.poses[0]) / o.samplePeriod;
        EXPECT_LT(first.norm(), 1e-4) << t.name;
    }
}

TEST(IdentificationTrajectories, RepetitionsAndPeriodScaleTheSampleCount)
{
    IdentificationTrajectoryOptions o;
    o.repetitions = 1;
    o.samplePeriod = 0.1;
    const auto one = identificationTrajectories(o);
    o.repetitions = 2;
    const auto two = identificationTrajectories(o);
    for (std::size_t k = 0; k < 9; ++k) {
        EXPECT_EQ(two[k].poses.size() - 1, 2 * (one[k].poses.size() - 1)) << one[k].name;
    }
}

TEST(IdentificationTrajectories, RejectsNonPositiveOptions)
{
    IdentificationTrajectoryOptions o;
    o.samplePeriod = 0.0;
    EXPECT_THROW(identificationTrajectories(o), std::invalid_argument);
    o = {};
    o.repetitions = 0;
    EXPECT_THROW(identificationTrajectories(o), std::invalid_argument);
    o = {};
    o.linearSpeed = -1.0;
    EXPECT_THROW(identificationTrajectories(o), std::invalid_argument);
}

} // namespace
