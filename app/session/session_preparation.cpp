#include "app/session/session_preparation.hpp"

#include "app/session/event_text.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/trajectory/leg_weighing.hpp"
#include "database/clinic_database.hpp"
#include "database/database_error.hpp"
#include "hardware/paper_experiment.hpp"

#include <cmath>

namespace genu::session {

namespace {

constexpr double kMinimumRateHz = 100.0;
// N: what a leg pushes at most in the twin's scripts (a strong quadriceps at the shin, through the
// boot: about the drives' own 142 N).
constexpr double kScriptedEffortMaxN = 150.0;
constexpr double kScriptedPaceMinMmS = 1.0;
constexpr double kScriptedPaceMaxMmS = 60.0;
constexpr double kMaximumRateHz = 1000.0;
// Without a recorded body mass the leg is that of a 70 kg adult (the validation needs a load).
constexpr double kReferenceBodyMassKg = 70.0;

// A record the request names but the database does not have is the request's fault (the field
// it came from); any other database failure stays what it is.
template <typename Lookup> auto namingMissing(const char* field, Lookup lookup)
{
    try {
        return lookup();
    } catch (const database::DatabaseError& e) {
        if (e.kind() == database::ErrorKind::NotFound) {
            throw SessionError(field, e.what());
        }
        throw;
    }
}

} // namespace

const char* patientBehaviourName(PatientBehaviour behaviour) noexcept
{
    switch (behaviour) {
    case PatientBehaviour::Pushing:
        return "pushing";
    case PatientBehaviour::Relaxed:
        return "relaxed";
    case PatientBehaviour::Helping:
        return "helping";
    case PatientBehaviour::Resisting:
        return "resisting";
    case PatientBehaviour::Spasm:
        return "spasm";
    case PatientBehaviour::Leading:
        return "leading";
    case PatientBehaviour::Stopping:
        return "stopping";
    case PatientBehaviour::PushingBack:
        return "pushing-back";
    case PatientBehaviour::Pressing:
        return "pressing";
    }
    return "pushing";
}

bool leadsAlongThePath(PatientBehaviour behaviour) noexcept
{
    return behaviour == PatientBehaviour::Leading || behaviour == PatientBehaviour::Stopping ||
        behaviour == PatientBehaviour::PushingBack || behaviour == PatientBehaviour::Pressing;
}

std::unique_ptr<SessionPreparation> prepareSession(
    database::ClinicDatabase& db, const database::Actor& actor, const SessionRequest& request)
{
    auto p = std::make_unique<SessionPreparation>();
    if (!(request.rateHz >= kMinimumRateHz && request.rateHz <= kMaximumRateHz)) {
        throw SessionError("rate",
            "the control rate must lie in [100, 1000] Hz, not " + decimal(request.rateHz, 1));
    }
    if (request.durationS && !(*request.durationS > 0.0 && std::isfinite(*request.durationS))) {
        throw SessionError("duration", "the duration must be a positive number of seconds");
    }
    p->patient = namingMissing("patient", [&] {
        return request.patientId > 0 ? db.patients().getById(actor, request.patientId)
                                     : db.patients().get(actor, request.patientMrn);
    });
    p->protocol = namingMissing("protocol", [&] {
        return request.protocolVersionId > 0 ? db.protocols().byId(actor, request.protocolVersionId)
                                             : db.protocols().latest(actor, request.protocolName);
    });
    p->side = request.side.empty() ? p->patient.affectedSide : request.side;
    if (p->side != "left" && p->side != "right") {
        throw SessionError("side", "the side must be left or right, not '" + p->side + "'");
    }
    try {
        p->plan = trajectory::planProtocol(p->protocol, request.estimator);
    } catch (const trajectory::ProtocolPlanError& e) {
        throw SessionError(e.path() == "estimator" ? "estimator" : e.path(),
            "protocol '" + p->protocol.name + "' version " + std::to_string(p->protocol.version) +
                ": " + e.what());
    }
    p->robot = request.believedRobot ? *request.believedRobot
                                     : hardware::calibratedTwin(model::defaultRobotDescription());
    p->truth = request.twinRobot ? *request.twinRobot : p->robot;
    if (!request.faults.empty() &&
        (request.clock != ClockMode::Fast || !request.daqConfiguration.empty())) {
        throw SessionError(
            "fault", "faults are injected on the digital twin and the virtual clock only");
    }
    if (request.legMassKg) {
        if (!(*request.legMassKg >= 0.0 && *request.legMassKg < 50.0)) {
            throw SessionError("leg_mass", "the leg mass must lie in [0, 50) kg");
        }
        p->legMassKg = *request.legMassKg;
    }
    p->expectedLegMassKg = clinical::expectedLegMass(
        p->legModel, p->patient.bodyMassKg.value_or(kReferenceBodyMassKg));
    if (!request.legMassKg) {
        p->legMassKg = p->expectedLegMassKg;
    }
    if (request.guidancePercent) {
        if (const char* why = trajectory::whyNotGuided(p->plan)) {
            throw SessionError("guidance", why);
        }
        if (!(*request.guidancePercent >= 0.0 && *request.guidancePercent <= 100.0)) {
            throw SessionError("guidance", "the guidance must lie in [0, 100] %");
        }
        trajectory::GuidancePlan guidance = p->plan.guidance.value_or(trajectory::GuidancePlan{});
        guidance.guidance = *request.guidancePercent / 100.0;
        p->plan.guidance = guidance;
    }
    ScriptedPatient patient;
    patient.behaviour = p->plan.guidance ? PatientBehaviour::Leading : PatientBehaviour::Pushing;
    patient = request.scriptedPatient.value_or(patient);
    if (!(std::isfinite(patient.forceN) && patient.forceN >= 0.0 &&
            patient.forceN <= kScriptedEffortMaxN)) {
        throw SessionError("patient_behaviour",
            "the scripted patient's force must be 0.." +
                std::to_string(static_cast<int>(kScriptedEffortMaxN)) + " N");
    }
    if (!(std::isfinite(patient.paceMmS) && patient.paceMmS >= kScriptedPaceMinMmS &&
            patient.paceMmS <= kScriptedPaceMaxMmS)) {
        throw SessionError("patient_behaviour",
            "the scripted patient's pace must be " +
                std::to_string(static_cast<int>(kScriptedPaceMinMmS)) + ".." +
                std::to_string(static_cast<int>(kScriptedPaceMaxMmS)) + " mm/s");
    }
    p->scriptedPatient = patient;
    p->legCentreOfMass = p->legModel.centreOfMass;
    if (request.legCentreOfMass) {
        if (!request.legCentreOfMass->allFinite() || request.legCentreOfMass->norm() > kLegReachM) {
            throw SessionError(
                "leg_com", "the leg's centre of mass must lie within 0.3 m of the platform centre");
        }
        p->legCentreOfMass = *request.legCentreOfMass;
    }
    // The leg is weighed in stage 0 (the warm-up, or a test's set-up); a path whose stage 0 cannot
    // weigh it gets a short weighing phase of its own first (core/trajectory/leg_weighing.hpp).
    control::LegIdentifiabilityOptions weighing;
    weighing.until = trajectory::firstStageEnd(p->plan.trajectory);
    p->leg = control::legIdentifiability(p->robot, p->plan.trajectory, weighing);
    if (!p->leg.massIdentified) {
        const double protocolDuration = p->plan.trajectory.duration();
        p->plan.trajectory = trajectory::withLegWeighing(p->plan.trajectory);
        p->weighingPhaseAdded = true;
        weighing.until = p->plan.trajectory.duration() - protocolDuration;
        p->leg = control::legIdentifiability(p->robot, p->plan.trajectory, weighing);
    }
    p->weighingEnd = weighing.until;
    trajectory::ValidationOptions validation;
    validation.legMass = p->legMassKg;
    validation.legCentreOfMass = p->legCentreOfMass;
    p->validation = trajectory::validatePath(p->robot, p->plan.trajectory, validation);
    if (!p->validation.ok) {
        throw SessionError("validation",
            "protocol '" + p->protocol.name + "' is rejected for this patient (leg " +
                decimal(p->legMassKg, 1) + " kg): " + p->validation.reason);
    }
    // The estimate is the leg itself (ReducedModel::forLeg): theta[0] is its mass in kg.
    p->legMassScale = clinical::LegMassScale{0.0, 1.0};
    p->control = control::controlSettingsFromDescription(p->robot, p->robot.paperGains);
    return p;
}

} // namespace genu::session
