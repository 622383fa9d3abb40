#pragma once

// Data stacking for the offline identification (algorithms.md "Offline identification", step 2; the
// paper's eq. 15-16): from any recorded run (the twin's, or a recorded session of the real robot),
// T = [tau_k - F_f,k] and W_G = [K_G(q_k)], four rows per kept sample, one per actuator. Inertial
// terms are neglected, as the paper does at its clinical speeds. Which rows enter:
//   - moving data: samples outside holds and faults (optionally unsaturated), every downsample-th
//     one, and of those the rows of the actuators that move at least minSpeed, so that the friction
//     sign is defined (a resting actuator's static friction is unknown);
//   - static data: the last sample of every hold, with friction zero (the twin's smooth friction
//     vanishes at rest; on a real robot a hold carries unknown static friction, so use moving
//     data).
// Velocities come from the measured q by a local least-squares slope, which averages the
// encoder quantization. Offline code: allocates and throws.

#include "core/model/coordinates.hpp"
#include "core/model/friction_model.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace genu::identification {

// One recorded control tick.
struct RecordedSample {
    double t = 0.0;                                            // s
    model::ActuatorVector q = model::ActuatorVector::Zero();   // measured q_ind (m)
    model::ActuatorVector tau = model::ActuatorVector::Zero(); // commanded forces (N)
    std::uint32_t flags = 0;                                   // telemetry::SampleFlag bits
    int segment = -1;                                          // protocol segment, -1 outside one
};

using RecordedRun = std::vector<RecordedSample>;

enum class StackingMode {
    Moving, // rows of moving actuators, friction subtracted
    Static  // the last sample of each hold, friction zero
};

struct StackingOptions {
    StackingMode mode = StackingMode::Moving;
    int downsample = 2;          // every n-th sample (Moving)
    double minSpeed = 0.003;     // m/s: rows of actuators slower than this are left out (Moving)
    int velocityHalfWindow = 10; // samples each side of the local slope
    bool excludeHolds = true;
    bool excludeFaults = true;
    bool excludeSaturated = true;
    // Samples the description's singularity thresholds call near-singular: K_G = J^-T K_X grows
    // without bound there, and so does any force error's weight in the fit.
    bool excludeSingular = true;
    model::FrictionLaw frictionLaw = model::FrictionLaw::Sign; // the law of F_f subtracted (Moving)
    // Subtract the drives' reflected inertia m_r q_ddot (drive data, not part of Phi_G; on CF1 the
    // central drive's 500 kg turns 2 mm/s^2 of the TRR profiles into 1 N, a bias of about 1 % of
    // the moving mass). q_ddot by a local quadratic fit over the same window as the velocity.
    bool subtractDriveInertia = true;
    // Samples where any actuator accelerates faster than this (m/s^2) are left out: the moving
    // links' own inertia is not in the model, and a path that starts or stops abruptly (the lab's
    // TRR files step from rest to 10 mm/s) makes the tracker's transient an inertial force of
    // hundreds of N.
    double maxAcceleration = 0.02;
};

struct StackedData {
    Eigen::MatrixXd w;           // W_G: rows x 36
    Eigen::VectorXd t;           // T (N)
    std::size_t samples = 0;     // samples of the run
    std::size_t samplesUsed = 0; // samples with at least one row kept
    std::size_t samplesWithoutPose =
        0; // left out: forward kinematics did not converge (next to a singularity)
    std::size_t samplesNearSingularity = 0; // left out: near-singular by the limits' thresholds
    std::size_t samplesAccelerating = 0;    // left out: above maxAcceleration
    std::vector<std::size_t> rowSample;     // sample index of each row
    std::vector<int> rowActuator;           // actuator of each row (0..3)
};

// q_dot of every sample (m/s): the least-squares slope of q over t in a window of halfWindow
// samples each side (shorter at the ends of the run). Throws std::invalid_argument when times do
// not increase.
std::vector<model::ActuatorVector> estimateVelocities(const RecordedRun& run, int halfWindow);

// q_ddot of every sample (m/s^2): twice the quadratic coefficient of a least-squares parabola in
// the same window (zero where the window has fewer than three samples).
std::vector<model::ActuatorVector> estimateAccelerations(const RecordedRun& run, int halfWindow);

// The pose of every sample by forward kinematics, each warm-started from the previous converged one
// (the first from warmStart). A sample where it does not converge (next to a Type II singularity,
// where K_G is ill-conditioned anyway) gets a NaN pose; the users leave it out.
std::vector<model::Pose> estimatePoses(
    const model::Geometry& geometry, const RecordedRun& run, const model::Pose& warmStart);

// Stacks T and W_G. friction: the F_f subtracted (identified, or the description's); drives: their
// reflected inertias (options.subtractDriveInertia). Throws
// std::invalid_argument on bad options or non-finite data (naming the sample, 1-based).
StackedData stackGravityData(const model::Geometry& geometry, const model::Limits& limits,
    const RecordedRun& run, const std::array<model::Friction, model::kActuatorCount>& friction,
    const std::array<model::Drive, model::kActuatorCount>& drives, const model::Pose& warmStart,
    const StackingOptions& options = {});

} // namespace genu::identification
