#pragma once

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace genu::model {

// Number of actuators (q13, q23, q33, q42) and of the robot's rigid bodies.
inline constexpr int kActuatorCount = 4;
inline constexpr int kBodyCount = 9;
// The gravitational parameters of the paper's eq. 13: (m, m cx, m cy, m cz) for each body.
inline constexpr int kGravityParameterCount = 4 * kBodyCount;

// Bodies in the paper's order (eq. 13): cylinder and rod of each external limb, the central limb's
// cylinder (41) and rod (42), the mobile platform.
enum class Body : int {
    Cylinder1,
    Rod1,
    Cylinder2,
    Rod2,
    Cylinder3,
    Rod3,
    CentralCylinder,
    CentralRod,
    Platform
};

// The lab's parameter vector of a mounting configuration: [Rb1, Rb2, Rb3, d4, beta2, beta3, Rp1,
// Rp2, Rp3, alpha2, alpha3] (m, rad). A1 = (-Rb1, 0, 0), A2 = Rb2 (cos beta2, sin beta2, 0), A3 =
// Rb3 (cos beta3, -sin beta3, 0), A4 = (d4, 0, 0); in M: b1 = (-Rp1, 0, 0), b2 = Rp2 (cos alpha2,
// sin alpha2, 0), b3 = Rp3 (cos alpha3, -sin alpha3, 0).
struct GeometryParameters {
    std::array<double, 3> baseRadius{};     // Rb1..Rb3 (m)
    double centralOffset = 0.0;             // d4 (m)
    double beta2 = 0.0, beta3 = 0.0;        // base angles (rad)
    std::array<double, 3> platformRadius{}; // Rp1..Rp3 (m)
    double alpha2 = 0.0, alpha3 = 0.0;      // platform angles (rad)

    bool operator==(const GeometryParameters&) const = default;
};

// Joint centres derived from GeometryParameters (see geometryFromParameters()).
struct Geometry {
    std::array<Eigen::Vector3d, 3> baseJoints;     // A1..A3 in F (m)
    double centralOffset = 0.0;                    // d4: A4 = (d4, 0, 0) in F (m)
    std::array<Eigen::Vector3d, 3> platformJoints; // b1..b3 in M (m)

    bool operator==(const Geometry&) const = default;
};

Geometry geometryFromParameters(const GeometryParameters& p);

// Inertial data of one link: mass, centre of mass in the link frame, inertia about the COM in the
// link frame (robot-model.md, "Inertial data").
struct InertialBody {
    double mass = 0.0;                                      // kg
    Eigen::Vector3d centreOfMass = Eigen::Vector3d::Zero(); // m, link frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      // kg m^2, about the COM, link frame

    bool operator==(const InertialBody&) const = default;
};

struct Interval {
    double min = 0.0;
    double max = 0.0;

    bool operator==(const Interval&) const = default;
};

struct Limits {
    std::array<Interval, kActuatorCount> strokes{}; // q13, q23, q33, q42 (m)
    double sphericalConeMax = 0.0; // rad, angle between an external limb and the platform normal
    double centralUJointMax = 0.0; // rad, bound on |theta + q41|
    double determinantMin = 0.0;   // |det J| below this is near-singular
    double otsAngleMin = 0.0;      // rad, smallest OTS angle below this is near-singular
    std::array<double, kActuatorCount> speedMax{}; // m/s per actuator

    bool operator==(const Limits&) const = default;
};

// Drive chain of one actuator: command volts -> force, encoder counts -> metres.
struct Drive {
    double forcePerVolt = 0.0;            // N/V
    double saturationVolts = 0.0;         // V
    double metresPerCount = 0.0;          // m/count
    double reflectedInertia = 0.0;        // kg, rotor + screw inertia seen at the actuator
    double currentLoopTimeConstant = 0.0; // s
    int dacBits = 12;

    double saturationForce() const noexcept { return forcePerVolt * saturationVolts; } // N
    bool operator==(const Drive&) const = default;
};

// F = Fc tanh(q_dot / v_eps) + Fv q_dot in simulation, Fc sign(q_dot) + Fv q_dot for
// identification.
struct Friction {
    double coulomb = 0.0;           // N
    double viscous = 0.0;           // N s/m
    double smoothingVelocity = 0.0; // v_eps (m/s)
    // Standard deviations of the two coefficients (N, N s/m): the identification's, or what a
    // calibration can vouch for; the leg-mass band carries them (core/control/estimate_band.hpp).
    double coulombUncertainty = 0.0;
    double viscousUncertainty = 0.0;

    bool operator==(const Friction&) const = default;
};

struct Gains {
    Eigen::Vector4d kp = Eigen::Vector4d::Zero(); // N/m
    Eigen::Vector4d kd = Eigen::Vector4d::Zero(); // N s/m

    bool operator==(const Gains&) const = default;
};

// One term of a base or relevant parameter: coefficient * Phi_G[parameter].
struct ParameterTerm {
    int parameter = 0; // index into the 36 gravitational parameters
    double coefficient = 0.0;

    bool operator==(const ParameterTerm&) const = default;
};

// A relevant parameter (the paper's Table 4): its leading gravitational parameter, whose K_G column
// is the regressor column, and its expression over the 36 parameters. The value is identified, or,
// when the description carries none, computed from the inertial data.
struct RelevantParameter {
    std::string name;
    int leading = 0;
    std::vector<ParameterTerm> terms;
    bool hasIdentifiedValue = false;
    double identifiedValue = 0.0;

    bool operator==(const RelevantParameter&) const = default;
};

// A value of the description that is not public data but a plausible proposal (robot-model.md):
// the JSON pointer of the key in the description file and why the value is proposed.
struct ProposedValue {
    std::string keyPath; // e.g. "/drives/*/reflected_inertia_kg"; '*' stands for every element
    std::string note;

    bool operator==(const ProposedValue&) const = default;
};

struct RobotDescription {
    std::string name;
    std::string configuration; // e.g. "CF1"
    GeometryParameters geometryParameters;
    Geometry geometry;
    std::array<InertialBody, kBodyCount> bodies{};
    Limits limits;
    std::array<Drive, kActuatorCount> drives{};
    std::array<Friction, kActuatorCount> friction{};
    Gains paperGains;                                   // the paper's experiments (section 4)
    Gains labGains;                                     // the lab's later PD+G configuration
    Eigen::Vector4d homePose = Eigen::Vector4d::Zero(); // X = (x_m, z_m, theta, psi)
    // The drives' watchdog (s): without a new command for longer, the drives are disabled and the
    // brakes applied (the twin emulates it; on the robot the external watchdog of the heartbeat).
    double watchdogTimeoutSeconds = 0.25;
    std::vector<RelevantParameter> relevantParameters;
    std::string source;                  // where the data come from (free text)
    std::vector<ProposedValue> proposed; // in file order

    bool operator==(const RobotDescription&) const = default;
};

} // namespace genu::model
