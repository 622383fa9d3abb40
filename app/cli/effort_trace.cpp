#include "app/cli/effort_trace.hpp"

#include "app/cli/cli_error.hpp"
#include "core/model/actuator_jacobian.hpp"
#include "core/safety/safety_text.hpp"
#include "hardware/control_loop.hpp"
#include "hardware/sim_robot.hpp"

#include <array>
#include <cmath>
#include <iomanip>

namespace genu::cli {

std::optional<session::ScriptedPatient> patientBehaviourOption(const Arguments& args)
{
    session::ScriptedPatient patient;
    const std::optional<std::string> value = args.value("patient-behaviour");
    if (!value) {
        return std::nullopt;
    }
    const std::string::size_type colon = value->find(':');
    const std::string kind = value->substr(0, colon);
    constexpr std::array kBehaviours{session::PatientBehaviour::Pushing,
        session::PatientBehaviour::Relaxed, session::PatientBehaviour::Helping,
        session::PatientBehaviour::Resisting, session::PatientBehaviour::Spasm,
        session::PatientBehaviour::Leading, session::PatientBehaviour::Stopping,
        session::PatientBehaviour::PushingBack, session::PatientBehaviour::Pressing};
    bool known = false;
    for (const session::PatientBehaviour b : kBehaviours) {
        if (kind == session::patientBehaviourName(b)) {
            patient.behaviour = b;
            known = true;
        }
    }
    if (!known) {
        throw badInput("--patient-behaviour: '" + kind +
            "' is none of pushing, relaxed, helping, resisting, spasm, leading, stopping, "
            "pushing-back, pressing");
    }
    if (colon != std::string::npos) {
        const std::string number = value->substr(colon + 1);
        std::size_t used = 0;
        double force = 0.0;
        try {
            force = std::stod(number, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        // A pressing patient leads at its own pace: its number is its force.
        const bool paced = session::leadsAlongThePath(patient.behaviour) &&
            patient.behaviour != session::PatientBehaviour::Pressing;
        if (used == 0 || used != number.size() || !std::isfinite(force)) {
            throw badInput("--patient-behaviour: '" + number + "' after ':' is not " +
                (paced ? "a pace in mm/s" : "a force in N"));
        }
        (paced ? patient.paceMmS : patient.forceN) = force;
    }
    return patient;
}

void writeEffortTraceHeader(std::ostream& out)
{
    out << "t,state,stage,effort_x,effort_z,effort_theta,effort_psi,effort_path,"
           "effort_path_sigma,true_x,true_z,true_theta,true_psi,true_path,path_time,path_rate,"
           "guidance,along_mm,across_mm,patient_path_time,reference_speed_mm_s,centre_speed_mm_s\n";
}

void writeEffortTraceRow(std::ostream& out, const session::SessionRunner& runner)
{
    const hardware::ControlLoop& loop = *runner.loop();
    const control::PatientEffort& e = loop.effort();
    const safety::SupervisorOutput& supervision = loop.lastSupervision();
    out << std::setprecision(9) << runner.progress().t << ','
        << safety::safetyStateName(supervision.state) << ',' << supervision.reference.stage;
    for (int k = 0; k < 4; ++k) {
        out << ',' << e.platform[k];
    }
    out << ',' << e.alongPath << ',' << e.alongPathSigma;
    // The truth, projected through the same J and along the same reference as the estimate.
    const hardware::SimRobot* twin = runner.twin();
    const auto guidance = [&] {
        // Where the path is, how fast its time runs, and the error along and across it.
        const safety::SafetySupervisor& s = loop.supervisor();
        const model::ActuatorVector& error = loop.trackingError();
        const trajectory::PathGuidance& g = s.guidance();
        out << ',' << s.player().pathTime() << ',' << s.player().rate() << ',' << g.guidance()
            << ',' << g.ahead(error) * 1e3 << ',' << g.across(error) * 1e3 << ',';
        if (twin != nullptr && twin->pacedPatient().active()) {
            out << twin->pacedPatient().intentTime();
        }
        // How fast the reference moves the platform's centre, and how fast the twin's moves.
        out << ',' << s.player().rate() * supervision.reference.centrePace * 1e3 << ',';
        if (twin != nullptr) {
            const model::Pose& rate = twin->state().poseRate;
            out << std::hypot(rate(0), rate(1)) * 1e3;
        }
        out << '\n';
    };
    if (twin == nullptr) {
        out << ",,,,,";
        guidance();
        return;
    }
    const Eigen::Matrix4d j =
        model::actuatorJacobian(runner.preparation().robot.geometry, loop.pose());
    const Eigen::Vector4d f = twin->patientForces();
    const Eigen::Vector4d q = j.transpose() * f;
    for (int k = 0; k < 4; ++k) {
        out << ',' << q[k];
    }
    Eigen::Vector4d share;
    const bool along = control::pathShare(j, supervision.reference.poseRate, share);
    out << ',' << (e.alongPathValid && along ? f.dot(share) : 0.0);
    guidance();
}

} // namespace genu::cli
