#pragma once

// Full velocity and acceleration model of the 3UPS+RPU robot (robot-model.md, "Kinematics"; the
// paper's eq. 4-6). The 11 closure equations Phi(q) = 0 are, for the external limbs i = 1..3,
//   A_i + q_i3 u_i(q_i1, q_i2) - P - R(theta, psi) b_i = 0     (rows 3(i-1) .. 3(i-1)+2)
// and for the central limb
//   x_m - d4 + q42 sin q41 = 0,   z_m - q42 cos q41 = 0          (rows 9, 10).
// Differentiating once: DepJ q_s_dot + IndJ q_ind_dot = 0, so q_dot = R* q_ind_dot with
// R* = [-DepJ^-1 IndJ; I4]. Twice: q_ddot = R* q_ind_ddot + bias, bias = [-DepJ^-1 gamma; 0] with
// gamma = (d/dt Phi_q) q_dot, the velocity-product part of the closure's second derivative.

#include "core/model/coordinates.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

namespace genu::model {

inline constexpr int kClosureCount = 11;

using ClosureVector = Eigen::Matrix<double, kClosureCount, 1>;
// DepJ = dPhi/dq_s (11 x 11), columns in the order of q_s (Coordinate kQ11 .. kPsi).
using DependentJacobian = Eigen::Matrix<double, kClosureCount, kSecondaryCount>;
// IndJ = dPhi/dq_ind (11 x 4), columns q13, q23, q33, q42.
using IndependentJacobian = Eigen::Matrix<double, kClosureCount, kActuatorCount>;
// R* (15 x 4): rows in Coordinate order (q_s then q_ind), so its last four rows are I4.
using VelocityMap = Eigen::Matrix<double, kCoordinateCount, kActuatorCount>;

struct ClosureJacobians {
    DependentJacobian dependent;
    IndependentJacobian independent;
};

// Phi(q): zero when q satisfies the loop closure (m).
// Thread: real-time (no alloc, no lock, no throw).
ClosureVector closureResidual(const Geometry& g, const Coordinates& q) noexcept;

// DepJ and IndJ at q.
// Thread: real-time (no alloc, no lock, no throw).
ClosureJacobians closureJacobians(const Geometry& g, const Coordinates& q) noexcept;

// gamma(q, q_dot) = sum_jk d2Phi/(dq_j dq_k) q_dot_j q_dot_k (m/s^2).
// Thread: real-time (no alloc, no lock, no throw).
ClosureVector closureVelocityProducts(
    const Geometry& g, const Coordinates& q, const Coordinates& qDot) noexcept;

struct VelocityModel {
    VelocityMap map = VelocityMap::Zero();      // R*: q_dot = R* q_ind_dot
    Coordinates velocity = Coordinates::Zero(); // q_dot = R* q_ind_dot (m/s, rad/s)
    Coordinates bias = Coordinates::Zero();     // q_ddot when q_ind_ddot = 0 (m/s^2, rad/s^2)
    bool regular = false; // DepJ invertible (away from a passive-chain singularity)
};

// R*, q_dot and the acceleration bias at (q, q_ind_dot), from one factorisation of DepJ:
// all 15 accelerations are map * q_ind_ddot + bias.
// Thread: real-time (no alloc, no lock, no throw).
VelocityModel velocityModel(
    const Geometry& g, const Coordinates& q, const ActuatorVector& qIndDot) noexcept;

// R* alone.
// Thread: real-time (no alloc, no lock, no throw).
VelocityMap velocityMap(const Geometry& g, const Coordinates& q) noexcept;

} // namespace genu::model
