#include "core/clinical/leg_mass_model.hpp"

#include "core/model/gravity_regressor.hpp"

#include <cmath>
#include <stdexcept>

namespace genu::clinical {

namespace {

constexpr int kPlatformOffset = 4 * static_cast<int>(model::Body::Platform);

double termSum(const model::RelevantParameter& p, const model::GravityParameters& phiG)
{
    double value = 0.0;
    for (const model::ParameterTerm& term : p.terms) {
        if (term.parameter < 0 || term.parameter >= model::kGravityParameterCount) {
            throw std::invalid_argument(
                "leg mass scale: relevant parameter '" + p.name + "' has a term outside 0..35");
        }
        value += term.coefficient * phiG[term.parameter];
    }
    return value;
}

} // namespace

double expectedLegMass(const LegModel& leg, double bodyMassKg)
{
    if (!(bodyMassKg > 0.0) || !std::isfinite(bodyMassKg)) {
        throw std::invalid_argument("leg mass: the body mass must be positive");
    }
    return leg.bodyMassFraction * bodyMassKg;
}

model::InertialBody legBody(const LegModel& leg, double legMassKg)
{
    model::InertialBody body;
    body.mass = legMassKg;
    body.centreOfMass = leg.centreOfMass;
    body.inertia =
        legMassKg * leg.radiusOfGyration * leg.radiusOfGyration * Eigen::Matrix3d::Identity();
    return body;
}

LegMassScale legMassScale(const model::RobotDescription& robot, const LegModel& leg)
{
    if (robot.relevantParameters.empty()) {
        throw std::invalid_argument(
            "leg mass scale: the robot description has no relevant parameters");
    }
    const model::RelevantParameter& first = robot.relevantParameters.front();
    const model::GravityParameters empty = model::gravityParameters(robot.bodies);
    model::GravityParameters loaded = empty;
    loaded(kPlatformOffset) += 1.0;
    for (Eigen::Index k = 0; k < 3; ++k) {
        loaded(kPlatformOffset + 1 + k) += leg.centreOfMass(k);
    }
    const double without = termSum(first, empty);
    LegMassScale scale;
    scale.perKg = termSum(first, loaded) - without;
    scale.offset = first.hasIdentifiedValue ? first.identifiedValue : without;
    if (!(std::abs(scale.perKg) > 1e-9) || !std::isfinite(scale.perKg + scale.offset)) {
        throw std::invalid_argument("leg mass scale: " + first.name +
            " does not change with a mass at the leg's centre of mass");
    }
    return scale;
}

} // namespace genu::clinical
