// genu-cli session run (cli.md "clinic data"): one therapy session, headless, recorded exactly as
// the GUI records it (app/session/session_runner.hpp). Prints the summary JSON.
#include "app/cli/clinic_access.hpp"
#include "app/cli/command.hpp"
#include "app/cli/effort_trace.hpp"
#include "app/cli/fault_option.hpp"
#include "app/cli/output_file.hpp"
#include "app/cli/robot_option.hpp"
#include "app/common/data_locations.hpp"
#include "app/session/session_runner.hpp"

#include <atomic>
#include <csignal>
#include <iostream>
#include <map>

namespace genu::cli {

namespace {

std::atomic<bool> interrupted{false};

extern "C" void onInterrupt(int) { interrupted.store(true); }

std::string optionOf(const std::string& field)
{
    static const std::map<std::string, std::string> kOptions{
        {"patient", "--patient"},
        {"protocol", "--protocol"},
        {"estimator", "--estimator"},
        {"duration", "--duration"},
        {"rate", "--rate"},
        {"side", "--side"},
        {"validation", "--protocol"},
        {"leg_mass", "--leg-mass"},
        {"robot", "--backend"},
        {"leg_com", "--leg-com"},
        {"fault", "--fault"},
        {"patient_behaviour", "--patient-behaviour"},
        {"guidance", "--guidance"},
    };
    const auto it = kOptions.find(field);
    return it != kOptions.end() ? it->second : "--protocol";
}

int runSession(const Arguments& args)
{
    const std::string backend = args.choice("backend", {"sim", "daq"}, "sim");
    if (args.has("daq-config") && backend != "daq") {
        throw badInput("--daq-config: only with --backend daq");
    }
    if (args.flag("realtime") && args.flag("fast")) {
        throw badInput("--realtime, --fast: choose one");
    }
    session::SessionRequest request;
    request.patientMrn = args.required("patient");
    request.protocolName = args.required("protocol");
    request.estimator =
        args.has("estimator") ? args.choice("estimator", {"wls", "rls", "auto"}, "auto") : "";
    request.side = args.valueOr("side", "");
    request.rateHz = args.number("rate", 100.0);
    request.durationS = args.number("duration");
    request.clock = args.flag("fast") ? session::ClockMode::Fast : session::ClockMode::RealTime;
    if ((args.has("leg-mass") || args.has("leg-com")) && backend != "sim") {
        throw badInput("--leg-mass, --leg-com: the twin's leg; only with --backend sim");
    }
    request.legMassKg = args.number("leg-mass");
    request.faults = faultOptions(args);
    if (!request.faults.empty() && !args.flag("fast")) {
        throw badInput("--fault: only with --fast (the virtual clock): a fault on the real clock "
                       "is the robot's own");
    }
    if (args.has("robot")) {
        request.believedRobot = loadRobotOption(args);
    }
    if (const std::optional<std::string> twin = args.value("twin")) {
        if (backend != "sim") {
            throw badInput("--twin: the digital twin's plant; only with --backend sim");
        }
        request.twinRobot = loadRobotFile(*twin);
    }
    if (const std::optional<std::vector<double>> com = args.numbers("leg-com", 3)) {
        request.legCentreOfMass = Eigen::Vector3d((*com)[0], (*com)[1], (*com)[2]);
    }
    if (args.has("patient-behaviour") && backend != "sim") {
        throw badInput("--patient-behaviour: the twin's scripted patient; only with --backend sim");
    }
    request.scriptedPatient = patientBehaviourOption(args);
    request.guidancePercent = args.number("guidance");
    const std::optional<std::string> tracePath = args.value("trace");
    if (tracePath && (!args.flag("fast") || backend != "sim")) {
        throw badInput("--trace: only with --fast on the twin (--backend sim)");
    }
    if (backend == "daq") {
        request.daqConfiguration = args.valueOr(
            "daq-config", app::shippedResource(app::kShippedDaqConfiguration).string());
    }
    return withClinicErrors([&] {
        ClinicLogin login = openClinic(args);
        session::SessionRunner runner(*login.db, login.actor, login.db->connection().settings());
        try {
            runner.prepare(request);
        } catch (const session::SessionError& e) {
            throw badInput(optionOf(e.field()) + ": " + e.what());
        }
        std::signal(SIGINT, onInterrupt);
        std::signal(SIGTERM, onInterrupt);
        runner.start();
        if (tracePath) {
            // Tick by tick on this thread, a row after each (the virtual clock waits for it).
            OutputFile trace(*tracePath);
            writeEffortTraceHeader(trace.stream());
            while (!runner.atRest() && !interrupted.load()) {
                runner.advance(1);
                writeEffortTraceRow(trace.stream(), runner);
            }
            trace.commit();
        }
        runner.run(&interrupted);
        const session::SessionOutcome outcome = runner.finish();
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
        std::cout << outcome.summary << "\n";
        return 0;
    });
}

} // namespace

Command sessionRunCommand()
{
    return {
        {"session run",
            "one therapy session on the digital twin or the robot, recorded as the GUI records it; "
            "prints the summary",
            clinicOptions({{"patient", "MRN", "the patient's record number"},
                {"protocol", "NAME", "the protocol (its newest version)"},
                {"backend", "sim|daq",
                    "the robot: sim, the digital twin (default); daq, the real robot"},
                {"daq-config", "FILE",
                    "with --backend daq: the DAQ channel map (default: the shipped one)"},
                {"estimator", "wls|rls|auto",
                    "override the protocol's estimator (auto: WLS passive, RLS active)"},
                {"side", "left|right", "the treated side (default: the patient's affected side)"},
                {"rate", "HZ", "control rate, 100..1000 Hz (default 100)"},
                {"duration", "S", "stop (controlled) after S seconds of session time"},
                {"leg-mass", "KG",
                    "the twin's leg (the truth; default: expected from the body mass)"},
                {"robot", "FILE",
                    "the controller's robot description (default: the built-in CF1 with the twin's "
                    "calibrated friction)"},
                {"twin", "FILE",
                    "the twin's own (true) robot description, for a model mismatch (default: "
                    "--robot's)"},
                faultOptionSpec(),
                {"leg-com", "X,Y,Z",
                    "the twin's leg's centre of mass, m in the platform frame (default "
                    "0.12,0,0.10)"},
                {"patient-behaviour", "KIND[:N]",
                    "the twin's patient in an active exercise, after the relaxed weighing: "
                    "pushing (along the tibia, 15 N, the default of a tracked exercise), relaxed, "
                    "helping or resisting (along the motion), spasm (a sudden 0.3 s push); N: the "
                    "force (N). Or it leads along the path: leading (the default of a guided "
                    "exercise), stopping (halfway), pushing-back (from halfway); N: the pace of "
                    "the platform's centre (mm/s, default 20); or pressing, an isokinetic "
                    "test's patient, faster than the set speed, pressing with N along the path"},
                {"guidance", "PERCENT",
                    "an active exercise guided at this guidance, 0 (the patient leads alone) to "
                    "100 (the path's timing), instead of the protocol's"},
                {"trace", "FILE",
                    "with --fast: per tick, the patient's effort estimate beside the twin's "
                    "scripted truth as CSV (t, state, stage, effort_x..psi, effort_path, "
                    "effort_path_sigma, true_x..psi, true_path)"},
                {"realtime", "", "pace the worker by the clock (default)"},
                {"fast", "", "the virtual clock: as fast as the machine allows"}})},
        runSession};
}

} // namespace genu::cli
