#pragma once

// Jacobian of the actuated coordinates with respect to the platform pose (robot-model.md,
// "Kinematics"; the paper's eq. 4): q_ind_dot = J(X) X_dot.

#include "core/model/coordinates.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

namespace genu::model {

// J = dq_ind/dX (4 x 4; rows q13, q23, q33, q42; columns x_m, z_m, theta, psi; m/m and m/rad).
// Row i = 1..3: [u_ix, u_iz, u_i . (y x R b_i), u_i . (n x R b_i)], u_i the unit limb vector;
// row 4: [(x_m - d4)/q42, z_m/q42, 0, 0]. The angular columns use the rates on the axes y and n,
// which are exactly theta_dot and psi_dot since w = theta_dot y + psi_dot n.
// Thread: real-time (no alloc, no lock, no throw).
Eigen::Matrix4d actuatorJacobian(const Geometry& g, const Pose& x) noexcept;

} // namespace genu::model
