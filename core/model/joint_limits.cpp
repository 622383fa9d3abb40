#include "core/model/joint_limits.hpp"

#include "core/model/inverse_kinematics.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace genu::model {

namespace {

constexpr std::array<const char*, kActuatorCount> kActuatorNames{"q13", "q23", "q33", "q42"};

double degrees(double radians) { return radians * 180.0 / M_PI; }

// Metres to the micrometre, the resolution of the strokes and the lab's files.
std::string number(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

std::string shortNumber(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", v);
    return text;
}

} // namespace

LimitCheck checkLimits(const Limits& limits, const Coordinates& q) noexcept
{
    LimitCheck check;
    if (!q.allFinite()) {
        check.violations = kNonFinite;
        return check;
    }
    check.actuators = q.tail<kActuatorCount>();
    for (int i = 0; i < kActuatorCount; ++i) {
        const Interval& stroke = limits.strokes[static_cast<std::size_t>(i)];
        const double v = check.actuators[i];
        if (!(v >= stroke.min && v <= stroke.max)) {
            check.violations |= kStrokeQ13 << i;
        }
    }
    const std::array<double, 9> r = platformRotation(q[kTheta], q[kPsi]);
    const Eigen::Vector3d n(r[2], r[5], r[8]);
    for (int i = 0; i < 3; ++i) {
        const double q1 = q[2 * i], q2 = q[2 * i + 1];
        // Limb unit vector u_i from the base U-joint angles (robot-model.md, "Joints").
        const Eigen::Vector3d u(
            std::cos(q1) * std::sin(q2), -std::cos(q2), std::sin(q1) * std::sin(q2));
        const double angle = std::atan2(u.cross(n).norm(), u.dot(n));
        check.coneAngles[static_cast<std::size_t>(i)] = angle;
        if (!(angle <= limits.sphericalConeMax)) {
            check.violations |= kCone1 << i;
        }
    }
    check.centralUJointAngle = q[kTheta] + q[kQ41];
    if (!(std::abs(check.centralUJointAngle) <= limits.centralUJointMax)) {
        check.violations |= kCentralUJoint;
    }
    return check;
}

std::vector<std::string> describeViolations(const LimitCheck& check, const Limits& limits)
{
    std::vector<std::string> lines;
    if ((check.violations & kNonFinite) != 0) {
        lines.emplace_back("coordinates are not finite");
        return lines;
    }
    for (int i = 0; i < kActuatorCount; ++i) {
        if ((check.violations & (kStrokeQ13 << i)) == 0) {
            continue;
        }
        const Interval& stroke = limits.strokes[static_cast<std::size_t>(i)];
        const double v = check.actuators[i];
        const bool above = v > stroke.max;
        lines.push_back(std::string(kActuatorNames[static_cast<std::size_t>(i)]) + " stroke: " +
            number(v) + (above ? " > " : " < ") + number(above ? stroke.max : stroke.min) + " m");
    }
    for (int i = 0; i < 3; ++i) {
        if ((check.violations & (kCone1 << i)) != 0) {
            lines.push_back("spherical joint " + std::to_string(i + 1) +
                " cone: " + shortNumber(degrees(check.coneAngles[static_cast<std::size_t>(i)])) +
                " > " + shortNumber(degrees(limits.sphericalConeMax)) + " deg");
        }
    }
    if ((check.violations & kCentralUJoint) != 0) {
        lines.push_back("central U joint: |theta + q41| = " +
            shortNumber(degrees(std::abs(check.centralUJointAngle))) + " > " +
            shortNumber(degrees(limits.centralUJointMax)) + " deg");
    }
    return lines;
}

} // namespace genu::model
