#pragma once

// Stroke and joint-angle limits of the 3UPS+RPU robot (robot-model.md, "Strokes" and "Type II
// singularity"): actuator strokes, the spherical-joint cones of the external limbs, the central U
// joint.

#include "core/model/coordinates.hpp"
#include "core/model/robot_description.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace genu::model {

// Bits of LimitCheck::violations.
enum LimitViolation : std::uint32_t {
    kStrokeQ13 = 1u << 0,
    kStrokeQ23 = 1u << 1,
    kStrokeQ33 = 1u << 2,
    kStrokeQ42 = 1u << 3,
    kCone1 = 1u << 4, // spherical joint of limb 1 beyond Limits::sphericalConeMax
    kCone2 = 1u << 5,
    kCone3 = 1u << 6,
    kCentralUJoint = 1u << 7, // |theta + q41| beyond Limits::centralUJointMax
    kNonFinite = 1u << 8      // the coordinates themselves are not finite
};

struct LimitCheck {
    std::uint32_t violations = 0;                      // OR of LimitViolation bits
    ActuatorVector actuators = ActuatorVector::Zero(); // q13, q23, q33, q42 (m) as checked
    std::array<double, 3> coneAngles{}; // rad, angle between limb axis u_i and platform normal n
    double centralUJointAngle = 0.0;    // rad, theta + q41

    bool withinLimits() const noexcept { return violations == 0; }
};

// q: all 15 coordinates (inverseKinematics()), which hold both the limb angles and the pose.
// Thread: real-time (no alloc, no lock, no throw).
LimitCheck checkLimits(const Limits& limits, const Coordinates& q) noexcept;

// One readable line per violation, e.g. "q23 stroke: 0.95 > 0.9274 m" (for the CLI and the GUI;
// allocates, not for the real-time path).
std::vector<std::string> describeViolations(const LimitCheck& check, const Limits& limits);

} // namespace genu::model
