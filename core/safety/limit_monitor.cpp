#include "core/safety/limit_monitor.hpp"

#include "core/model/inverse_kinematics.hpp"
#include "core/model/joint_limits.hpp"
#include "core/model/singularity.hpp"

#include <algorithm>
#include <cmath>

namespace genu::safety {

namespace {

LimitViolation violated(LimitViolation v, SafetyFault fault) noexcept
{
    v.fault = fault;
    return v;
}

} // namespace

LimitMonitor::LimitMonitor(const model::Geometry& geometry, const model::Limits& limits,
    const LimitMonitorSettings& settings)
    : geometry_(geometry), limits_(limits), settings_(settings)
{
}

LimitViolation LimitMonitor::check(
    const MeasuredState& m, const ActuatorVector& trackingError) const noexcept
{
    LimitViolation v;
    if (!m.poseValid || !m.q.allFinite() || !m.qDot.allFinite() || !m.pose.allFinite()) {
        return violated(v, SafetyFault::PoseLost);
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Interval& stroke = limits_.strokes[static_cast<std::size_t>(i)];
        const double q = m.q(i);
        if (q < stroke.min || q > stroke.max) {
            v.index = i;
            v.value = q;
            v.limit = q < stroke.min ? stroke.min : stroke.max;
            return violated(v, SafetyFault::Stroke);
        }
        if (q < stroke.min + settings_.strokeWarningMargin ||
            q > stroke.max - settings_.strokeWarningMargin) {
            v.warning = true;
        }
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const double speedMax = limits_.speedMax[static_cast<std::size_t>(i)];
        if (std::abs(m.qDot(i)) > speedMax) {
            v.index = i;
            v.value = std::abs(m.qDot(i));
            v.limit = speedMax;
            return violated(v, SafetyFault::ActuatorSpeed);
        }
    }
    const ActuatorVector& error = trackingError;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        if (std::abs(error(i)) > settings_.trackingErrorMax) {
            v.index = i;
            v.value = std::abs(error(i));
            v.limit = settings_.trackingErrorMax;
            return violated(v, SafetyFault::TrackingError);
        }
    }
    const model::LimitCheck joints =
        model::checkLimits(limits_, model::inverseKinematics(geometry_, m.pose));
    for (int i = 0; i < 3; ++i) {
        if ((joints.violations & (model::kCone1 << i)) != 0) {
            v.index = i;
            v.value = joints.coneAngles[static_cast<std::size_t>(i)];
            v.limit = limits_.sphericalConeMax;
            return violated(v, SafetyFault::SphericalCone);
        }
    }
    if ((joints.violations & model::kCentralUJoint) != 0) {
        v.value = joints.centralUJointAngle;
        v.limit = limits_.centralUJointMax;
        return violated(v, SafetyFault::CentralUJoint);
    }
    const model::SingularityIndices singularity =
        model::singularityIndices(geometry_, limits_, m.pose);
    const double determinant = std::abs(singularity.determinant);
    if (!(determinant >= limits_.determinantMin)) {
        v.value = determinant;
        v.limit = limits_.determinantMin;
        return violated(v, SafetyFault::Singularity);
    }
    if (!(singularity.otsAngleSmallest >= limits_.otsAngleMin)) {
        const auto smallest =
            std::min_element(singularity.otsAngles.begin(), singularity.otsAngles.end());
        v.index = static_cast<int>(smallest - singularity.otsAngles.begin());
        v.value = singularity.otsAngleSmallest;
        v.limit = limits_.otsAngleMin;
        return violated(v, SafetyFault::Singularity);
    }
    const double factor = settings_.singularityWarningFactor;
    if (determinant < factor * limits_.determinantMin ||
        singularity.otsAngleSmallest < factor * limits_.otsAngleMin) {
        v.warning = true;
    }
    return v;
}

bool LimitMonitor::poseWithinLimits(const MeasuredState& m) const noexcept
{
    if (!m.poseValid || !m.q.allFinite() || !m.pose.allFinite()) {
        return false;
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Interval& stroke = limits_.strokes[static_cast<std::size_t>(i)];
        if (m.q(i) < stroke.min || m.q(i) > stroke.max) {
            return false;
        }
    }
    if (model::checkLimits(limits_, model::inverseKinematics(geometry_, m.pose)).violations != 0) {
        return false;
    }
    const model::SingularityIndices singularity =
        model::singularityIndices(geometry_, limits_, m.pose);
    return std::abs(singularity.determinant) >= limits_.determinantMin &&
        singularity.otsAngleSmallest >= limits_.otsAngleMin;
}

} // namespace genu::safety
