// The kinematics against the lab's own trajectory files (GENU_REFERENCE_DIR/trajectories):
// trrK_cart (x z theta psi) and trrK_qinde (q13 q23 q33 q42), one row per 10 ms, six decimals.
#include "core/model/forward_kinematics.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/model/singularity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace {

using namespace genu::model;

std::vector<Eigen::Vector4d> readRows(const std::string& name)
{
    const std::string path = std::string(GENU_REFERENCE_DIR) + "/trajectories/" + name;
    std::ifstream in(path);
    EXPECT_TRUE(in.good()) << path;
    std::vector<Eigen::Vector4d> rows;
    Eigen::Vector4d v;
    while (in >> v[0] >> v[1] >> v[2] >> v[3]) {
        rows.push_back(v);
    }
    EXPECT_TRUE(in.eof()) << path << ": unreadable after row " << rows.size();
    return rows;
}

struct Trajectory {
    std::vector<Eigen::Vector4d> poses, actuators;
};

Trajectory readTrajectory(const std::string& stem)
{
    Trajectory t{readRows(stem + "_cart.txt"), readRows(stem + "_qinde.txt")};
    EXPECT_EQ(t.poses.size(), t.actuators.size()) << stem;
    EXPECT_GT(t.poses.size(), 1000u) << stem;
    return t;
}

TEST(KinematicsReference, InverseKinematicsReproducesEveryRowOfTrr1To9Within5um)
{
    const RobotDescription robot = defaultRobotDescription();
    for (int k = 1; k <= 9; ++k) {
        const Trajectory t = readTrajectory("trr" + std::to_string(k));
        double worst = 0.0;
        for (std::size_t r = 0; r < t.poses.size(); ++r) {
            worst = std::max(worst,
                (actuatorLengths(robot.geometry, t.poses[r]) - t.actuators[r])
                    .cwiseAbs()
                    .maxCoeff());
        }
        EXPECT_LE(worst, 5e-6) << "trr" << k;
    }
}

TEST(KinematicsReference, ForwardKinematicsReproducesEveryPoseOfTrr1To9FromTheActuators)
{
    // The files' six decimals (0.5 um on q) move the pose by up to about 10 um or urad through
    // J^-1, so the pose is compared at 20 um/urad, and the actuators it gives back at round-off.
    const RobotDescription robot = defaultRobotDescription();
    for (int k = 1; k <= 9; ++k) {
        const Trajectory t = readTrajectory("trr" + std::to_string(k));
        Pose warm = robot.homePose;
        double worstPose = 0.0, worstActuators = 0.0;
        int failures = 0;
        for (std::size_t r = 0; r < t.poses.size(); ++r) {
            const ForwardKinematicsResult fk =
                forwardKinematics(robot.geometry, t.actuators[r], warm);
            if (!fk.converged) {
                ++failures;
                continue;
            }
            warm = fk.pose;
            worstPose = std::max(worstPose, (fk.pose - t.poses[r]).cwiseAbs().maxCoeff());
            worstActuators = std::max(worstActuators,
                (actuatorLengths(robot.geometry, fk.pose) - t.actuators[r]).cwiseAbs().maxCoeff());
        }
        EXPECT_EQ(failures, 0) << "trr" << k;
        EXPECT_LE(worstPose, 2e-5) << "trr" << k;
        EXPECT_LE(worstActuators, 1e-12) << "trr" << k;
    }
}

struct SingularityRun {
    int flaggedRows = 0;
    double smallestOts = M_PI;
    double smallestDeterminant = 1e9;
    int fkFailures = 0;
};

SingularityRun runThrough(const std::string& stem)
{
    const RobotDescription robot = defaultRobotDescription();
    const Trajectory t = readTrajectory(stem);
    SingularityRun run;
    Pose warm = robot.homePose;
    for (std::size_t r = 0; r < t.poses.size(); ++r) {
        const SingularityIndices s = singularityIndices(robot.geometry, robot.limits, t.poses[r]);
        run.flaggedRows += s.singular ? 1 : 0;
        run.smallestOts = std::min(run.smallestOts, s.otsAngleSmallest);
        run.smallestDeterminant = std::min(run.smallestDeterminant, std::abs(s.determinant));
        const ForwardKinematicsResult fk = forwardKinematics(robot.geometry, t.actuators[r], warm);
        if (fk.converged) {
            warm = fk.pose;
        } else {
            ++run.fkFailures;
        }
    }
    return run;
}

TEST(KinematicsReference, Trr15Vs1RunsIntoTheSingularityAndIsFlagged)
{
    const RobotDescription robot = defaultRobotDescription();
    const SingularityRun run = runThrough("trr15_vs1");
    // Both indices cross their thresholds, the OTS angle deep below it (limb 3 with the central
    // limb).
    EXPECT_LT(run.smallestOts, 0.25 * robot.limits.otsAngleMin);
    EXPECT_LT(run.smallestDeterminant, robot.limits.determinantMin);
    EXPECT_GT(run.flaggedRows, 1000);
}

TEST(KinematicsReference, Trr15Vns1StaysClearOfTheSingularity)
{
    const RobotDescription robot = defaultRobotDescription();
    const SingularityRun run = runThrough("trr15_vns1");
    // The lab planned this variant along the OTS threshold: its smallest angle is the threshold
    // within the 0.01 deg to which the files' six decimals reproduce the lab's angles; |det J|
    // stays clear.
    EXPECT_GE(run.smallestOts, robot.limits.otsAngleMin - 0.01 * M_PI / 180.0);
    EXPECT_GE(run.smallestDeterminant, robot.limits.determinantMin);
    EXPECT_EQ(run.fkFailures, 0);
}

} // namespace
