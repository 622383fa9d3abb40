#pragma once

// The patient's effort without a force sensor (issue 15, docs/active-exercises.md): what the force
// the drives applied does not explain once the robot's gravity, the leg's (the estimate in use,
// learned while the patient was relaxed), the identified friction and the force that accelerates
// the robot along its reference are taken out,
//   f = K_E theta + G_NE + F_f(q_dot) + f_inertial - tau_applied        at the actuators (N)
//   Q = J^T f                                                          on the platform, J = dq/dX
// (Q: N along x and z, N m about theta and psi: the generalized force of the patient's wrench), and
// along the path, the force at the platform's centre in the direction it moves,
//   F_path = Q . X_dot / |(x_dot, z_dot)|       (the patient's power over the centre's speed; > 0
//                                                helps the motion, < 0 resists it).
// Its uncertainty, per actuator, from the friction model's (the identified standard deviations),
// the estimate's (K_E sigma_theta, parameters taken as independent) and, where the actuator is in
// the friction zone (slower than ControlSettings::frictionZoneSpeed, where the friction may be any
// value within +/- Fc), Fc / sqrt(3):
//   var f_i = sFc_i^2 + (sFv_i q_dot_i)^2 + sum_j (K_E,ij sigma_j)^2 [+ Fc_i^2 / 3]
// propagated through J (the actuators' errors taken as independent).

#include "core/control/controller.hpp"

namespace genu::control {

struct PatientEffort {
    Eigen::Vector4d actuators = Eigen::Vector4d::Zero(); // f (N)
    Eigen::Vector4d actuatorsSigma = Eigen::Vector4d::Zero();
    Eigen::Vector4d platform = Eigen::Vector4d::Zero(); // Q (N, N, N m, N m)
    Eigen::Vector4d platformSigma = Eigen::Vector4d::Zero();
    // Along the path: only while the platform's centre moves (faster than kAlongPathMinimumSpeed).
    bool alongPathValid = false;
    double alongPath = 0.0;      // N
    double alongPathSigma = 0.0; // N
};

// m/s: below it the centre barely moves and the force along the path is not defined.
inline constexpr double kAlongPathMinimumSpeed = 0.002;

// The estimator's view of one tick (the regressor split at the measured pose) and what the loop
// knows beside it: the applied force, the measured velocity, the inertial force of the reference,
// J = dq/dX at the measured pose and the reference's pose rate X_dot.
struct PatientEffortInput {
    EstimatedRegressor K_E = EstimatedRegressor::Zero(4, 1);
    Eigen::Vector4d G_NE = Eigen::Vector4d::Zero();
    ParameterVector theta = ParameterVector::Zero(1);
    ParameterVector thetaSigma = ParameterVector::Zero(1);
    Eigen::Vector4d tauApplied = Eigen::Vector4d::Zero();
    Eigen::Vector4d qDot = Eigen::Vector4d::Zero();
    Eigen::Vector4d inertialForce = Eigen::Vector4d::Zero();
    Eigen::Matrix4d jacobian = Eigen::Matrix4d::Identity();
    Eigen::Vector4d poseRate = Eigen::Vector4d::Zero();
};

// The actuators' share of the centre's motion along the path, J X_dot / |(x_dot, z_dot)| (m of
// length per m of path): F_path = f . share for forces f at the actuators. False (share zero)
// while the centre moves slower than kAlongPathMinimumSpeed.
// Thread: real-time (no alloc, no lock, no throw).
bool pathShare(const Eigen::Matrix4d& jacobian, const Eigen::Vector4d& poseRate,
    Eigen::Vector4d& share) noexcept;

// Thread: real-time (no alloc, no lock, no throw).
void estimatePatientEffort(
    const ControlSettings& settings, const PatientEffortInput& in, PatientEffort& out) noexcept;

} // namespace genu::control
