#pragma once

// The robot's limits against one tick's measured state (SupervisorSettings; robot-model.md
// "Limits"): the pose known, the strokes (warning close to their ends), the actuator speeds, the
// tracking error, the spherical-joint cones, the central U joint and the Type II singularity
// indices (warning when approaching them). The first violation found, as a value.
// Real-time: no allocation, no throw.

#include "core/model/robot_description.hpp"
#include "core/safety/measured_state.hpp"
#include "core/safety/safety_types.hpp"

namespace genu::safety {

struct LimitViolation {
    SafetyFault fault = SafetyFault::None;
    int index = -1;       // the actuator, limb or OTS pair (see SafetyFault); -1 when none
    double value = 0.0;   // what was measured
    double limit = 0.0;   // what it may be
    bool warning = false; // close to a stroke end or a singularity (whether or not a fault)
};

struct LimitMonitorSettings {
    double trackingErrorMax = 0.010;       // m
    double strokeWarningMargin = 0.005;    // m
    double singularityWarningFactor = 1.5; // times the determinant and OTS limits
};

class LimitMonitor {
public:
    LimitMonitor(const model::Geometry& geometry, const model::Limits& limits,
        const LimitMonitorSettings& settings);

    // The first limit the measured state violates, with trackingError the part of q - q_ref the
    // tracking-error limit holds (all of it, or a guided exercise's part along the path); fault
    // None when within all.
    [[nodiscard]] LimitViolation check(
        const MeasuredState& measured, const ActuatorVector& trackingError) const noexcept;
    // The measured pose within strokes, cones, the central U joint and the singularity margins
    // (before a resume moves it).
    bool poseWithinLimits(const MeasuredState& measured) const noexcept;

private:
    model::Geometry geometry_;
    model::Limits limits_;
    LimitMonitorSettings settings_;
};

} // namespace genu::safety
