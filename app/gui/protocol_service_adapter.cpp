#include "app/gui/protocol_service_adapter.hpp"

#include "app/gui/service_call.hpp"
#include "core/clinical/leg_mass_model.hpp"
#include "core/trajectory/path_validation.hpp"
#include "core/trajectory/protocol_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace genu::gui {

namespace {

// The preview needs the shape, not every tick: about this many points over the whole protocol.
constexpr double kPreviewPoints = 2000.0;
constexpr double kPreviewMinimumStep = 0.02; // s
// The body mass the session runner assumes for a patient without one
// (app/session/session_runner.cpp).
constexpr double kReferenceBodyMassKg = 70.0;

std::vector<ui::PlannedPoint> sampled(const trajectory::Trajectory& t)
{
    std::vector<ui::PlannedPoint> out;
    const double duration = t.duration();
    const double step = std::max(kPreviewMinimumStep, duration / kPreviewPoints);
    const auto count = static_cast<std::size_t>(duration / step) + 2;
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const double time = std::min(duration, static_cast<double>(i) * step);
        const trajectory::TrajectorySample s = t.sample(time);
        out.push_back({time, s.pose[0], s.pose[1], s.pose[2], s.pose[3], s.stage});
    }
    return out;
}

std::string kilograms(double kg)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f kg", kg);
    return text;
}

} // namespace

ProtocolServiceAdapter::ProtocolServiceAdapter(database::ProtocolRepository& protocols,
    database::PatientRepository& patients, database::SessionRepository& sessions,
    std::function<model::RobotDescription()> robot, const SignedInActor& actor)
    : protocols_(protocols), patients_(patients), sessions_(sessions), robot_(std::move(robot)),
      actor_(actor)
{
}

std::vector<clinical::ProtocolVersion> ProtocolServiceAdapter::list()
{
    return serviceCall("listing protocols", [&] { return protocols_.list(actor_.actor()); });
}

std::vector<clinical::ProtocolVersion> ProtocolServiceAdapter::versions(const std::string& name)
{
    return serviceCall(
        "listing protocol versions", [&] { return protocols_.versions(actor_.actor(), name); });
}

clinical::ProtocolVersion ProtocolServiceAdapter::version(std::int64_t versionId)
{
    return serviceCall(
        "reading a protocol", [&] { return protocols_.byId(actor_.actor(), versionId); });
}

clinical::ProtocolVersion ProtocolServiceAdapter::save(const clinical::ProtocolVersion& protocol)
{
    return serviceCall("saving a protocol", [&] {
        // A version that cannot even be planned is refused with the member at fault; whether it
        // fits a patient is check()'s question.
        try {
            (void)trajectory::planProtocol(protocol);
        } catch (const trajectory::ProtocolPlanError& error) {
            throw ui::ServiceError(error.path(), error.path() + ": " + error.what());
        }
        return protocols_.save(actor_.actor(), protocol);
    });
}

ui::ProtocolCheck ProtocolServiceAdapter::check(
    const clinical::ProtocolVersion& protocol, std::optional<std::int64_t> patientId)
{
    ui::ProtocolCheck result;
    if (patientId) {
        const database::Actor& actor = actor_.actor();
        const clinical::PatientRecord patient = serviceCall(
            "reading the patient", [&] { return patients_.getById(actor, *patientId); });
        std::optional<double> lastEstimate;
        if (database::allows(actor.role, database::Permission::ViewIdentified)) {
            const std::vector<clinical::SessionRecord> sessions =
                serviceCall("reading the patient's sessions",
                    [&] { return sessions_.list(actor, patient.mrn); });
            for (const clinical::SessionRecord& s : sessions) { // newest first
                if (s.legMassKg && *s.legMassKg > 0.0) {
                    lastEstimate = s.legMassKg;
                    break;
                }
            }
        }
        // The same expected leg mass as the session runner validates with, so that a protocol
        // valid here passes the session's pre-flight check.
        const clinical::LegModel leg;
        const double bodyMass = patient.bodyMassKg.value_or(kReferenceBodyMassKg);
        result.legMassKg = clinical::expectedLegMass(leg, bodyMass);
        char share[32];
        std::snprintf(share, sizeof share, "%.1f %%", 100.0 * leg.bodyMassFraction);
        result.legMassSource = kilograms(result.legMassKg) + ", " + share + " of " +
            (patient.bodyMassKg
                    ? "the body mass (" + kilograms(bodyMass) + ")"
                    : "a reference body of " + kilograms(bodyMass) + " (no body mass recorded)");
        if (lastEstimate) {
            result.legMassSource += "; the last session estimated " + kilograms(*lastEstimate);
        }
    } else {
        result.legMassSource = "no patient chosen: the empty platform";
    }

    trajectory::ProtocolPlan plan;
    try {
        plan = trajectory::planProtocol(protocol);
    } catch (const trajectory::ProtocolPlanError& error) {
        result.reasons.push_back(error.path() + ": " + error.what());
        return result;
    }
    result.estimator = trajectory::plannedEstimatorName(plan.estimator.kind);
    result.estimatorReason = plan.estimator.reason;
    result.durationS = plan.trajectory.duration();
    std::visit([&](const auto& p) { result.repetitions = p.common.repetitions; }, plan.parameters);
    result.path = sampled(plan.trajectory);

    const model::RobotDescription robot =
        serviceCall("reading the robot description", [&] { return robot_(); });
    trajectory::ValidationOptions options;
    options.legMass = result.legMassKg;
    options.legCentreOfMass = clinical::LegModel{}.centreOfMass;
    const trajectory::ValidationResult validation = serviceCall("validating the path",
        [&] { return trajectory::validatePath(robot, plan.trajectory, options); });
    result.ok = validation.ok;
    if (!validation.ok) {
        result.reasons.push_back(validation.reason);
    }
    return result;
}

bool ProtocolServiceAdapter::mayEdit() const
{
    return actor_.signedIn() &&
        database::allows(actor_.actor().role, database::Permission::EditClinical);
}

} // namespace genu::gui
