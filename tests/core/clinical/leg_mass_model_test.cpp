#include "core/clinical/leg_mass_model.hpp"

#include "core/control/reduced_model.hpp"
#include "core/model/robot_description_loader.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace genu;

// The description with `mass` kg rigidly added to the platform at c (in M): the independent way,
// through the platform body's inertial data and the reduced model built from it.
model::RobotDescription withMassOnPlatform(
    model::RobotDescription d, double mass, const Eigen::Vector3d& c)
{
    model::InertialBody& platform = d.bodies[static_cast<std::size_t>(model::Body::Platform)];
    const double total = platform.mass + mass;
    platform.centreOfMass = (platform.mass * platform.centreOfMass + mass * c) / total;
    platform.mass = total;
    return d;
}

double phi1(const model::RobotDescription& d)
{
    return control::ReducedModel::fromDescription(d, 1).relevantValues()[0];
}

TEST(LegMassScale, MatchesThePhi1OfTheReducedModelWithAndWithoutTheLeg)
{
    const model::RobotDescription cf1 = model::defaultRobotDescription();
    const clinical::LegModel leg;
    const clinical::LegMassScale scale = clinical::legMassScale(cf1, leg);
    EXPECT_NEAR(scale.offset, phi1(cf1), 1e-12);
    for (double mass : {1.0, 4.3, 12.0}) {
        const double loaded = phi1(withMassOnPlatform(cf1, mass, leg.centreOfMass));
        EXPECT_NEAR(scale.offset + scale.perKg * mass, loaded, 1e-9) << mass;
        EXPECT_NEAR(scale.kilograms(loaded), mass, 1e-9) << mass;
    }
}

TEST(LegMassScale, AFirstMomentParameterScalesWithWhereTheLegSits)
{
    // A first moment of the platform as Phi_1: a kilogram at x = 0.12 m in M adds 0.12 kg m.
    model::RobotDescription d = model::defaultRobotDescription();
    const int platformMx = 4 * static_cast<int>(model::Body::Platform) + 1;
    model::RelevantParameter mx;
    mx.name = "mx_m";
    mx.leading = platformMx;
    mx.terms = {{platformMx, 1.0}};
    d.relevantParameters.insert(d.relevantParameters.begin(), mx);
    d.relevantParameters.pop_back();
    clinical::LegModel leg;
    leg.centreOfMass = Eigen::Vector3d(0.12, 0.0, 0.10);
    const clinical::LegMassScale scale = clinical::legMassScale(d, leg);
    const double loaded = phi1(withMassOnPlatform(d, 5.0, leg.centreOfMass));
    EXPECT_NEAR(scale.perKg, 0.12, 1e-15);
    EXPECT_NEAR(scale.kilograms(loaded), 5.0, 1e-9);
    EXPECT_NEAR(scale.kilogramsSigma(0.012), 0.012 / std::abs(scale.perKg), 1e-15);
    // At x = 0 in M the parameter does not see the leg: no scale can be given.
    leg.centreOfMass = Eigen::Vector3d(0.0, 0.0, 0.10);
    EXPECT_THROW(clinical::legMassScale(d, leg), std::invalid_argument);
}

TEST(LegMassScale, AnIdentifiedPhi1IsTheOffsetAndTheTermsGiveTheSlope)
{
    model::RobotDescription d = model::defaultRobotDescription();
    d.relevantParameters.front().hasIdentifiedValue = true;
    d.relevantParameters.front().identifiedValue = 17.5;
    const clinical::LegMassScale scale = clinical::legMassScale(d);
    EXPECT_EQ(scale.offset, 17.5);
    EXPECT_NEAR(scale.perKg, clinical::legMassScale(model::defaultRobotDescription()).perKg, 1e-15);
    d.relevantParameters.clear();
    EXPECT_THROW(clinical::legMassScale(d), std::invalid_argument);
}

TEST(LegModel, ExpectedMassIsTheShankAndFootShareAndTheBodyRestsAtTheLegsCentre)
{
    const clinical::LegModel leg;
    EXPECT_NEAR(clinical::expectedLegMass(leg, 70.0), 0.061 * 70.0, 1e-12);
    EXPECT_THROW(clinical::expectedLegMass(leg, 0.0), std::invalid_argument);
    const model::InertialBody body = clinical::legBody(leg, 4.0);
    EXPECT_EQ(body.mass, 4.0);
    EXPECT_EQ(body.centreOfMass, leg.centreOfMass);
    EXPECT_GT(body.inertia.determinant(), 0.0);
}

} // namespace
