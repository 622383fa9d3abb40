#pragma once

// Friction at the four prismatic actuators (the paper's eq. 7 and 10): Coulomb + viscous,
//   F_f,i = Fc_i sign(q_dot_i) + Fv_i q_dot_i          (identification, the paper's linear model),
//   F_f,i = Fc_i tanh(q_dot_i / v_eps_i) + Fv_i q_dot_i (simulation: smooth, so the integrator
//                                                        does not chatter at velocity reversals).

#include "core/model/coordinates.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

#include <array>

namespace genu::model {

enum class FrictionLaw {
    None,   // frictionless (energy checks, rigid-body-only models)
    Smooth, // tanh(q_dot / v_eps): the digital twin
    Sign    // sign(q_dot), sign(0) = 0: identification and controller feed-forward
};

// Number of friction parameters Phi_f: (Fc, Fv) per actuator.
inline constexpr int kFrictionParameterCount = 2 * kActuatorCount;
// K_f (4 x 8): F_f = K_f(q_dot) Phi_f with Phi_f = (Fc1, Fv1, Fc2, Fv2, Fc3, Fv3, Fc4, Fv4).
using FrictionRegressor = Eigen::Matrix<double, kActuatorCount, kFrictionParameterCount>;
using FrictionParameters = Eigen::Matrix<double, kFrictionParameterCount, 1>;

// F_f (N) at the actuator velocities qDot (m/s).
// Thread: real-time (no alloc, no lock, no throw).
ActuatorVector frictionForce(const std::array<Friction, kActuatorCount>& friction,
    const ActuatorVector& qDot, FrictionLaw law) noexcept;

// K_f(q_dot) for the law (None gives zeros). Smooth uses each actuator's v_eps from friction.
// Thread: real-time (no alloc, no lock, no throw).
FrictionRegressor frictionRegressor(const std::array<Friction, kActuatorCount>& friction,
    const ActuatorVector& qDot, FrictionLaw law) noexcept;

// Phi_f of a description's friction data, in the order of FrictionRegressor.
FrictionParameters frictionParameters(
    const std::array<Friction, kActuatorCount>& friction) noexcept;

} // namespace genu::model
