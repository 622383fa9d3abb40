// The stacked gravity regressor over the lab's nine identification trajectories (the paper's
// section 2.6 and Table 2): 6 null columns and rank 15.

#include "core/model/gravity_regressor.hpp"

#include "core/model/gravity_parameter_names.hpp"
#include "core/model/robot_description_loader.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace genu::model;

// Every stride-th row of trajectories/trrK_cart.txt (x z theta psi).
std::vector<Pose> readPoses(int k, int stride)
{
    const std::string path =
        std::string(GENU_REFERENCE_DIR) + "/trajectories/trr" + std::to_string(k) + "_cart.txt";
    std::ifstream file(path);
    EXPECT_TRUE(file.is_open()) << path;
    std::vector<Pose> poses;
    std::string line;
    for (int row = 0; std::getline(file, line); ++row) {
        if (row % stride != 0) {
            continue;
        }
        std::istringstream fields(line);
        Pose x;
        if (fields >> x[0] >> x[1] >> x[2] >> x[3]) {
            poses.push_back(x);
        }
    }
    return poses;
}

TEST(GravityRegressorReference, StackedOverTrr1To9HasSixNullColumnsAndRankFifteen)
{
    const Geometry g = defaultRobotDescription().geometry;
    std::vector<Pose> poses;
    for (int k = 1; k <= 9; ++k) {
        const std::vector<Pose> trajectory = readPoses(k, 50);
        ASSERT_GT(trajectory.size(), 100u) << "trr" << k;
        poses.insert(poses.end(), trajectory.begin(), trajectory.end());
    }
    Eigen::MatrixXd stacked(4 * static_cast<Eigen::Index>(poses.size()), kGravityParameterCount);
    for (std::size_t n = 0; n < poses.size(); ++n) {
        stacked.middleRows<4>(4 * static_cast<Eigen::Index>(n)) = gravityRegressor(g, poses[n]);
    }
    ASSERT_TRUE(stacked.allFinite());

    const double largest = stacked.colwise().norm().maxCoeff();
    std::vector<std::string> nullNames;
    for (int k = 0; k < kGravityParameterCount; ++k) {
        if (stacked.col(k).norm() <= 1e-12 * largest) {
            nullNames.emplace_back(gravityParameterNames()[static_cast<std::size_t>(k)]);
        }
    }
    EXPECT_EQ(nullNames, (std::vector<std::string>{"m11", "m21", "m31", "m41", "my41", "mz42"}));

    // Singular values of the stacked matrix from those of its triangular factor (same values, 36 x
    // 36).
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(stacked);
    const Eigen::MatrixXd r =
        qr.matrixQR().topRows(kGravityParameterCount).triangularView<Eigen::Upper>();
    const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(r).singularValues();
    // Relative tolerance 1e-9; the gap around it is checked as well.
    const Eigen::Index rank = (sigma.array() > 1e-9 * sigma[0]).count();
    EXPECT_EQ(rank, 15);
    EXPECT_GT(sigma[14], 1e-6 * sigma[0]);
    EXPECT_LT(sigma[15], 1e-12 * sigma[0]);
    RecordProperty("sigma_ratio_15", std::to_string(sigma[14] / sigma[0]));
}

} // namespace
