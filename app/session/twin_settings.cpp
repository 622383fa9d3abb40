#include "app/session/twin_settings.hpp"

#include <algorithm>

namespace genu::session {

namespace {

// An active patient's scripted effort on the twin (SessionRequest::scriptedPatient): one effort
// every period, ramped in and out; a spasm is short and sudden.
constexpr double kEffortPeriodS = 12.0;
constexpr double kEffortDurationS = 4.0;
constexpr double kEffortRampS = 1.0;
constexpr double kSpasmDurationS = 0.3;
constexpr double kSpasmRampS = 0.05;
// Twin time before the path starts: the transfer from where the twin rests to the path's start.
constexpr double kTransferAllowanceS = 2.0;

} // namespace

hardware::SimRobotSettings twinSettings(const SessionPreparation& p, double rateHz)
{
    hardware::SimRobotSettings twin;
    twin.truth = p.truth;
    twin.physicsRateHz = std::max(1000.0, rateHz);
    twin.integrator = hardware::SimIntegrator::Heun;
    twin.initialPose = p.plan.trajectory.startPose();
    twin.legPresent = p.legMassKg > 0.0;
    clinical::LegModel twinLeg = p.legModel;
    twinLeg.centreOfMass = p.legCentreOfMass;
    twin.leg = clinical::legBody(twinLeg, p.legMassKg);
    if (p.plan.mode == trajectory::ExerciseMode::Active) {
        // The patient relaxes while the leg is weighed (stage 0) and works in the exercise.
        const double horizon = p.plan.trajectory.duration() + 60.0;
        const double relaxed = p.weighingEnd + kTransferAllowanceS;
        const ScriptedPatient& patient = p.scriptedPatient;
        const bool spasm = patient.behaviour == PatientBehaviour::Spasm;
        if (leadsAlongThePath(patient.behaviour)) {
            hardware::PacedPatientSettings& paced = twin.paced;
            paced.path = &p.plan.trajectory;
            paced.start = relaxed;
            paced.pathTime = p.weighingEnd;
            paced.speed = patient.paceMmS * 1e-3;
            if (patient.behaviour == PatientBehaviour::Pressing) {
                paced.speed = kPressingPaceMmS * 1e-3;
                paced.pressForce = patient.forceN;
            }
            paced.intent = patient.behaviour == PatientBehaviour::Stopping
                ? hardware::PacedIntent::Stopping
                : patient.behaviour == PatientBehaviour::PushingBack
                ? hardware::PacedIntent::Returning
                : hardware::PacedIntent::Leading;
            paced.turnAt = patient.behaviour == PatientBehaviour::Leading ||
                    patient.behaviour == PatientBehaviour::Pressing
                ? -1.0
                : 0.5 * (p.weighingEnd + p.plan.trajectory.duration());
            return twin;
        }
        for (double t = relaxed + kEffortPeriodS;
             patient.behaviour != PatientBehaviour::Relaxed && t < horizon; t += kEffortPeriodS) {
            hardware::ScriptedWrench effort;
            effort.start = t;
            effort.duration = spasm ? kSpasmDurationS : kEffortDurationS;
            effort.rampSeconds = spasm ? kSpasmRampS : kEffortRampS;
            effort.wrench.point = p.legModel.centreOfMass;
            switch (patient.behaviour) {
            case PatientBehaviour::Pushing:
            case PatientBehaviour::Spasm:
                effort.wrench.force = Eigen::Vector3d(patient.forceN, 0.0, 0.0);
                break;
            case PatientBehaviour::Helping:
                effort.alongMotion = patient.forceN;
                break;
            case PatientBehaviour::Resisting:
                effort.alongMotion = -patient.forceN;
                break;
            case PatientBehaviour::Relaxed:
            case PatientBehaviour::Leading:
            case PatientBehaviour::Stopping:
            case PatientBehaviour::PushingBack:
            case PatientBehaviour::Pressing:
                break;
            }
            twin.voluntary.push_back(effort);
        }
    }
    return twin;
}

} // namespace genu::session
