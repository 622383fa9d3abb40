#pragma once

// Rigid-body dynamics of the 3UPS+RPU robot in the actuated coordinates (the paper's eq. 3-8):
//   M(q) q_ddot + C(q, q_dot) q_dot + G(q) + F_f(q_dot) = tau + tau_ext.
// The nine bodies' frames are functions of the platform pose X (body_frames.hpp), so the closed
// chain is handled by writing the Lagrangian in X and mapping with q_dot = J X_dot (J = dq_ind/dX;
// the projection R*^T of eq. 6 is, in these coordinates, J^-T):
//   M   = J^-T M_X J^-1 + diag(reflected rotor inertia),  M_X = sum_b m J_c^T J_c + J_w^T I_w J_w,
//   C q_dot = J^-T (b_X - M_X J^-1 J_dot X_dot),           b_X = sum_b J_c^T m a_c + J_w^T (I_w
//   alpha + w x I_w w),
// with a_c, alpha the bodies' accelerations at X_ddot = 0 (velocity products only), and G = J^-T
// dU/dX. Jacobians come from one Dual<4> pass, the velocity products from one Jet pass along X_dot:
// exact.
//
// The model is evaluated at a pose (with its rate). From measured q_ind, get X by forwardKinematics
// (warm start) and X_dot = J^-1 q_dot. The simulation state is (X, X_dot), which keeps the assembly
// mode and needs no forward kinematics inside the integrator.

#include "core/model/coordinates.hpp"
#include "core/model/friction_model.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

#include <array>

namespace genu::model {

// A wrench applied to the platform (a patient's leg, a hand, a spring): a force at a point and a
// free torque.
struct PlatformWrench {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, in F
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  // m, point of application in M (from P)
    Eigen::Vector3d torque = Eigen::Vector3d::Zero(); // N m, in F
};

// State of the simulated robot: the pose and its rate.
struct DynamicState {
    Pose pose = Pose::Zero();     // X = (x_m, z_m, theta, psi) (m, m, rad, rad)
    Pose poseRate = Pose::Zero(); // X_dot (m/s, m/s, rad/s, rad/s)
};

// Every term of the model at (X, X_dot), in actuated coordinates.
struct DynamicTerms {
    ActuatorVector q;                // q_ind (m)
    ActuatorVector qDot;             // q_ind_dot = J X_dot (m/s)
    Eigen::Matrix4d jacobian;        // J = dq_ind/dX
    ActuatorVector jacobianRateTerm; // J_dot X_dot (m/s^2): q_ddot = J X_ddot + J_dot X_dot
    Eigen::Matrix4d massMatrix;      // M (kg), reflected rotor inertia included
    ActuatorVector coriolis;         // C(q, q_dot) q_dot (N)
    ActuatorVector gravity;          // G (N)
};

struct ForwardDynamicsResult {
    ActuatorVector qDDot;  // q_ind_ddot (m/s^2)
    Pose poseAcceleration; // X_ddot = J^-1 (q_ddot - J_dot X_dot)
};

class DynamicModel {
public:
    // Model data of the description: geometry, the nine bodies, reflected inertia, friction.
    explicit DynamicModel(const RobotDescription& description);

    // A rigid payload fixed to the platform (COM and inertia in M, about its COM), replacing any
    // previous one: it enters M, C and G. The payload experiment changes it while running.
    // Thread: real-time (no alloc, no lock, no throw).
    void setPayload(const InertialBody& payload) noexcept;
    void clearPayload() noexcept;

    const Geometry& geometry() const noexcept { return geometry_; }
    // The bodies the model uses (the platform with its payload).
    const std::array<InertialBody, kBodyCount>& bodies() const noexcept { return bodies_; }
    // Phi_G of bodies() (the platform with its payload).
    const GravityParameters& gravityParameters() const noexcept { return gravityParameters_; }
    const std::array<Friction, kActuatorCount>& friction() const noexcept { return friction_; }
    const ActuatorVector& reflectedInertia() const noexcept { return reflectedInertia_; }

    // Thread: real-time (no alloc, no lock, no throw).
    DynamicTerms terms(const Pose& x, const Pose& xDot) const noexcept;
    // M(q) alone (one Dual pass).
    // Thread: real-time (no alloc, no lock, no throw).
    Eigen::Matrix4d massMatrix(const Pose& x) const noexcept;
    // G(q) alone.
    // Thread: real-time (no alloc, no lock, no throw).
    ActuatorVector gravity(const Pose& x) const noexcept;
    // F_f (N) at q_dot with the description's friction data.
    // Thread: real-time (no alloc, no lock, no throw).
    ActuatorVector frictionForces(const ActuatorVector& qDot, FrictionLaw law) const noexcept;
    // tau_ext = J^-T (J_point^T force + J_w^T torque): the actuator forces equivalent to the
    // wrench. Thread: real-time (no alloc, no lock, no throw).
    ActuatorVector externalForces(const Pose& x, const PlatformWrench& wrench) const noexcept;

    // Kinetic energy 0.5 q_dot^T M q_dot (J), rotors included; potential energy U (J, zero at z =
    // 0). Thread: real-time (no alloc, no lock, no throw).
    double kineticEnergy(const Pose& x, const Pose& xDot) const noexcept;
    double potentialEnergy(const Pose& x) const noexcept;

    // q_ddot = M^-1 (tau - C q_dot - G - F_f + tau_ext) at the state, and the matching X_ddot
    // (solved in pose space, the same equation multiplied by J^T, so that no J^-1 is formed).
    // Thread: real-time (no alloc, no lock, no throw).
    ForwardDynamicsResult forwardDynamics(const DynamicState& state, const ActuatorVector& tau,
        const PlatformWrench& wrench, FrictionLaw law) const noexcept;

    // One classical Runge-Kutta (4th order) step of dt (s) in (X, X_dot), with tau and the wrench
    // held over the step (zero-order hold, as a drive holds its command between control ticks).
    // Thread: real-time (no alloc, no lock, no throw).
    DynamicState rungeKuttaStep(const DynamicState& state, const ActuatorVector& tau,
        const PlatformWrench& wrench, FrictionLaw law, double dt) const noexcept;

private:
    void updateBodies() noexcept;

    Geometry geometry_;
    InertialBody platformWithoutPayload_;
    std::array<InertialBody, kBodyCount> bodies_;
    GravityParameters gravityParameters_;
    std::array<Friction, kActuatorCount> friction_;
    ActuatorVector reflectedInertia_; // kg, rotor + screw inertia seen at each actuator
    // Bodies sharing an angular velocity (a limb's cylinder and rod; the central cylinder and rod)
    // enter the angular terms once: the group's inertia in its source body's frame, at the source's
    // index (zero elsewhere); K_b = R_source^T R_b, constant, maps body b's frame into it.
    std::array<Eigen::Matrix3d, kBodyCount> frameOffset_;
    std::array<Eigen::Matrix3d, kBodyCount> sourceInertia_;
};

} // namespace genu::model
