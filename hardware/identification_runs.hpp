#pragma once

// The data-taking side of the offline identification (algorithms.md "Offline identification";
// the paper's sections 2.5-2.6) on the digital twin: generated protocols (constant-speed friction
// runs per actuator, the TRR trajectories, static holds) as actuator references, run headless by
// the worker on a virtual clock with a reference tracker (PD around the believed gravity and
// friction), recorded as the real robot would record them: measured q from the encoders, commanded
// tau. The fits live in core/identification; this layer only moves the twin and records.

#include "core/identification/friction_identification.hpp"
#include "core/identification/identification_data.hpp"
#include "core/model/robot_description.hpp"
#include "hardware/sim_robot.hpp"

#include <cstdint>
#include <vector>

namespace genu::hardware {

// An actuator reference, one entry per control tick.
struct ReferencePath {
    double period = 0.01;                     // s
    std::vector<model::ActuatorVector> q;     // q_ref (m)
    std::vector<model::ActuatorVector> qDot;  // q_ref_dot (m/s)
    std::vector<model::ActuatorVector> qDDot; // q_ref_ddot (m/s^2)
    std::vector<model::Pose> pose;            // the pose of q_ref (for the gravity feed-forward)
    std::vector<std::uint32_t> flags;         // telemetry::kFlagHold where the reference rests
    std::vector<int> segment;                 // friction segment index, -1 elsewhere
};

// A pose sequence (one pose per period, e.g. a TRR trajectory) as a reference: q by inverse
// kinematics, q_dot and q_ddot by central differences, a hold of settleSeconds at the first pose
// (the twin starts there at rest) and one at the last. Throws std::invalid_argument on an empty
// sequence or a non-positive period.
ReferencePath poseReference(const model::Geometry& geometry, const std::vector<model::Pose>& poses,
    double period, double settleSeconds = 1.0);

// Static holds: from one pose to the next at transferSpeed (m/s of P; angles at 0.2 rad/s) with a
// raised-cosine profile, then holdSeconds at rest, flagged kFlagHold.
ReferencePath holdReference(const model::Geometry& geometry, const std::vector<model::Pose>& poses,
    double period, double transferSpeed, double holdSeconds);

struct FrictionProtocolOptions {
    // Where the runs start from: on CF1, theta = 10 deg keeps the OTS angle of limb 3 and the
    // central limb above 2 deg while any one actuator moves +/- 15 mm (at theta = 0 it is 3.5 deg
    // at rest).
    model::Pose centre{0.0, 0.70, 0.17453292519943295, 0.0};
    std::vector<double> speeds{0.005, 0.01, 0.02, 0.03}; // m/s, each run both ways
    double amplitude = 0.015;    // m: each actuator moves centre +/- amplitude, the others hold
    double acceleration = 0.2;   // m/s^2 at the start and end of every run
    double holdSeconds = 0.5;    // rest between runs
    double settleSeconds = 0.45; // after reaching speed, before the segment's samples count
};

struct FrictionProtocol {
    ReferencePath path;
    std::vector<identification::FrictionSegment> segments;
};

// The generated friction protocol around options.centre: for each actuator and speed, a run from
// q_i - amplitude to q_i + amplitude and back at constant speed, the others at their centre
// lengths. Throws std::invalid_argument on bad options or when a run leaves the strokes or the
// forward kinematics fail along it.
FrictionProtocol frictionProtocol(const model::RobotDescription& description,
    const FrictionProtocolOptions& options = {}, double period = 0.01);

struct TrackingGains {
    model::ActuatorVector kp = model::ActuatorVector::Zero(); // N/m
    model::ActuatorVector kd = model::ActuatorVector::Zero(); // N s/m
    // A tracking error above this (m) on any actuator means the twin lost the path (next to a
    // singularity it may even change assembly mode): that sample and every later one of the run are
    // flagged kFlagFault, as the safety supervisor's tracking trip would end the exercise.
    double trackingErrorMax = 0.01;
};

// The lab's PD+G stiffnesses (robot-model.md "Gains": about five times the paper's, so that the
// tracking error next to CF1's singularity stays small) with at least critical damping of each
// actuator's inertia (its reflected rotor and screw inertia plus the moving mass): an underdamped
// 500 kg central drive rings, and that ringing, coupled through the platform, is an inertial force
// the friction fit would read as friction.
TrackingGains identificationGains(const model::RobotDescription& believed);

// Runs the reference on a twin built from settings (its initialPose is replaced by the reference's
// first pose) with tau = G_believed(X_ref) + F_f,believed(q_ref_dot) (smooth law) + m_r q_ref_ddot
// + Kp (q_ref - q)
// + Kd (q_ref_dot - q_dot), m_r the drives' reflected inertias (the bulk of the inertia on CF1: 500
// kg of the central drive against 14 kg of moving mass), q_dot by filtered backward differences of
// the measured q. Returns every tick as the recorder gets it. Throws RobotIoError when the twin
// cannot be brought up or faults during the run.
identification::RecordedRun runOnTwin(const SimRobotSettings& settings,
    const model::RobotDescription& believed, const ReferencePath& path, const TrackingGains& gains);

} // namespace genu::hardware
