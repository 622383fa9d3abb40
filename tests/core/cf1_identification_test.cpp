// The offline identification of algorithms.md on CF1's CAD data over the product's generated
// TRR-like trajectories: the base of the paper's Table 2 and the relevant set of the independent
// check.
#include "core/identification/base_parameters.hpp"
#include "core/identification/identification_trajectories.hpp"
#include "core/identification/relevant_parameters.hpp"
#include "core/model/gravity_parameter_names.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/robot_description_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace genu;

std::vector<std::string> parameterNames()
{
    std::vector<std::string> names;
    for (const auto n : model::gravityParameterNames()) {
        names.emplace_back(n);
    }
    return names;
}

// W_G stacked over the nine trajectories, one pose every 0.5 s.
Eigen::MatrixXd stackedRegressor(const model::Geometry& g)
{
    identification::IdentificationTrajectoryOptions o;
    o.samplePeriod = 0.5;
    std::vector<model::Pose> poses;
    for (const auto& t : identification::identificationTrajectories(o)) {
        poses.insert(poses.end(), t.poses.begin(), t.poses.end());
    }
    Eigen::MatrixXd w(4 * static_cast<Eigen::Index>(poses.size()), model::kGravityParameterCount);
    for (std::size_t k = 0; k < poses.size(); ++k) {
        w.middleRows(4 * static_cast<Eigen::Index>(k), 4) = model::gravityRegressor(g, poses[k]);
    }
    return w;
}

class Cf1Identification : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        description_ = new model::RobotDescription(model::defaultRobotDescription());
        w_ = new Eigen::MatrixXd(stackedRegressor(description_->geometry));
        base_ = new identification::BaseParameterSet(identification::identifyBaseParameters(
            *w_, identification::robotPriorityOrder(parameterNames())));
    }
    static void TearDownTestSuite()
    {
        delete base_;
        delete w_;
        delete description_;
    }

    static std::vector<std::string> expressions()
    {
        std::vector<std::string> out;
        for (const auto& p : base_->parameters) {
            out.push_back(identification::formatExpression(p.terms, parameterNames()));
        }
        return out;
    }

    static inline model::RobotDescription* description_ = nullptr;
    static inline Eigen::MatrixXd* w_ = nullptr;
    static inline identification::BaseParameterSet* base_ = nullptr;
};

TEST_F(Cf1Identification, SixNullColumnsThirtyNonNullRankFifteen)
{
    const auto names = parameterNames();
    std::vector<std::string> nulls;
    for (const int c : base_->nullParameters) {
        nulls.push_back(names[static_cast<std::size_t>(c)]);
    }
    EXPECT_EQ(nulls, (std::vector<std::string>{"m11", "m21", "m31", "m41", "my41", "mz42"}));
    EXPECT_EQ(base_->nonNullParameters.size(), 30u);
    EXPECT_EQ(base_->rank, 15);
}

TEST_F(Cf1Identification, BaseParametersHaveThePhysicalFormOfTable2)
{
    // The paper's Table 2 (its signs of the central limb follow its own frames; robot-model.md's
    // frames give mx42 + mx41), with Table 3's coefficients Rp1 = 0.300, Rp2 cos alpha2 = 0.193,
    // Rp2 sin alpha2 = 0.230, Rp3 sin alpha3 = 0.300.
    const std::vector<std::string> expected = {"m_m + m12 + m22 + m32 + m42",
        "mx_m - 0.300 m12 + 0.193 m22", "my_m + 0.230 m22 - 0.300 m32", "mz_m", "mx12 + mx11",
        "my12 + my11", "mz12 + mz11", "mx22 + mx21", "my22 + my21", "mz22 + mz21", "mx32 + mx31",
        "my32 + my31", "mz32 + mz31", "mx42 + mx41", "my42 - mz41"};
    EXPECT_EQ(expressions(), expected);
}

TEST_F(Cf1Identification, BaseReproducesTheGravityOfAnyParameterVector)
{
    const Eigen::VectorXd cad = model::gravityParameters(description_->bodies);
    std::mt19937 rng(4);
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::VectorXd random(model::kGravityParameterCount);
    for (Eigen::Index k = 0; k < random.size(); ++k) {
        random(k) = n(rng);
    }
    for (const Eigen::VectorXd& phi : {cad, random}) {
        const Eigen::VectorXd g = *w_ * phi;
        const Eigen::VectorXd gBase =
            base_->baseRegressor * identification::baseParameterValues(*base_, phi);
        EXPECT_LT((g - gBase).norm(), 1e-10 * g.norm());
    }
    // The moving mass of robot-model.md.
    EXPECT_NEAR(identification::baseParameterValues(*base_, cad)(0), 14.14, 0.005);
}

TEST_F(Cf1Identification, RelevantSetAtNinetyFivePercentIsTheIndependentChecksSeven)
{
    const Eigen::VectorXd phiBase =
        identification::baseParameterValues(*base_, model::gravityParameters(description_->bodies));
    const auto selection =
        identification::selectRelevantParameters(base_->baseRegressor, phiBase, 0.95);
    const auto all = expressions();
    std::vector<std::string> relevant;
    for (const int j : selection.relevant) {
        relevant.push_back(all[static_cast<std::size_t>(j)]);
    }
    ASSERT_EQ(relevant.size(), 7u);
    EXPECT_EQ(relevant.front(), "m_m + m12 + m22 + m32 + m42");
    std::vector<std::string> sorted = relevant;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted,
        (std::vector<std::string>{"m_m + m12 + m22 + m32 + m42", "mx12 + mx11", "mx22 + mx21",
            "my42 - mz41", "mz12 + mz11", "mz22 + mz21", "mz32 + mz31"}));
    // Removing the weak parameters is what makes the problem well conditioned (paper: 647 -> 74).
    EXPECT_LT(selection.condition, base_->conditionBase / 4.0);
}

TEST_F(Cf1Identification, BuiltInDescriptionCarriesTheComputedRelevantSet)
{
    const Eigen::VectorXd phiBase =
        identification::baseParameterValues(*base_, model::gravityParameters(description_->bodies));
    const auto selection =
        identification::selectRelevantParameters(base_->baseRegressor, phiBase, 0.95);
    const auto& file = description_->relevantParameters;
    ASSERT_EQ(file.size(), 8u) << "the 7 of the CAD data and the paper's 8th (mx32 + mx31)";
    auto sameTerms = [](const model::RelevantParameter& r, const identification::BaseParameter& b) {
        if (r.leading != b.leading || r.terms.size() != b.terms.size()) {
            return false;
        }
        for (std::size_t k = 0; k < r.terms.size(); ++k) {
            if (r.terms[k].parameter != b.terms[k].parameter ||
                std::abs(r.terms[k].coefficient - b.terms[k].coefficient) > 1e-9) {
                return false;
            }
        }
        return true;
    };
    // The same seven, in any order: their ranking by contribution depends on the trajectories.
    ASSERT_EQ(selection.relevant.size(), 7u);
    for (std::size_t k = 0; k < selection.relevant.size(); ++k) {
        const auto& computed = base_->parameters[static_cast<std::size_t>(selection.relevant[k])];
        const auto inFile = std::find_if(file.begin(), file.begin() + 7,
            [&](const model::RelevantParameter& r) { return sameTerms(r, computed); });
        EXPECT_NE(inFile, file.begin() + 7) << "computed relevant parameter " << k;
        EXPECT_FALSE(file[k].hasIdentifiedValue) << "values come from the inertial data";
    }
    const auto eighth = std::find_if(base_->parameters.begin(), base_->parameters.end(),
        [&](const identification::BaseParameter& b) { return sameTerms(file[7], b); });
    EXPECT_NE(eighth, base_->parameters.end()) << "the 8th is a base parameter too";
    EXPECT_EQ(file[7].leading, model::gravityParameterIndex("mx32"));
}

} // namespace
