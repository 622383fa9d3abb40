// genu-cli experiment: the paper's payload experiment on the digital twin, headless on a virtual
// clock with the same control code as in real time (design/cli.md, "experiment").

#include "app/cli/cli_error.hpp"
#include "app/cli/command.hpp"
#include "app/cli/output_file.hpp"
#include "app/cli/fault_option.hpp"
#include "app/cli/robot_option.hpp"

#include "core/json/json_writer.hpp"
#include "hardware/paper_experiment.hpp"

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

namespace genu::cli {

namespace {

hardware::ExperimentController controllerOption(const Arguments& args)
{
    const std::string c = args.choice("controller", {"pdg", "adaptive", "wls", "rls"}, "");
    if (c == "adaptive") {
        return hardware::ExperimentController::Adaptive;
    }
    if (c == "wls") {
        return hardware::ExperimentController::WindowLeastSquares;
    }
    if (c == "rls") {
        return hardware::ExperimentController::RecursiveLeastSquares;
    }
    return hardware::ExperimentController::PdG;
}

void writeJson(const hardware::ExperimentResult& r, std::ostream& out)
{
    json::JsonWriter w;
    auto array4 = [&](const std::array<double, 4>& a) {
        w.beginArray();
        for (double v : a) {
            w.value(v);
        }
        w.endArray();
    };
    w.beginObject();
    w.key("controller").value(r.controller);
    w.key("scenario").value(r.scenario);
    w.key("stages").beginArray();
    for (const hardware::StageResult& s : r.stages) {
        w.beginObject();
        w.key("index").value(s.index);
        w.key("t_start").value(s.tStart);
        w.key("t_end").value(s.tEnd);
        w.key("payload_kg").value(s.payloadKg);
        w.key("mae_mm");
        array4(s.maeMm);
        w.key("phi1_true").value(s.phi1True);
        w.key("phi1_mae").value(s.phi1Mae);
        w.endObject();
    }
    w.endArray();
    w.key("overall").beginObject();
    w.key("mae_mm");
    array4(r.maeMm);
    w.key("std_mm");
    array4(r.stdMm);
    w.key("rv_control_n");
    array4(r.rvControlN);
    w.key("phi1_mae").value(r.phi1Mae);
    w.key("rv_phi1").value(r.rvPhi1);
    w.endObject();
    w.key("estimator_solves").value(static_cast<long long>(r.estimatorSolves));
    w.key("simulated_seconds").value(r.simulatedSeconds);
    w.key("wall_seconds").value(r.wallSeconds);
    w.key("deadline_misses").value(static_cast<long long>(r.deadlineMisses));
    w.key("completed").value(r.completed);
    w.endObject();
    out << w.str() << '\n';
}

void writeText(const hardware::ExperimentResult& r, std::ostream& out)
{
    out << "experiment " << r.scenario << ", controller " << r.controller
        << (r.completed ? "" : ", NOT completed") << "\n";
    out << std::fixed << std::setprecision(3);
    out << "stage  t_start   t_end  payload_kg  mae_q23_mm  phi1_true  phi1_mae\n";
    for (const hardware::StageResult& s : r.stages) {
        out << std::setw(5) << s.index << std::setw(9) << s.tStart << std::setw(8) << s.tEnd
            << std::setw(12) << s.payloadKg << std::setw(12) << s.maeMm[1] << std::setw(11)
            << s.phi1True << std::setw(10) << s.phi1Mae << "\n";
    }
    out << "overall q23: mae " << r.maeMm[1] << " mm, std " << r.stdMm[1] << " mm, rv "
        << r.rvControlN[1] << " N; phi1 mae " << r.phi1Mae << " kg, rv " << r.rvPhi1 << " kg\n";
    out << "simulated " << r.simulatedSeconds << " s in " << r.wallSeconds
        << " s wall, estimator solves " << r.estimatorSolves << ", deadline misses "
        << r.deadlineMisses << "\n";
}

void writeTrace(const hardware::ExperimentResult& r, int estimatedCount, std::ostream& out)
{
    out << "t,stage,state";
    for (const char* signal : {"q_ref", "q", "q_true", "e", "tau", "tau_applied"}) {
        for (const char* actuator : {"13", "23", "33", "42"}) {
            out << ',' << signal << actuator;
        }
    }
    for (int j = 1; j <= estimatedCount; ++j) {
        out << ",theta" << j;
    }
    out << ",phi1_true\n";
    out << std::setprecision(17);
    for (const hardware::TraceRow& row : r.trace) {
        out << row.t << ',' << row.stage << ',' << safety::safetyStateName(row.state);
        for (const auto* a : {&row.qRef, &row.q, &row.qTrue, &row.e, &row.tau, &row.tauApplied}) {
            for (double v : *a) {
                out << ',' << v;
            }
        }
        for (int j = 0; j < estimatedCount; ++j) {
            out << ',' << row.theta[static_cast<std::size_t>(j)];
        }
        out << ',' << row.phi1True << '\n';
    }
}

int runExperiment(const Arguments& args)
{
    const std::string scenario = args.choice("scenario", {"paper-payload"}, "paper-payload");
    if (!args.has("scenario")) {
        throw badInput("option --scenario: required (paper-payload)");
    }
    (void)scenario;
    if (!args.has("controller")) {
        throw badInput("option --controller: required (pdg, adaptive, wls or rls)");
    }
    hardware::ExperimentOptions options = hardware::defaultExperimentOptions();
    options.controller = controllerOption(args);
    const long ep = args.integer("ep", 1);
    if (ep < 1 || ep > 8) {
        throw badInput("option --ep: must be 1..8, got " + args.valueOr("ep", ""));
    }
    options.estimatedCount = static_cast<int>(ep);
    const long seed = args.integer("seed", 1);
    if (seed < 0) {
        throw badInput("option --seed: must be >= 0, got " + args.valueOr("seed", ""));
    }
    options.seed = static_cast<std::uint64_t>(seed);
    if (args.has("robot")) {
        options.believed = hardware::calibratedTwin(loadRobotOption(args));
        options.truth = options.believed;
    }
    if (const std::optional<std::string> twin = args.value("twin")) {
        options.truth = loadRobotFile(*twin);
    }
    options.faults = faultOptions(args);
    const std::optional<std::string> tracePath = args.value("trace");
    options.keepTrace = tracePath.has_value();
    if (static_cast<int>(options.believed.relevantParameters.size()) < options.estimatedCount) {
        throw badInput("option --ep: the description has only " +
            std::to_string(options.believed.relevantParameters.size()) + " relevant parameters");
    }
    std::optional<OutputFile> trace;
    if (tracePath) {
        trace.emplace(*tracePath);
    }

    hardware::ExperimentResult result;
    try {
        result = hardware::runPaperExperiment(options);
    } catch (const std::invalid_argument& e) {
        throw badInput(e.what());
    }
    if (trace) {
        writeTrace(result, options.estimatedCount, trace->stream());
        trace->commit();
    }
    if (args.flag("json")) {
        writeJson(result, std::cout);
    } else {
        writeText(result, std::cout);
    }
    if (!result.completed) {
        std::cerr << "experiment: the run stopped with the fault " << result.fault << "\n";
        // An injected fault is what the run was asked to show, not a failed computation.
        return options.faults.empty() ? static_cast<int>(ExitCode::ComputationFailed) : 0;
    }
    return 0;
}

} // namespace

Command experimentCommand()
{
    return {
        {"experiment",
            "the paper's payload experiment (580 s, five stages) on the digital twin, as fast as "
            "the machine allows",
            {
                {"scenario", "NAME", "paper-payload (algorithms.md)"},
                {"controller", "pdg|adaptive|wls|rls", "PD+G, adaptive (Bayard-Wen), WLS or RLS"},
                {"ep", "N", "number of estimated relevant parameters EP, 1..8 (1: Phi_1)"},
                {"seed", "N", "places the twin's start within one encoder count (default 1)"},
                {"robot", "FILE",
                    "the robot description (default: built-in CF1), with the calibrated friction "
                    "for the controller and the twin"},
                {"twin", "FILE", "the twin's own (true) robot description, for a model mismatch"},
                faultOptionSpec(),
                {"trace", "FILE",
                    "per-tick signals as CSV (t, stage, state, q_ref, q, q_true, e, tau, "
                    "tau_applied, theta1..EP, phi1_true)"},
                {"json", "", "JSON on stdout instead of the table"},
            }},
        runExperiment};
}

} // namespace genu::cli
