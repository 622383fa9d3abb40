#pragma once

// Forward kinematics of the 3UPS+RPU robot by Newton-Raphson (robot-model.md, "Kinematics"):
// the pose X = (x_m, z_m, theta, psi) whose closed-form inverse kinematics gives the actuated
// coordinates q_ind = (q13, q23, q33, q42).

#include "core/model/coordinates.hpp"
#include "core/model/robot_description.hpp"

namespace genu::model {

enum class ForwardKinematicsStatus {
    Converged, // the step reached round-off and the residual is below kForwardKinematicsResidualMax
    NotConverged,       // no round-off convergence within kForwardKinematicsMaxIterations
    SingularJacobian,   // the Newton matrix became singular (at or next to a Type II singularity)
    NonFinite,          // NaN or infinity in the input or during the iteration
    AssemblyModeChanged // a root was found across a Type II singularity (sign of det J differs from
                        // the warm start's): another assembly mode, not the robot's pose
};

// What a status means, in a few words (for messages).
const char* statusText(ForwardKinematicsStatus status) noexcept;

inline constexpr int kForwardKinematicsMaxIterations = 30;
// A converged solution must reproduce q_ind to this (m); round-off gives about 1e-16.
inline constexpr double kForwardKinematicsResidualMax = 1e-10;

struct ForwardKinematicsResult {
    Pose pose; // the solution when converged; NaN otherwise, never a silent guess
    bool converged;
    int iterations;  // Newton steps taken
    double residual; // max_i |q_i(pose) - q_i| (m) at the last iterate
    ForwardKinematicsStatus status;
};

// Newton-Raphson on f_i(X) = |l_i(X)|^2 - q_i3^2 (i = 1..3), f_4 = (x_m - d4)^2 + z_m^2 - q42^2
// with the analytic Jacobian, from warmStart (the previous sample, so that the assembly mode is
// kept). Iterates until the step stops shrinking at round-off, at most
// kForwardKinematicsMaxIterations. At a singular pose the root is double, Newton converges only
// linearly and the result is NotConverged (or SingularJacobian); a jump to the mirror solution is
// AssemblyModeChanged. Thread: real-time (no alloc, no lock, no throw).
ForwardKinematicsResult forwardKinematics(
    const Geometry& g, const ActuatorVector& q, const Pose& warmStart) noexcept;

} // namespace genu::model
