#pragma once

// Gravitational term of the dynamic model, linear in the 36 parameters of the paper's eq. 13:
// G(q) = K_G(q) Phi_G (eq. 12). The potential energy is
//   U(X) = g sum_b ( m_b o_b,z + R_b(2,:) . (m_b c_b) )   (J; zero at z = 0, gravity (0, 0, -g)),
// with o_b, R_b the link frame of body b (body_frames.hpp) and c_b its centre of mass in that
// frame, so U is linear in Phi_G and G = dU/dq_ind = J^-T dU/dX column by column (q_ind_dot = J
// X_dot). The derivatives are exact (forward-mode automatic differentiation, dual_number.hpp). With
// the frames of robot-model.md, the columns of m11, m21, m31, m41, my41 and mz42 are identically
// zero: those quantities never move vertically.

#include "core/model/coordinates.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

#include <array>

namespace genu::model {

// Magnitude of gravity (m/s^2); gravity points along -z of F.
inline constexpr double kGravity = 9.81;

// K_G: 4 x 36 (N per parameter unit: N/kg for masses, N/(kg m) for first moments).
using GravityRegressor = Eigen::Matrix<double, kActuatorCount, kGravityParameterCount>;
// Phi_G: the 36 parameters (kg, kg m), order of gravityParameterNames().
using GravityParameters = Eigen::Matrix<double, kGravityParameterCount, 1>;

// Phi_G of a set of bodies: (m, m cx, m cy, m cz) per body, COM in the link frame.
GravityParameters gravityParameters(const std::array<InertialBody, kBodyCount>& bodies) noexcept;

// dU/dX per parameter (4 x 36): the regressor in pose coordinates, G_X = K_X Phi_G.
// Thread: real-time (no alloc, no lock, no throw).
GravityRegressor poseGravityRegressor(const Geometry& g, const Pose& x) noexcept;

// K_G(q) = J^-T K_X at the pose x (the pose of the actuated coordinates q, e.g. from forward
// kinematics). Undefined (non-finite) at a Type II singularity, where J is singular.
// Thread: real-time (no alloc, no lock, no throw).
GravityRegressor gravityRegressor(const Geometry& g, const Pose& x) noexcept;

struct GravityTerms {
    GravityRegressor regressor; // K_G (4 x 36)
    ActuatorVector gravity;     // G = K_G Phi_G (N): the actuator forces that hold the robot still
};

// K_G and G together (one kinematic evaluation).
// Thread: real-time (no alloc, no lock, no throw).
GravityTerms gravityTerms(const Geometry& g, const GravityParameters& phi, const Pose& x) noexcept;

// G = K_G Phi_G (N).
// Thread: real-time (no alloc, no lock, no throw).
ActuatorVector gravityForces(
    const Geometry& g, const GravityParameters& phi, const Pose& x) noexcept;

// U(X) (J), zero at z = 0.
// Thread: real-time (no alloc, no lock, no throw).
double potentialEnergy(const Geometry& g, const GravityParameters& phi, const Pose& x) noexcept;

} // namespace genu::model
