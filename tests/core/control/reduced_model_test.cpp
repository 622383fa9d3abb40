#include "core/control/reduced_model.hpp"
#include "core/model/robot_description_loader.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace genu::control {
namespace {

FullGravityParameters samplePhi()
{
    FullGravityParameters phi;
    for (int i = 0; i < 36; ++i) {
        phi[i] = 0.5 + 0.01 * i;
    }
    return phi;
}

FullGravityRegressor sampleRegressor()
{
    FullGravityRegressor k;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 36; ++c) {
            k(r, c) = std::sin(1.0 + r + 7.0 * c);
        }
    }
    return k;
}

std::vector<model::RelevantParameter> relevantSet()
{
    std::vector<model::RelevantParameter> set;
    const int leading[8] = {32, 30, 22, 14, 13, 21, 31, 4};
    for (int j = 0; j < 8; ++j) {
        model::RelevantParameter p;
        p.name = "p" + std::to_string(j);
        p.leading = leading[j];
        p.terms = {{leading[j], 1.0}, {(leading[j] + 5) % 36, -0.3}};
        set.push_back(p);
    }
    return set;
}

TEST(ReducedModel, ValuesComeFromTheTermsUnlessIdentified)
{
    std::vector<model::RelevantParameter> set = relevantSet();
    set[2].hasIdentifiedValue = true;
    set[2].identifiedValue = 42.0;
    const FullGravityParameters phi = samplePhi();
    const ReducedModel m(set, phi, 1);
    ASSERT_EQ(m.relevantCount(), 8);
    EXPECT_DOUBLE_EQ(m.relevantValues()[0], phi[32] - 0.3 * phi[1]);
    EXPECT_DOUBLE_EQ(m.relevantValues()[1], phi[30] - 0.3 * phi[35]);
    EXPECT_EQ(m.relevantValues()[2], 42.0);
    EXPECT_EQ(m.names()[3], "p3");
    EXPECT_EQ(m.leadingParameters()[7], 4);
}

TEST(ReducedModel, RegressorColumnsAreTheLeadingColumnsOfTheGravityRegressor)
{
    const ReducedModel m(relevantSet(), samplePhi(), 3);
    const FullGravityRegressor kG = sampleRegressor();
    RelevantRegressor kRel;
    m.relevantRegressor(kG, kRel);
    ASSERT_EQ(kRel.cols(), 8);
    for (int j = 0; j < 8; ++j) {
        EXPECT_EQ(kRel.col(j), kG.col(m.leadingParameters()[static_cast<std::size_t>(j)]));
    }
}

TEST(ReducedModel, SplitAddsUpToTheRelevantGravityForEveryEstimatedCount)
{
    const ReducedModel base(relevantSet(), samplePhi(), 1);
    const FullGravityRegressor kG = sampleRegressor();
    RelevantRegressor kRel;
    base.relevantRegressor(kG, kRel);
    const Eigen::Vector4d total = kRel * base.relevantValues();
    for (int ep = 1; ep <= 8; ++ep) {
        const ReducedModel m = base.withEstimatedCount(ep);
        EstimatedRegressor kE;
        Eigen::Vector4d gNE;
        m.split(kG, kE, gNE);
        ASSERT_EQ(kE.cols(), ep);
        EXPECT_EQ(kE, kRel.leftCols(ep));
        EXPECT_EQ(m.initialEstimate(), base.relevantValues().head(ep));
        EXPECT_EQ(m.fixedValues().size(), 8 - ep);
        EXPECT_LT((kE * m.initialEstimate() + gNE - total).cwiseAbs().maxCoeff(), 1e-12)
            << "EP = " << ep;
    }
}

TEST(ReducedModel, BuiltFromTheDefaultDescriptionUsesItsInertialData)
{
    model::RobotDescription robot = model::defaultRobotDescription();
    ASSERT_FALSE(robot.relevantParameters.empty());
    for (auto& p : robot.relevantParameters) {
        p.hasIdentifiedValue = false;
    }
    const ReducedModel m = ReducedModel::fromDescription(robot, 1);
    const FullGravityParameters phi = model::gravityParameters(robot.bodies);
    ASSERT_EQ(m.relevantCount(), static_cast<int>(robot.relevantParameters.size()));
    for (int j = 0; j < m.relevantCount(); ++j) {
        double expected = 0.0;
        for (const auto& t : robot.relevantParameters[static_cast<std::size_t>(j)].terms) {
            expected += t.coefficient * phi[t.parameter];
        }
        EXPECT_DOUBLE_EQ(m.relevantValues()[j], expected) << m.names()[static_cast<std::size_t>(j)];
    }
}

// The leg model's robot part is the whole inertial-data gravity with each identified relevant value
// replacing its inertial-data value: the gravity it leaves over the leg's columns moves by exactly
// the identified change (a leg model that ignored the identification would put the robot's own
// mismatch into the leg's mass).
TEST(ReducedModel, LegModelTakesTheIdentifiedRelevantValues)
{
    const model::RobotDescription cad = model::defaultRobotDescription();
    model::RobotDescription identified = cad;
    for (auto& p : identified.relevantParameters) {
        p.hasIdentifiedValue = false;
    }
    model::RobotDescription inertial = identified;
    identified.relevantParameters[0].hasIdentifiedValue = true;
    identified.relevantParameters[0].identifiedValue =
        ReducedModel::fromDescription(inertial, 1).relevantValues()[0] + 1.5;
    const LegLoad prior{4.0, Eigen::Vector3d(0.1, 0.0, 0.05)};
    const ReducedModel a = ReducedModel::forLeg(inertial, LegParameterSet::massOnly(), prior);
    const ReducedModel b = ReducedModel::forLeg(identified, LegParameterSet::massOnly(), prior);
    const FullGravityRegressor kG = sampleRegressor();
    EstimatedRegressor kEa, kEb;
    Eigen::Vector4d gA, gB;
    a.split(kG, kEa, gA);
    b.split(kG, kEb, gB);
    EXPECT_EQ(kEa, kEb);
    const int leading = identified.relevantParameters[0].leading;
    EXPECT_LT((gB - gA - 1.5 * kG.col(leading)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ReducedModel, RejectsInvalidSets)
{
    const FullGravityParameters phi = samplePhi();
    EXPECT_THROW(ReducedModel({}, phi, 1), std::invalid_argument);
    std::vector<model::RelevantParameter> nine = relevantSet();
    nine.push_back(nine.front());
    EXPECT_THROW(ReducedModel(nine, phi, 1), std::invalid_argument);
    EXPECT_THROW(ReducedModel(relevantSet(), phi, 0), std::invalid_argument);
    EXPECT_THROW(ReducedModel(relevantSet(), phi, 9), std::invalid_argument);
    std::vector<model::RelevantParameter> badLeading = relevantSet();
    badLeading[1].leading = 36;
    EXPECT_THROW(ReducedModel(badLeading, phi, 1), std::invalid_argument);
    std::vector<model::RelevantParameter> badTerm = relevantSet();
    badTerm[1].terms.push_back({-1, 1.0});
    EXPECT_THROW(ReducedModel(badTerm, phi, 1), std::invalid_argument);
    const ReducedModel m(relevantSet(), phi, 2);
    EXPECT_THROW((void)m.withEstimatedCount(9), std::invalid_argument);
}

} // namespace
} // namespace genu::control
