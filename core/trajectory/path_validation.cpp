#include "core/trajectory/path_validation.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/friction_model.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/joint_limits.hpp"
#include "core/model/singularity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace genu::trajectory {

namespace {

constexpr std::array<const char*, model::kActuatorCount> kActuatorNames{"q13", "q23", "q33", "q42"};

std::string format(const char* pattern, double v)
{
    char text[48];
    std::snprintf(text, sizeof text, pattern, v);
    return text;
}

std::string where(const ValidationResult& r)
{
    return " at t = " + format("%.3f", r.time) + " s (stage " + std::to_string(r.stage) +
        ", repetition " + std::to_string(r.repetition) + "; x " + format("%.4f", r.pose(0)) +
        " m, z " + format("%.4f", r.pose(1)) + " m, theta " + format("%.2f", r.pose(2) / kDegree) +
        " deg, psi " + format("%.2f", r.pose(3) / kDegree) + " deg)";
}

// value op limit with unit, angles shown in degrees.
std::string comparison(double value, const char* op, double limit, const char* unit, double scale)
{
    return format("%.6g", value / scale) + " " + unit + " " + op + " " +
        format("%.6g", limit / scale) + " " + unit;
}

constexpr int kPlatformOffset = 4 * static_cast<int>(model::Body::Platform);

// Phi_G with masses fixed to the platform (mass and first moments in M, the platform's link frame).
void addLoad(model::GravityParameters& phi, double mass, const Eigen::Vector3d& centreOfMass)
{
    phi(kPlatformOffset) += mass;
    for (Eigen::Index k = 0; k < 3; ++k) {
        phi(kPlatformOffset + 1 + k) += mass * centreOfMass(k);
    }
}

struct Checker {
    const model::RobotDescription& d;
    const ValidationOptions& options;
    model::GravityParameters phi;

    // Fills r (except time, stage, repetition, pose, reason) when the sample violates a limit.
    bool violates(const TrajectorySample& s, ValidationResult& r) const
    {
        const model::Limits& limits = d.limits;
        if (!s.pose.allFinite() || !s.poseRate.allFinite()) {
            r.check = ValidationCheck::NonFinite;
            r.reason = "the planned pose is not finite";
            return true;
        }
        const model::Coordinates q = model::inverseKinematics(d.geometry, s.pose);
        const model::LimitCheck limitCheck = model::checkLimits(limits, q);
        if ((limitCheck.violations & model::kNonFinite) != 0) {
            r.check = ValidationCheck::NonFinite;
            r.reason = "the inverse kinematics of the planned pose is not finite";
            return true;
        }
        for (int i = 0; i < model::kActuatorCount; ++i) {
            if ((limitCheck.violations & (model::kStrokeQ13 << i)) != 0) {
                const model::Interval& stroke = limits.strokes[static_cast<std::size_t>(i)];
                const double v = limitCheck.actuators(i);
                const bool above = v > stroke.max;
                r.check = ValidationCheck::Stroke;
                r.index = i;
                r.value = v;
                r.limit = above ? stroke.max : stroke.min;
                r.reason = std::string(kActuatorNames[static_cast<std::size_t>(i)]) +
                    " stroke: " + comparison(v, above ? ">" : "<", r.limit, "m", 1.0);
                return true;
            }
        }
        for (int i = 0; i < 3; ++i) {
            if ((limitCheck.violations & (model::kCone1 << i)) != 0) {
                r.check = ValidationCheck::SphericalCone;
                r.index = i;
                r.value = limitCheck.coneAngles[static_cast<std::size_t>(i)];
                r.limit = limits.sphericalConeMax;
                r.reason = "spherical-joint cone of limb " + std::to_string(i + 1) + ": " +
                    comparison(r.value, ">", r.limit, "deg", kDegree);
                return true;
            }
        }
        if ((limitCheck.violations & model::kCentralUJoint) != 0) {
            r.check = ValidationCheck::CentralUJoint;
            r.value = limitCheck.centralUJointAngle;
            r.limit = limits.centralUJointMax;
            r.reason = "central U joint |theta + q41|: " +
                comparison(std::abs(r.value), ">", r.limit, "deg", kDegree);
            return true;
        }
        const Eigen::Matrix4d jacobian = model::actuatorJacobian(d.geometry, s.pose);
        const model::SingularityIndices singularity = model::singularityIndices(jacobian, limits);
        if (!(std::abs(singularity.determinant) >= limits.determinantMin)) {
            r.check = ValidationCheck::Determinant;
            r.value = std::abs(singularity.determinant);
            r.limit = limits.determinantMin;
            r.reason =
                "Type II singularity margin |det J|: " + comparison(r.value, "<", r.limit, "", 1.0);
            return true;
        }
        if (!(singularity.otsAngleSmallest >= limits.otsAngleMin)) {
            const auto smallest =
                std::min_element(singularity.otsAngles.begin(), singularity.otsAngles.end());
            const int pair = static_cast<int>(smallest - singularity.otsAngles.begin());
            const auto& actuators = model::kOtsPairs[static_cast<std::size_t>(pair)];
            r.check = ValidationCheck::OtsAngle;
            r.index = pair;
            r.value = singularity.otsAngleSmallest;
            r.limit = limits.otsAngleMin;
            r.reason = "Type II singularity margin, OTS angle of " +
                std::string(kActuatorNames[static_cast<std::size_t>(actuators[0])]) + " and " +
                kActuatorNames[static_cast<std::size_t>(actuators[1])] + ": " +
                comparison(r.value, "<", r.limit, "deg", kDegree);
            return true;
        }
        const ActuatorVector qDot = jacobian * s.poseRate;
        for (int i = 0; i < model::kActuatorCount; ++i) {
            const double limit = limits.speedMax[static_cast<std::size_t>(i)];
            if (!(std::abs(qDot(i)) <= limit)) {
                r.check = ValidationCheck::ActuatorSpeed;
                r.index = i;
                r.value = std::abs(qDot(i));
                r.limit = limit;
                r.reason = std::string(kActuatorNames[static_cast<std::size_t>(i)]) +
                    " speed: " + comparison(r.value * 1e3, ">", limit * 1e3, "mm/s", 1.0);
                return true;
            }
        }
        ActuatorVector force = model::gravityForces(d.geometry, phi, s.pose);
        if (options.includeFriction) {
            force += model::frictionForce(d.friction, qDot, model::FrictionLaw::Sign);
        }
        for (int i = 0; i < model::kActuatorCount; ++i) {
            const model::Drive& drive = d.drives[static_cast<std::size_t>(i)];
            const double limit = options.forceShare * drive.saturationForce();
            if (!(std::abs(force(i)) <= limit)) {
                r.check = ValidationCheck::ActuatorForce;
                r.index = i;
                r.value = std::abs(force(i));
                r.limit = limit;
                r.reason = std::string(kActuatorNames[static_cast<std::size_t>(i)]) +
                    " expected force (gravity" + (options.includeFriction ? " and friction" : "") +
                    " with " + format("%.4g", options.legMass) +
                    " kg of leg): " + comparison(r.value, ">", limit, "N", 1.0) + " (" +
                    format("%.0f", 100.0 * options.forceShare) + " % of the drive's saturation)";
                return true;
            }
        }
        return false;
    }
};

} // namespace

const char* validationCheckName(ValidationCheck check) noexcept
{
    switch (check) {
    case ValidationCheck::None:
        return "none";
    case ValidationCheck::NonFinite:
        return "non-finite";
    case ValidationCheck::Stroke:
        return "stroke";
    case ValidationCheck::SphericalCone:
        return "spherical-cone";
    case ValidationCheck::CentralUJoint:
        return "central-u-joint";
    case ValidationCheck::Determinant:
        return "singularity-determinant";
    case ValidationCheck::OtsAngle:
        return "singularity-ots-angle";
    case ValidationCheck::ActuatorSpeed:
        return "actuator-speed";
    case ValidationCheck::ActuatorForce:
        return "actuator-force";
    }
    return "unknown";
}

ValidationResult validatePath(const model::RobotDescription& description,
    const Trajectory& trajectory, const ValidationOptions& options,
    const std::vector<PayloadChange>& payloads)
{
    if (!(options.samplePeriod > 0.0) || !std::isfinite(options.samplePeriod)) {
        throw std::invalid_argument("validation: the sample period must be positive");
    }
    if (!(options.forceShare > 0.0 && options.forceShare <= 1.0)) {
        throw std::invalid_argument("validation: the force share must lie in (0, 1]");
    }
    if (!(options.legMass >= 0.0) || !std::isfinite(options.legMass) ||
        !options.legCentreOfMass.allFinite()) {
        throw std::invalid_argument(
            "validation: the leg mass must be non-negative and its centre of mass finite");
    }
    ValidationResult result;
    if (trajectory.empty()) {
        result.ok = false;
        result.check = ValidationCheck::NonFinite;
        result.reason = "the path is empty";
        return result;
    }
    model::GravityParameters base = model::gravityParameters(description.bodies);
    addLoad(base, options.legMass, options.legCentreOfMass);
    Checker checker{description, options, base};

    const double total = trajectory.duration();
    const auto steps = static_cast<long>(std::ceil(total / options.samplePeriod));
    double currentPayloadTime = -1.0;
    for (long k = 0; k <= steps; ++k) {
        const double t = std::min(static_cast<double>(k) * options.samplePeriod, total);
        if (!payloads.empty()) {
            const PayloadChange payload = payloadAt(payloads, t);
            if (payload.time != currentPayloadTime) {
                currentPayloadTime = payload.time;
                checker.phi = base;
                addLoad(checker.phi, payload.mass, payload.centreOfMass);
            }
        }
        const TrajectorySample s = trajectory.sample(t);
        if (checker.violates(s, result)) {
            result.ok = false;
            result.time = t;
            result.pose = s.pose;
            result.stage = s.stage;
            result.repetition = s.repetition;
            result.reason += where(result);
            return result;
        }
    }
    return result;
}

ValidationResult validateScenario(const model::RobotDescription& description,
    const Scenario& scenario, const ValidationOptions& options)
{
    return validatePath(description, scenario.trajectory, options, scenario.payloads);
}

} // namespace genu::trajectory
