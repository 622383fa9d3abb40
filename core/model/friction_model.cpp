#include "core/model/friction_model.hpp"

#include <cmath>

namespace genu::model {

namespace {

double coulombShape(double velocity, double smoothingVelocity, FrictionLaw law) noexcept
{
    switch (law) {
    case FrictionLaw::Smooth:
        return std::tanh(velocity / smoothingVelocity);
    case FrictionLaw::Sign:
        return velocity > 0.0 ? 1.0 : (velocity < 0.0 ? -1.0 : 0.0);
    case FrictionLaw::None:
        break;
    }
    return 0.0;
}

} // namespace

FrictionRegressor frictionRegressor(const std::array<Friction, kActuatorCount>& friction,
    const ActuatorVector& qDot, FrictionLaw law) noexcept
{
    FrictionRegressor k = FrictionRegressor::Zero();
    if (law == FrictionLaw::None) {
        return k;
    }
    for (int i = 0; i < kActuatorCount; ++i) {
        const Friction& f = friction[static_cast<std::size_t>(i)];
        k(i, 2 * i) = coulombShape(qDot[i], f.smoothingVelocity, law);
        k(i, 2 * i + 1) = qDot[i];
    }
    return k;
}

ActuatorVector frictionForce(const std::array<Friction, kActuatorCount>& friction,
    const ActuatorVector& qDot, FrictionLaw law) noexcept
{
    ActuatorVector force = ActuatorVector::Zero();
    if (law == FrictionLaw::None) {
        return force;
    }
    for (int i = 0; i < kActuatorCount; ++i) {
        const Friction& f = friction[static_cast<std::size_t>(i)];
        force[i] =
            f.coulomb * coulombShape(qDot[i], f.smoothingVelocity, law) + f.viscous * qDot[i];
    }
    return force;
}

FrictionParameters frictionParameters(const std::array<Friction, kActuatorCount>& friction) noexcept
{
    FrictionParameters phi;
    for (int i = 0; i < kActuatorCount; ++i) {
        phi[2 * i] = friction[static_cast<std::size_t>(i)].coulomb;
        phi[2 * i + 1] = friction[static_cast<std::size_t>(i)].viscous;
    }
    return phi;
}

} // namespace genu::model
