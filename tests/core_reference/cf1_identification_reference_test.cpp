// The offline identification on the lab's own TRR1-9 poses (GENU_REFERENCE_DIR/trajectories) with
// the CAD data: algorithms.md's independent check says 30 non-null, rank 15, cond(W_base) about
// 340, 95 % reached with 7 parameters (cond about 48): mass sum, mz22, mz32, mz12, mx12, mx22,
// my42.
#include "core/identification/base_parameters.hpp"
#include "core/identification/relevant_parameters.hpp"
#include "core/model/gravity_parameter_names.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/robot_description_loader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace {

using namespace genu;

// Every stride-th pose (x z theta psi per row) of trrK_cart.txt, K = 1..9.
std::vector<model::Pose> labPoses(int stride)
{
    std::vector<model::Pose> poses;
    for (int k = 1; k <= 9; ++k) {
        const std::string path =
            std::string(GENU_REFERENCE_DIR) + "/trajectories/trr" + std::to_string(k) + "_cart.txt";
        std::ifstream in(path);
        EXPECT_TRUE(in.good()) << path;
        double x = 0.0, z = 0.0, theta = 0.0, psi = 0.0;
        for (int row = 0; in >> x >> z >> theta >> psi; ++row) {
            if (row % stride == 0) {
                poses.emplace_back(x, z, theta, psi);
            }
        }
    }
    return poses;
}

TEST(Cf1IdentificationOnLabTrajectories, ReproducesTheIndependentCheck)
{
    const model::RobotDescription d = model::defaultRobotDescription();
    const std::vector<model::Pose> poses = labPoses(50);
    ASSERT_GT(poses.size(), 5000u);
    Eigen::MatrixXd w(4 * static_cast<Eigen::Index>(poses.size()), model::kGravityParameterCount);
    for (std::size_t k = 0; k < poses.size(); ++k) {
        w.middleRows(4 * static_cast<Eigen::Index>(k), 4) =
            model::gravityRegressor(d.geometry, poses[k]);
    }
    std::vector<std::string> names;
    for (const auto n : model::gravityParameterNames()) {
        names.emplace_back(n);
    }
    const auto base =
        identification::identifyBaseParameters(w, identification::robotPriorityOrder(names));
    EXPECT_EQ(base.nonNullParameters.size(), 30u);
    EXPECT_EQ(base.rank, 15);
    EXPECT_NEAR(base.conditionBase, 340.0, 0.05 * 340.0);

    const Eigen::VectorXd phiBase =
        identification::baseParameterValues(base, model::gravityParameters(d.bodies));
    const auto selection =
        identification::selectRelevantParameters(base.baseRegressor, phiBase, 0.95);
    std::vector<std::string> relevant;
    for (const int j : selection.relevant) {
        relevant.push_back(identification::formatExpression(
            base.parameters[static_cast<std::size_t>(j)].terms, names));
    }
    EXPECT_EQ(relevant,
        (std::vector<std::string>{"m_m + m12 + m22 + m32 + m42", "mz22 + mz21", "mz32 + mz31",
            "mz12 + mz11", "mx12 + mx11", "mx22 + mx21", "my42 - mz41"}));
    EXPECT_NEAR(selection.condition, 48.0, 0.05 * 48.0);
}

} // namespace
