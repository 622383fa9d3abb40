#pragma once

// Validation of a whole planned path before it runs (clinical.md: "Every protocol is validated
// before it can run, for this patient"; architecture.md, "Safety semantics"). The path is sampled
// densely and each sample is checked against the description's Limits: strokes, spherical-joint
// cones, the central U joint, the Type II singularity margins (|det J| and the smallest OTS angle,
// robot-model.md), the actuator speeds q_dot = J X_dot, and the expected actuator forces
// G(q) + F_f(q_dot) with the patient's leg (and any scheduled payload) as a load on the platform
// (G = K_G Phi_G, the paper's eq. 12, with the platform's mass and first moments increased) against
// the drive saturation. The result is ok or the first violation in time, with a readable reason.
// Offline: allocates.

#include "core/model/robot_description.hpp"
#include "core/trajectory/motion_profile.hpp"
#include "core/trajectory/protocols.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace genu::trajectory {

enum class ValidationCheck : std::uint8_t {
    None,
    NonFinite,
    Stroke,        // index: actuator 0..3
    SphericalCone, // index: external limb 0..2
    CentralUJoint,
    Determinant,   // |det J| below Limits::determinantMin
    OtsAngle,      // index: the OTS pair (model::kOtsPairs)
    ActuatorSpeed, // index: actuator
    ActuatorForce  // index: actuator
};

const char* validationCheckName(ValidationCheck check) noexcept;

struct ValidationOptions {
    double samplePeriod = 0.005; // s: twice the 100 Hz control rate
    double legMass = 0.0;        // kg, the patient's expected leg mass resting on the platform
    Eigen::Vector3d legCentreOfMass =
        Eigen::Vector3d(0.12, 0.0, 0.10); // m in M (proposed: above the boot's COM)
    bool includeFriction =
        true; // expected forces include the description's Coulomb + viscous friction
    // Share of each drive's saturation force the expected force may use: the rest is left to the
    // feedback that corrects tracking errors.
    double forceShare = 0.9;
};

struct ValidationResult {
    bool ok = true;
    ValidationCheck check = ValidationCheck::None;
    int index = -1;    // which actuator, limb or OTS pair; -1 when none applies
    double time = 0.0; // s
    Pose pose = Pose::Zero();
    int stage = 0;
    int repetition = 0;
    double value = 0.0; // SI (m, rad, m/s, N; |det J| without unit)
    double limit = 0.0;
    std::string
        reason; // e.g. "spherical-joint cone of limb 2: 39.12 deg > 38 deg at t = 12.345 s ..."
};

// payloads: loads added to the platform at scheduled times (a Scenario's), on top of the leg.
// Throws std::invalid_argument for a non-positive sample period or force share, a negative leg
// mass.
[[nodiscard]] ValidationResult validatePath(const model::RobotDescription& description,
    const Trajectory& trajectory, const ValidationOptions& options = {},
    const std::vector<PayloadChange>& payloads = {});

ValidationResult validateScenario(const model::RobotDescription& description,
    const Scenario& scenario, const ValidationOptions& options = {});

} // namespace genu::trajectory
