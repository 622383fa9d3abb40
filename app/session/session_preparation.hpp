#pragma once

// What a session request asks for and what prepareSession() makes of it before anything moves
// (clinical.md "Running a session"): the patient and the protocol version from the clinic
// database, the plan (core/trajectory/protocol_plan.hpp), the leg the twin carries and the
// estimate's prior, which of the leg's parameters the planned path identifies (a weighing phase
// of its own when stage 0 cannot weigh it), and the whole-path validation with the patient's
// expected leg on the platform.

#include "core/clinical/leg_mass_model.hpp"
#include "core/clinical/leg_mass_scale.hpp"
#include "core/clinical/patient_record.hpp"
#include "core/clinical/protocol_version.hpp"
#include "core/control/controller.hpp"
#include "core/control/leg_identifiability.hpp"
#include "core/model/robot_description.hpp"
#include "core/trajectory/path_validation.hpp"
#include "core/trajectory/protocol_plan.hpp"
#include "database/access_control.hpp"
#include "hardware/fault_injection.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace genu::database {
class ClinicDatabase;
} // namespace genu::database

namespace genu::session {

// A centre of mass of the leg further than this from the platform centre is not a leg on the boot.
inline constexpr double kLegReachM = 0.3;

enum class ClockMode {
    RealTime, // the worker paced by CLOCK_MONOTONIC in its real-time thread
    Fast,     // the virtual clock, as fast as the machine allows
};

// A request that cannot run: field() names what to fix ("patient", "protocol", "estimator",
// "side", "duration", "rate", "validation", or a protocol parameter such as
// "/parameters/amplitude/x_m").
class SessionError : public std::runtime_error {
public:
    SessionError(std::string field, const std::string& message)
        : std::runtime_error(message), field_(std::move(field))
    {
    }
    const std::string& field() const noexcept { return field_; }

private:
    std::string field_;
};

// The twin's scripted patient in an active exercise (after the relaxed weighing phase): what an
// effort estimate is checked against (docs/active-exercises.md).
enum class PatientBehaviour : std::uint8_t {
    Pushing,   // a push of forceN along the tibia (forwards), 4 s in every 12 s
    Relaxed,   // no effort at all
    Helping,   // forceN along the platform's motion, 4 s in every 12 s
    Resisting, // forceN against it, 4 s in every 12 s
    Spasm,     // a sudden push of forceN along the tibia for 0.3 s, once every 12 s
    // Patients who lead (hardware/paced_patient.hpp): the leg moved along the path at paceMmS
    // from the end of the weighing on,
    Leading,     // to the path's end;
    Stopping,    // to halfway through the exercise, then standing still;
    PushingBack, // to halfway, then back along the path;
    // faster than any isokinetic speed (kPressingPaceMmS), pressing along the path with forceN at
    // the platform's centre: the patient of an isokinetic test, who is held at the set speed and
    // whose effort there is the measurement.
    Pressing,
};
inline constexpr double kPressingPaceMmS = 40.0;
struct ScriptedPatient {
    PatientBehaviour behaviour = PatientBehaviour::Pushing;
    double forceN = 15.0;
    double paceMmS = 20.0; // of the platform's centre, for the patients who lead
};
// True for Leading, Stopping and PushingBack.
bool leadsAlongThePath(PatientBehaviour behaviour) noexcept;
// "pushing", "relaxed", "helping", "resisting", "spasm", "leading", "stopping", "pushing-back".
const char* patientBehaviourName(PatientBehaviour behaviour) noexcept;

struct SessionRequest {
    // The patient by id, else by record number.
    std::int64_t patientId = 0;
    std::string patientMrn;
    // The protocol version by id, else the newest version of the protocol named.
    std::int64_t protocolVersionId = 0;
    std::string protocolName;
    std::string side;      // left or right; empty: the patient's affected side
    std::string estimator; // auto, wls or rls; empty: the protocol's
    double rateHz = 100.0; // control rate, 100..1000 Hz
    ClockMode clock = ClockMode::RealTime;
    std::optional<double> durationS; // stop (controlled) after this much session time
    // Rehearsal: the same protocol on the twin with this leg mass, nothing recorded.
    bool rehearsal = false;
    std::optional<double> legMassKg; // the leg on the twin; empty: expected from the body mass
    // Where the twin's leg has its centre of mass (m, platform frame); empty: the leg model's.
    std::optional<Eigen::Vector3d> legCentreOfMass;
    // The robot: empty, the digital twin; else the DAQ configuration file of the real robot
    // (hardware/daq, docs/daq.md), on the real clock only. Rehearsals always run on the twin.
    std::string daqConfiguration;
    // What the controller believes (empty: the built-in CF1 with the twin's calibrated friction)
    // and the twin's own plant (empty: the same), for a model mismatch.
    std::optional<model::RobotDescription> believedRobot;
    std::optional<model::RobotDescription> twinRobot;
    // Faults on demand (hardware/fault_injection.hpp), on the twin and the fast clock.
    std::vector<hardware::InjectedFault> faults;
    // The twin's patient in an active exercise; empty: the rehearsal's usual one, pushing along the
    // tibia in a tracked exercise, leading along the path (20 mm/s) in a guided one.
    std::optional<ScriptedPatient> scriptedPatient;
    // A guided active exercise at this guidance (0..100 %) instead of the protocol's; on an active
    // exercise the protocol does not guide, it makes it guided.
    std::optional<double> guidancePercent;
};

// What prepare() found.
struct SessionPreparation {
    clinical::PatientRecord patient;
    clinical::ProtocolVersion protocol;
    trajectory::ProtocolPlan plan;
    trajectory::ValidationResult validation;
    std::string side;
    double legMassKg = 0.0;         // the leg placed on the twin and assumed by the validation
    double expectedLegMassKg = 0.0; // the patient's expected leg: the estimate's prior
    Eigen::Vector3d legCentreOfMass = Eigen::Vector3d::Zero(); // of the twin's leg (m, in M)
    clinical::LegMassScale legMassScale;
    clinical::LegModel legModel;
    // Which of the leg's platform parameters the planned path identifies (the estimated ones).
    control::LegIdentifiability leg;
    bool weighingPhaseAdded = false; // the plan starts with a weighing phase of its own
    double weighingEnd = 0.0;        // path time (s) up to which the session weighs the leg
    model::RobotDescription robot;   // what the controller believes
    model::RobotDescription truth;   // the twin's plant
    control::ControlSettings control;
    ScriptedPatient scriptedPatient; // the twin's, in an active exercise
};

// Loads and plans; throws SessionError (a bad request, a rejected path) or DatabaseError.
[[nodiscard]] std::unique_ptr<SessionPreparation> prepareSession(
    database::ClinicDatabase& db, const database::Actor& actor, const SessionRequest& request);

} // namespace genu::session
