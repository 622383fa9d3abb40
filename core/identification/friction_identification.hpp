#pragma once

// Friction identification (algorithms.md "Offline identification", step 1; the paper's section 2.5,
// eq. 10): per actuator, constant-speed runs in both directions; with the inertial terms neglected
// at constant speed, F_f = tau - G(q), fitted by least squares as
//   F_f,i = Fc_i sign(q_dot_i) + Fv_i q_dot_i + b_i,
// where the offset b_i takes up the mean error of the gravity model G used (in a protocol that runs
// each stroke both ways at the same speeds, b_i is orthogonal to the other two terms, so it changes
// Fc and Fv not at all, only their standard errors). Offline code: allocates and throws.

#include "core/identification/identification_data.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/robot_description.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace genu::identification {

// One constant-speed segment of a friction protocol: which actuator moves, at what signed speed.
struct FrictionSegment {
    int actuator = 0;
    double speed = 0.0; // m/s, signed
};

struct FrictionFit {
    double coulomb = 0.0; // Fc (N)
    double viscous = 0.0; // Fv (N s/m)
    double offset = 0.0;  // b (N): mean gravity-model error over the runs
    double coulombStandardDeviation = 0.0;
    double viscousStandardDeviation = 0.0;
    double residualRms = 0.0; // N
    std::size_t samples = 0;
};

// The gravity model's error along a stroke: a polynomial of this degree in the actuator's length
// beside the offset b (fitFriction with positions).
inline constexpr int kPositionTerms = 3;

// Fits one actuator from paired velocities (m/s) and friction forces F_f = tau - G (N), and, when
// given, the actuator's lengths (m): then the gravity model's error is taken as b plus a cubic in
// the length instead of b alone. Needs samples in both directions and at least two speeds; throws
// std::invalid_argument otherwise or on non-finite values.
FrictionFit fitFriction(const std::vector<double>& velocities, const std::vector<double>& forces,
    const std::vector<double>& positions = {});

// The whole protocol: for every sample of the run inside a segment, actuator segment.actuator's
// velocity (estimated from the measured q, options.velocityHalfWindow) and F_f = tau - G(q) with G
// from phi (the gravity model believed, e.g. the CAD data) at the pose from forward kinematics.
// Returns one fit per actuator. Throws std::invalid_argument when an actuator has no usable
// segment.
std::array<FrictionFit, model::kActuatorCount> identifyFriction(const model::Geometry& geometry,
    const model::GravityParameters& phi, const RecordedRun& run,
    const std::vector<FrictionSegment>& segments, const model::Pose& warmStart,
    int velocityHalfWindow = 10);

} // namespace genu::identification
