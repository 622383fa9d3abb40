#pragma once

// The exercise protocols of clinical.md ("Exercise protocols") and the paper's Table 1, the
// clinical tests of robot-model.md ("Clinical tests": Lachman, partial pivot shift, the knee arc),
// and the paper's payload experiment (section 4.1; algorithms.md) as a scenario with a payload
// schedule. Every number is a parameter; the defaults are the design's and were checked to validate
// on CF1 (path_validation.hpp). Builders allocate and throw std::invalid_argument for bad
// parameters: a speed above the clinical defaults without highSpeedConfirmed, a clinical test
// outside its range.
//
// Stages: 0 = warm-up (reduced amplitude), 1 = the exercise, for the exercises; the clinical tests
// use 0 = set-up, 1 = the test, 2 = back to neutral; the scenario uses the paper's stages 1..5.
// Every protocol starts and ends at rest at its start pose; the safety supervisor brings the robot
// there from wherever it is.

#include "core/model/robot_description.hpp"
#include "core/trajectory/motion_profile.hpp"

#include <string>
#include <vector>

namespace genu::trajectory {

// Speeds above these need ProtocolCommon::highSpeedConfirmed (clinical.md).
inline constexpr double kClinicalLinearSpeed = 0.020;          // m/s
inline constexpr double kClinicalAngularSpeed = 2.0 * kDegree; // rad/s

enum class ExerciseMode : std::uint8_t { Passive, Active };

struct ProtocolCommon {
    SpeedLimits speed;               // peak speeds of every move
    bool highSpeedConfirmed = false; // the therapist confirmed a speed above the clinical defaults
    int repetitions = 3;
    double holdAtEnds = 2.0;                   // s, rest at each end of a repetition
    int warmUpRepetitions = 1;                 // run first at warmUpAmplitude of the amplitude
    double warmUpAmplitude = 0.5;              // fraction in (0, 1]
    ExerciseMode mode = ExerciseMode::Passive; // recorded with the session; chooses the estimator
};

// Knee flexion-extension combined with hip flexion: the foot along the lower half of an ellipse in
// the x-z plane, theta following x (theta = thetaCentre + thetaFollowing (x - cx) / ax). A
// repetition goes from the bottom of the ellipse to its rear end, to its front end and back to the
// bottom, holding at the ends. With psiFollowing (and a larger theta) it is the variant with ankle
// and knee rotations.
struct FlexionExtensionParameters {
    ProtocolCommon common;
    double centreX = 0.03;                 // m, centre of the ellipse
    double centreZ = 0.76;                 // m
    double semiAxisX = 0.10;               // m, half of the x travel
    double semiAxisZ = 0.05;               // m, rise of the ends above the bottom
    double thetaCentre = 5.0 * kDegree;    // rad
    double thetaFollowing = 8.0 * kDegree; // rad at the ends
    double psiCentre = 0.0;                // rad
    double psiFollowing = 0.0;             // rad at the ends
};
FlexionExtensionParameters flexionExtensionWithRotationsDefaults();

// Partial internal-external knee (tibial) rotation: psi from psiCentre to psiCentre - internal,
// then to psiCentre + external, then back, at a constant pose otherwise. Internal rotation is
// negative psi.
struct KneeRotationParameters {
    ProtocolCommon common;
    double x = 0.0, z = 0.70, theta = 5.0 * kDegree; // m, m, rad
    double psiCentre = 0.0;                          // rad
    double internalRotation = 12.0 * kDegree;        // rad
    // CF1's OTS margin closes at positive psi (about 7.5 deg at theta 0, 11 deg at theta 5 deg).
    double externalRotation = 8.0 * kDegree; // rad
};

// Ankle rotation: theta from thetaCentre to thetaCentre + dorsal, to thetaCentre - plantar, back.
struct AnkleRotationParameters {
    ProtocolCommon common;
    double x = 0.0, z = 0.70, psi = 0.0; // m, m, rad
    double thetaCentre = 5.0 * kDegree; // rad (at theta below about -9 deg CF1's OTS margin closes)
    double dorsalFlexion = 10.0 * kDegree;  // rad
    double plantarFlexion = 10.0 * kDegree; // rad
};

// The clinical tests have no warm-up: a reduced Lachman is not a Lachman.
inline ProtocolCommon clinicalTestCommon()
{
    ProtocolCommon c;
    c.warmUpRepetitions = 0;
    return c;
}

// Where the knee arc lies for the clinical tests (robot-model.md: P = K + L (sin phi, 0, -cos phi),
// theta = theta0 + phi, L = 0.52-0.6 m). phi = 0 is the extended knee.
struct KneeArcParameters {
    double kneeX = -0.12;            // K (m)
    double kneeZ = 1.26;             // m
    double shankLength = 0.55;       // L (m)
    double theta0 = -10.0 * kDegree; // rad
};

// Lachman: knee at 20-30 deg flexion; translate along the anterior direction a = R x_M by 3-10 mm
// at 2-5 mm/s, hold, return; repeated. The force-displacement curve comes from the control effort.
struct LachmanParameters {
    ProtocolCommon common = clinicalTestCommon();
    KneeArcParameters arc;
    double flexion = 25.0 * kDegree; // rad, in [20, 30] deg
    double translation = 0.006;      // m, in [3, 10] mm
    double translationSpeed = 0.003; // m/s, in [2, 5] mm/s
    double holdAtTranslation = 2.0;  // s
};

// Partial pivot shift (this robot cannot apply valgus): internal tibial rotation, a small anterior
// offset, then flex the knee along the knee arc from flexionStart to flexionEnd at <= 2 deg/s and
// back.
struct PivotShiftParameters {
    ProtocolCommon common = clinicalTestCommon();
    KneeArcParameters arc;
    double internalRotation = 10.0 * kDegree; // rad (psi = -internalRotation)
    double anteriorOffset = 0.004;            // m, in [3, 5] mm
    double flexionStart = 0.0;                // rad
    // robot-model.md says 0-40 deg; along this arc CF1 reaches 30 deg (40 deg leaves the q13 stroke
    // or, lower down, the OTS margin): validation rejects 40 deg with its reason.
    double flexionEnd = 30.0 * kDegree; // rad
};

Trajectory flexionExtension(const FlexionExtensionParameters& p);
Trajectory kneeRotation(const KneeRotationParameters& p);
Trajectory ankleRotation(const AnkleRotationParameters& p);
Trajectory lachman(const LachmanParameters& p);
Trajectory pivotShift(const PivotShiftParameters& p);

enum class ProtocolType : std::uint8_t {
    FlexionExtension,
    FlexionExtensionWithRotations,
    KneeRotation,
    AnkleRotation,
    Lachman,
    PivotShift
};

struct ProtocolTemplate {
    ProtocolType type;
    std::string name;
    Trajectory trajectory;
};

// Every protocol type with its default parameters (the templates that ship with the product).
std::vector<ProtocolTemplate> protocolTemplates();

// A payload fixed to the platform from time on (mass 0: removed), COM in M.
struct PayloadChange {
    double time = 0.0;                                      // s
    double mass = 0.0;                                      // kg
    Eigen::Vector3d centreOfMass = Eigen::Vector3d::Zero(); // m, in M
};

// The payload on the platform at t: the last change at or before t (mass 0 before the first).
PayloadChange payloadAt(const std::vector<PayloadChange>& payloads, double t) noexcept;

// A trajectory with what happens to the platform's load while it runs.
struct Scenario {
    std::string name;
    Trajectory trajectory;
    std::vector<PayloadChange> payloads; // by time
    PayloadChange payloadAt(double t) const noexcept { return trajectory::payloadAt(payloads, t); }
};

// The paper's payload experiment (section 4.1): sinusoidal motion around a horizontal pose (two hip
// flexions, in z and psi at twice the frequency, with one knee flexion-extension, in x and theta),
// 580 s in five stages; before stages 2..5 a 20 s hold at the horizontal centre pose while the
// payload changes: +25 kg at 100 s, removed at 220 s, +15 kg at 340 s, removed at 460 s.
struct PaperExperimentParameters {
    Pose centre = Pose(0.02, 0.72, 0.0, 0.0); // the hold pose (horizontal platform)
    // With 25 kg on CF1 the external drives (142 N) bound the motion: at these amplitudes gravity
    // stays within 90 % of their range (path_validation_test.cpp); larger x or theta leave it.
    Pose amplitude = Pose(0.03, 0.03, 2.0 * kDegree, 3.0 * kDegree); // m, m, rad, rad
    double kneePeriod = 20.0;        // s, period of x and theta (knee flexion-extension)
    double exerciseDuration = 100.0; // s, each stage's motion
    double holdDuration = 20.0;      // s, the hold before stages 2..5
    double envelopeRamp = 10.0;  // s, the motion's amplitude ramps up and down at each stage's ends
    double firstPayload = 25.0;  // kg (stage 2)
    double secondPayload = 15.0; // kg (stage 4)
    Eigen::Vector3d payloadCentreOfMass = Eigen::Vector3d(0.0, 0.0, 0.05); // m, in M
};
Scenario paperExperiment(const PaperExperimentParameters& p = {});

} // namespace genu::trajectory
